"""Write ``fibre_rules.json.gz``: the quadrature tables of FEBio 4.11's fibre integration schemes, read from
the headers of an FEBio checkout (``FEBioMech/gauss.h``, ``gausskronrod.h``, ``geodesic.h``,
``triangle_sphere.h``; FEBio is MIT-licensed).

    python -m tonguepipe.solver.materials.make_fibre_rules FEBIO_CHECKOUT

Each table keeps the headers' numbers as C parses them: a literal is read by ``float`` (the same correctly
rounded value a C compiler gives it), and gauss.h's few constant expressions (``-sqrt(3.)/3.``, ``5./9.``)
are evaluated in the order C evaluates them, by a walk over their syntax tree (numbers, + − × ÷, sqrt).
The runtime (``materials/cfd.py``) takes cos/sin of the geodesic and triangle angles itself, as FEBio's
InitIntegrationRule does.
"""

from __future__ import annotations

import ast
import gzip
import json
import math
import re
import sys
from pathlib import Path

_ARRAY = re.compile(r"const\s+double\s+(\w+)\s*\[\s*\w+\s*\]\s*=\s*\{(.*?)\}\s*;", re.S)


def _value(text: str) -> float:
    """A C constant expression of gauss.h: numbers, unary minus, + − × ÷ and sqrt."""

    def ev(n):
        if isinstance(n, ast.Constant) and isinstance(n.value, (int, float)):
            return float(n.value)
        if isinstance(n, ast.UnaryOp) and isinstance(n.op, (ast.USub, ast.UAdd)):
            v = ev(n.operand)
            return -v if isinstance(n.op, ast.USub) else v
        if isinstance(n, ast.BinOp) and isinstance(n.op, (ast.Add, ast.Sub, ast.Mult, ast.Div)):
            a, b = ev(n.left), ev(n.right)
            return {ast.Add: a + b, ast.Sub: a - b, ast.Mult: a * b, ast.Div: a / b if b else math.nan}[type(n.op)]
        if (isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id == "sqrt"
                and len(n.args) == 1):
            return math.sqrt(ev(n.args[0]))
        raise ValueError(f"not a constant of gauss.h: {text!r}")

    src = re.sub(r"(\d)\.(?!\d)", r"\1.0", text.strip())      # C's "3." is Python's "3.0"
    return ev(ast.parse(src, mode="eval").body)


def arrays(path: Path) -> dict[str, list[float]]:
    """Every ``const double NAME[N] = {...};`` of a header."""
    text = re.sub(r"//[^\n]*", "", path.read_text(encoding="utf-8", errors="replace"))
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return {m.group(1): [_value(x) for x in m.group(2).split(",") if x.strip()] for m in _ARRAY.finditer(text)}


def tables(febio: Path) -> dict:
    mech = febio / "FEBioMech"
    g, gk, geo, tri = (arrays(mech / f) for f in ("gauss.h", "gausskronrod.h", "geodesic.h", "triangle_sphere.h"))
    out = {
        "gauss": {str(n): [g[f"gp{n}"], g[f"gw{n}"]] for n in range(1, 11)},
        "gauss-kronrod": {str(n): [gk[f"gp{n}"], gk[f"gw{n}"]] for n in (7, 11, 15, 19, 23, 27)},
        "geodesic": {res: [geo[f"THETA{s}"], geo[f"PHI{s}"], geo[f"AREA{s}"]] for res, s in (("low", "L"),
                                                                                            ("high", "H"))},
        "triangle": {},
    }
    for name in sorted((k for k in tri if k.startswith("THETA")), key=lambda k: int(k[5:])):
        n = name[5:]
        out["triangle"][n] = [tri[f"THETA{n}"], tri[f"PHI{n}"], tri[f"AREA{n}"]]
    for kind, rules in out.items():
        for key, cols in rules.items():
            if len({len(c) for c in cols}) != 1:
                raise ValueError(f"{kind} {key}: columns of unequal length")
    return out


def main(argv=None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print(__doc__.strip().splitlines()[3].strip(), file=sys.stderr)
        return 2
    data = {"source": "FEBio 4.11 FEBioMech/gauss.h, gausskronrod.h, geodesic.h, triangle_sphere.h (MIT)",
            **tables(Path(args[0]))}
    out = Path(__file__).with_name("fibre_rules.json.gz")
    with gzip.GzipFile(out, "wb", mtime=0) as f:
        f.write(json.dumps(data, separators=(",", ":")).encode())
    print(f"wrote {out.name}: {out.stat().st_size} bytes")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
