"""A study's verification record (``verify.json``, written by `study run --verify N`): reader and one-line
summary for `study status` and the report. The re-solving itself is :mod:`tonguepipe.dispatch.verify`."""

from __future__ import annotations

import json

#: max |Δu| ≤ TOLERANCE · max |u| against FEBio's path (issue 11's target).
TOLERANCE = 1e-5


def read_verify(st) -> dict | None:
    """The study's verify.json, or None if it has none (or it is unreadable)."""
    try:
        return json.loads(st.files.verify.read_text())
    except (OSError, ValueError):
        return None


def verify_text(rec: dict | None) -> str:
    """One line for `study run --verify` and `study status`."""
    if rec is None:
        return "verification: none (study run --verify N re-solves N runs along FEBio's path)"
    if not rec.get("n_verified") and not rec.get("n_failed"):
        return "verification: no run to verify (every run was solved along FEBio's path)"
    worst = "n/a" if rec.get("max_rel_du") is None else f"{rec['max_rel_du']:.2e}"
    head = (f"verification: {rec['n_verified']} run(s) re-solved along FEBio's path, max |Δu| = "
            f"{worst} of max |u| (tolerance {rec['tolerance']:.0e})")
    if rec.get("max_rel_du_equilibrium") is not None:
        head += (f"; from the tight equilibrium: runs {rec['max_rel_du_equilibrium']:.2e}, FEBio's path "
                 f"{rec['max_plain_rel_du_equilibrium']:.2e}")
    if rec.get("n_failed"):
        head += f"; {rec['n_failed']} re-solve(s) failed"
    return head + (": passed" if rec.get("passed") else ": VERIFICATION FAILED")


