"""`tonguepipe viewer serve`: the study's viewer on http://127.0.0.1:PORT/, with the server-side helpers.

The server binds to 127.0.0.1 only and serves the site built into ``<study>/viewer/site`` under a random
token drawn when it starts: ``http://127.0.0.1:PORT/<token>/`` is the page (the address the command prints),
and every other path is a 404. Three JSON endpoints sit beside the files:

- ``GET api/info``: tells the page it is served (so it shows "Solve this" and asks the server for the hull);
- ``POST api/hull`` ``{"params": [...]}``: the point-in-hull test (the hull's gauge, ``ViewerModel.inside``) for a
  study whose hull sample is too large to ship with the page, ``{"inside": bool}``;
- ``POST api/solve`` ``{"activations": {control: MPa}}``: the FE posture (``fe.solve_posture``),
  ``{"positions": [3n mm], "source", "run_id", "seconds", "reused"}``; one solve at a time.

Only the site's own four files are served (opened without following a symbolic link, regular files only; no
folder listing). Requests from other sites are refused: the Host header must name this server (against DNS
rebinding); a page of another origin cannot know the token, so a ``<script src>`` of ``data.js`` gets a
404, and the browser itself is told not to hand our answers to another origin (``Cross-Origin-Resource-Policy:
same-origin``, a ``Sec-Fetch-Site`` other than same-origin is a 403); a POST must be ``application/json``
(which a cross-site form cannot send without a CORS preflight, which this server never grants).
Every request gets an answer: a malformed one (a NUL or control character in the path, a body over
MAX_BODY bytes or nested deeper than MAX_DEPTH, a number out of float range, NaN) is a 400 with a JSON
``{"error": ...}``, never a dropped connection.
"""

from __future__ import annotations

import json
import logging
import math
import os
import secrets
import stat
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote

import numpy as np

from tonguepipe.errors import TonguepipeError

from .site import DATA_FILE, STATIC_FILES

log = logging.getLogger(__name__)

HOST = "127.0.0.1"
DEFAULT_PORT = 8765
MAX_BODY = 1 << 16
#: A request body's deepest nesting of arrays and objects (the endpoints need 2).
MAX_DEPTH = 16
#: The longest path of a request (the site's names and endpoints are short).
MAX_PATH = 1024
#: The files the server serves: the site's own (site.py writes them), nothing else of its folder.
SITE_FILES = frozenset((*STATIC_FILES, DATA_FILE))
CONTENT_TYPES = {".html": "text/html; charset=utf-8", ".css": "text/css; charset=utf-8",
                 ".js": "text/javascript; charset=utf-8"}


class ViewerServer(ThreadingHTTPServer):
    daemon_threads = True

    def __init__(self, vm, site: Path, port: int = DEFAULT_PORT, timeout: float | None = 900.0):
        self.vm = vm
        self.site = Path(site)
        self.solve_timeout = timeout
        self.solve_lock = threading.Lock()
        #: the page and everything it loads live under /<token>/: a page of another site cannot guess it
        self.token = secrets.token_urlsafe(16)
        super().__init__((HOST, port), _Handler)

    @property
    def url(self) -> str:
        return f"http://{HOST}:{self.server_address[1]}/{self.token}/"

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


class _Handler(BaseHTTPRequestHandler):
    """Every request is answered: a file of the site, an endpoint's JSON, or an error as JSON (400 for a
    malformed request); nothing else on disk is reachable."""

    server: ViewerServer
    default_request_version = "HTTP/1.0"   # so that the answer to a garbled request line has a status line

    def version_string(self) -> str:
        return "tonguepipe-viewer"

    def log_message(self, fmt, *args):  # quiet: the CLI prints the URL, not every request
        log.debug("%s " + fmt, self.address_string(), *args)

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        # a page of another origin may neither read (CORP) nor embed-and-guess (no Referer with the token) us
        self.send_header("Cross-Origin-Resource-Policy", "same-origin")
        self.send_header("Referrer-Policy", "no-referrer")
        self.send_header("X-Content-Type-Options", "nosniff")
        super().end_headers()

    def send_error(self, code, message=None, explain=None):
        """http.server's own errors (a malformed request line, an unknown method) as JSON, like ours."""
        self.close_connection = True
        self._json(code, {"error": message or HTTPStatus(code).phrase})

    def _host_ok(self) -> bool:
        port = self.server.server_address[1]
        return self.headers.get("Host", "") in (f"{HOST}:{port}", f"localhost:{port}")

    def _json(self, status: int, obj: dict, head: bool = False) -> None:
        data = json.dumps(obj, allow_nan=False).encode()
        self.send_response(status)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        if not head and self.command != "HEAD":
            self.wfile.write(data)

    def _route(self) -> str | None:
        """The request's path inside this server's token (``""`` = the page), after checks; None once an
        error has been answered."""
        if not self._host_ok():
            self._json(HTTPStatus.FORBIDDEN, {"error": "wrong Host header"})
            return None
        if self.headers.get("Sec-Fetch-Site", "same-origin") not in ("same-origin", "none"):
            self._json(HTTPStatus.FORBIDDEN, {"error": "requests from other sites are refused"})
            return None
        try:
            path = unquote(self.path.split("?", 1)[0].split("#", 1)[0], errors="strict")
        except UnicodeDecodeError:
            path = None
        if path is None or any(c < " " or c == "\x7f" for c in path) or len(path) > MAX_PATH:
            self._json(HTTPStatus.BAD_REQUEST, {"error": "malformed path"})
            return None
        prefix = f"/{self.server.token}"
        if path == prefix:   # the page's relative URLs need the slash
            self.send_response(HTTPStatus.MOVED_PERMANENTLY)
            self.send_header("Location", prefix + "/")
            self.send_header("Content-Length", "0")
            self.end_headers()
            return None
        if not path.startswith(prefix + "/"):
            self._json(HTTPStatus.NOT_FOUND, {"error": "not found: open the address `tonguepipe viewer serve` "
                                                       "printed (it holds this server's token)"})
            return None
        return path[len(prefix) + 1:]

    def do_GET(self):
        self._safely(self._get)

    def do_HEAD(self):
        self._safely(self._get)

    def do_POST(self):
        self._safely(self._post)

    def _safely(self, handler) -> None:
        try:
            handler()
        except (ConnectionError, TimeoutError):   # the client went away: nothing to answer
            self.close_connection = True
        except Exception as exc:  # a bug must not drop the request or kill the server; the page shows it
            log.exception("viewer server: %s %s failed", self.command, self.path)
            self._json(HTTPStatus.INTERNAL_SERVER_ERROR, {"error": f"{type(exc).__name__}: {exc}"})

    def _get(self):
        route = self._route()
        if route is None:
            return
        if route == "api/info":
            return self._json(HTTPStatus.OK, self.server.info())
        if route.startswith("api/"):
            return self._json(HTTPStatus.NOT_FOUND, {"error": f"no endpoint {route}"})
        data = _site_file(self.server.site, route or "index.html")
        if data is None:
            return self._json(HTTPStatus.NOT_FOUND, {"error": f"not found: {route}"})
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", CONTENT_TYPES[Path(route or "index.html").suffix])
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(data)

    def _post(self):
        route = self._route()
        if route is None:
            return
        if self.headers.get("Content-Type", "").split(";")[0].strip() != "application/json":
            return self._json(HTTPStatus.UNSUPPORTED_MEDIA_TYPE, {"error": "send application/json"})
        try:
            n = int(self.headers.get("Content-Length", "0"))
        except ValueError:
            n = -1
        if not 0 < n <= MAX_BODY:
            self.close_connection = True   # an unread body must not be taken for the next request
            return self._json(HTTPStatus.BAD_REQUEST, {"error": f"missing or oversized body (at most {MAX_BODY} "
                                                                "bytes)"})
        try:
            body = parse_body(self.rfile.read(n))
        except ValueError as exc:
            return self._json(HTTPStatus.BAD_REQUEST, {"error": str(exc)})
        endpoint = {"api/hull": self.server.hull, "api/solve": self.server.solve}.get(route)
        if endpoint is None:
            return self._json(HTTPStatus.NOT_FOUND, {"error": f"no endpoint {route}"})
        try:
            return self._json(HTTPStatus.OK, endpoint(body))
        except TonguepipeError as exc:
            return self._json(HTTPStatus.BAD_REQUEST, {"error": str(exc)})


def _site_file(site: Path, name: str) -> bytes | None:
    """The bytes of one of the site's own files (SITE_FILES), opened without following a symbolic link and
    only if it is a regular file; None for anything else (other names, folders, links, devices)."""
    if name not in SITE_FILES:
        return None
    try:
        fd = os.open(site / name, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    except OSError:
        return None
    with os.fdopen(fd, "rb") as fh:
        if not stat.S_ISREG(os.fstat(fh.fileno()).st_mode):
            return None
        return fh.read()


def _finite(text: str) -> float:
    v = float(text)
    if not math.isfinite(v):
        raise ValueError(f"number out of range: {text[:20]}{'...' if len(text) > 20 else ''}")
    return v


def _no_constant(name: str):
    raise ValueError(f"not JSON: {name} is not a number")


def _depth(data: bytes) -> int:
    """The deepest nesting of arrays and objects in a JSON text (strings skipped), without parsing it."""
    depth = deepest = 0
    in_string = escaped = False
    for b in data:
        if in_string:
            if escaped:
                escaped = False
            elif b == 0x5C:   # backslash
                escaped = True
            elif b == 0x22:   # quote
                in_string = False
        elif b == 0x22:
            in_string = True
        elif b in (0x5B, 0x7B):
            depth += 1
            deepest = max(deepest, depth)
        elif b in (0x5D, 0x7D):
            depth -= 1
    return deepest


def parse_body(data: bytes) -> dict:
    """A request body: a JSON object, nested at most MAX_DEPTH deep, every number finite (JSON's integers
    as floats: the endpoints take levels and parameters), no NaN or Infinity; else ValueError saying why."""
    if b"\0" in data:
        raise ValueError("not JSON: a NUL byte")
    if _depth(data) > MAX_DEPTH:
        raise ValueError(f"not JSON for this server: nested deeper than {MAX_DEPTH}")
    try:
        body = json.loads(data, parse_int=_finite, parse_float=_finite, parse_constant=_no_constant)
    except ValueError as exc:
        raise ValueError(str(exc) if str(exc).startswith(("number out of range", "not JSON")) else
                         f"not JSON ({exc})") from None
    if not isinstance(body, dict):
        raise ValueError("not JSON object")
    return body


def make_server(vm, site: Path, port: int = DEFAULT_PORT, timeout: float | None = 900.0) -> ViewerServer:
    """A server for the built ``site`` of ``vm`` on 127.0.0.1:port (0: any free port); not yet serving."""
    try:
        return ViewerServer(vm, site, port, timeout)
    except OSError as exc:
        raise TonguepipeError(f"cannot listen on {HOST}:{port} ({exc.strerror or exc}); try --port") from exc
