"""`tonguepipe viewer serve`: the study's viewer on http://127.0.0.1:PORT/, with the server-side helpers.

The server binds to 127.0.0.1 only and serves the site built into ``<study>/viewer/site``. Three JSON
endpoints sit beside the files:

- ``GET api/info``: tells the page it is served (so it shows "Solve this" and asks the server for the hull);
- ``POST api/hull`` ``{"params": [...]}``: the point-in-hull LP (``analysis.hull``) for a study whose hull
  has too many facets to ship, ``{"inside": bool}``;
- ``POST api/solve`` ``{"activations": {control: MPa}}``: the FE posture (``fe.solve_posture``),
  ``{"positions": [3n mm], "source", "run_id", "seconds", "reused"}``; one solve at a time.

Requests from other sites are refused: the Host header must name this server (against DNS rebinding) and a
POST must be ``application/json`` (which a cross-site form cannot send without a CORS preflight, which this
server never grants).
"""

from __future__ import annotations

import json
import logging
import threading
from functools import partial
from http import HTTPStatus
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import numpy as np

from tonguepipe.errors import TonguepipeError

log = logging.getLogger(__name__)

HOST = "127.0.0.1"
DEFAULT_PORT = 8765
MAX_BODY = 1 << 16


class ViewerServer(ThreadingHTTPServer):
    daemon_threads = True

    def __init__(self, vm, site: Path, port: int = DEFAULT_PORT, timeout: float | None = 900.0):
        self.vm = vm
        self.site = Path(site)
        self.solve_timeout = timeout
        self.solve_lock = threading.Lock()
        super().__init__((HOST, port), partial(_Handler, directory=str(self.site)))

    @property
    def url(self) -> str:
        return f"http://{HOST}:{self.server_address[1]}/"

    # -- the endpoints' work, callable without HTTP --------------------------------------------------
    def info(self) -> dict:
        return {"mode": "serve", "study": self.vm.study, "basis": self.vm.basis_study, "hull": True, "solve": True}

    def hull(self, body: dict) -> dict:
        p = body.get("params")
        if not isinstance(p, list) or len(p) != self.vm.n_components or not all(
                isinstance(v, int | float) and not isinstance(v, bool) for v in p):
            raise TonguepipeError(f"params: expected a list of {self.vm.n_components} numbers")
        model = body.get("model")
        if model not in (None, "network", "linear"):
            raise TonguepipeError(f"model: expected network, linear or none, got {model!r}")
        return {"inside": bool(self.vm.inside(np.array(p, dtype=np.float64), model=model))}

    def solve(self, body: dict) -> dict:
        from .fe import solve_posture

        with self.solve_lock:
            sol = solve_posture(self.vm, body.get("activations"), timeout=self.solve_timeout)
        return {"positions": [float(v) for v in sol.positions.ravel()], "source": sol.source,
                "run_id": sol.run_id, "seconds": sol.seconds, "reused": sol.reused}


class _Handler(SimpleHTTPRequestHandler):
    server: ViewerServer

    def log_message(self, fmt, *args):  # quiet: the CLI prints the URL, not every request
        log.debug("%s " + fmt, self.address_string(), *args)

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        super().end_headers()

    def _host_ok(self) -> bool:
        port = self.server.server_address[1]
        return self.headers.get("Host", "") in (f"{HOST}:{port}", f"localhost:{port}")

    def _json(self, status: int, obj: dict) -> None:
        data = json.dumps(obj, allow_nan=False).encode()
        self.send_response(status)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def do_GET(self):
        if not self._host_ok():
            return self._json(HTTPStatus.FORBIDDEN, {"error": "wrong Host header"})
        if self.path.split("?")[0] == "/api/info":
            return self._json(HTTPStatus.OK, self.server.info())
        if self.path.startswith("/api/"):
            return self._json(HTTPStatus.NOT_FOUND, {"error": f"no endpoint {self.path}"})
        return super().do_GET()

    def do_HEAD(self):
        if not self._host_ok():
            return self._json(HTTPStatus.FORBIDDEN, {"error": "wrong Host header"})
        return super().do_HEAD()

    def do_POST(self):
        if not self._host_ok():
            return self._json(HTTPStatus.FORBIDDEN, {"error": "wrong Host header"})
        if self.headers.get("Content-Type", "").split(";")[0].strip() != "application/json":
            return self._json(HTTPStatus.UNSUPPORTED_MEDIA_TYPE, {"error": "send application/json"})
        try:
            n = int(self.headers.get("Content-Length", "0"))
        except ValueError:
            n = -1
        if not 0 < n <= MAX_BODY:
            return self._json(HTTPStatus.BAD_REQUEST, {"error": "missing or oversized body"})
        try:
            body = json.loads(self.rfile.read(n))
            if not isinstance(body, dict):
                raise ValueError("not an object")
        except ValueError as exc:
            return self._json(HTTPStatus.BAD_REQUEST, {"error": f"not JSON ({exc})"})
        route = {"/api/hull": self.server.hull, "/api/solve": self.server.solve}.get(self.path)
        if route is None:
            return self._json(HTTPStatus.NOT_FOUND, {"error": f"no endpoint {self.path}"})
        try:
            return self._json(HTTPStatus.OK, route(body))
        except TonguepipeError as exc:
            return self._json(HTTPStatus.BAD_REQUEST, {"error": str(exc)})
        except Exception as exc:  # a bug must not kill the server; the page shows the message
            log.exception("viewer server: %s failed", self.path)
            return self._json(HTTPStatus.INTERNAL_SERVER_ERROR, {"error": f"{type(exc).__name__}: {exc}"})


def make_server(vm, site: Path, port: int = DEFAULT_PORT, timeout: float | None = 900.0) -> ViewerServer:
    """A server for the built ``site`` of ``vm`` on 127.0.0.1:port (0: any free port); not yet serving."""
    try:
        return ViewerServer(vm, site, port, timeout)
    except OSError as exc:
        raise TonguepipeError(f"cannot listen on {HOST}:{port} ({exc.strerror or exc}); try --port") from exc
