"""What a study's run folders say: counts by status, failures with reasons, wall time per run, and where the
results store says otherwise (a finished run not harvested yet; a row kept from before a rerun that has not
finished, as after an interrupted ``study run --force``)."""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from tonguepipe.layout.study import done_stamp, read_done

from .study import Study, load_study


@dataclass
class StudyStatus:
    name: str
    total: int
    counts: dict[str, int]
    failures: list[tuple[str, str, str]] = field(default_factory=list)  # (run_id, label, reason)
    wall_times: np.ndarray = field(default_factory=lambda: np.zeros(0))  # s, finished runs
    retried_ok: int = 0
    harvested: int | None = None
    paths: dict[str, int] = field(default_factory=dict)   # ok runs by solution path (done.json "path")
    verification: dict | None = None                       # verify.json (study run --verify N)
    #: runs whose folder and store row differ: "unharvested" (finished, the row older or pending) and
    #: "rerun" (no done.json now, the row holds an earlier result: a rerun that has not finished)
    store_differs: dict[str, int] = field(default_factory=dict)
    folder: str = ""
    #: the shared model's files changed since the runs were made (Study.model_changes)
    model_changed: list[str] = field(default_factory=list)
    #: why results.h5 could not be read as a whole store ("" if it could, or there is none)
    store_damaged: str = ""

    def text(self, show: int = 20) -> str:
        c = self.counts
        lines = [f"study {self.name}: {self.total} runs: {c.get('ok', 0)} ok, {c.get('failed', 0)} failed, "
                 f"{c.get('pending', 0)} pending"
                 + (f" ({self.retried_ok} ok only after the fixed-stepping retry)" if self.retried_ok else "")]
        if self.model_changed:
            lines.append(f"warning: the shared model changed after these runs were made "
                         f"({', '.join('model/' + c for c in self.model_changed)}): their results are the old "
                         f"model's; `study run` and `harvest` refuse the study until the model is put back or "
                         f"`tonguepipe study run {self.folder} --new-model` redoes the runs")
        if self.wall_times.size:
            w = self.wall_times
            lines.append(f"wall time per run: mean {w.mean():.2f} s, median {np.median(w):.2f} s, "
                         f"max {w.max():.2f} s, total {w.sum():.1f} s")
        if self.store_damaged:
            lines.append(f"warning: {self.store_damaged}")
        if self.harvested is not None:
            d = self.store_differs
            lines.append(f"results.h5: {self.harvested} runs harvested")
            if n := d.get("unharvested"):
                lines.append(f"  {n} finished run{'s are' if n > 1 else ' is'} not in results.h5 yet: "
                             f"tonguepipe harvest {self.folder}")
            if n := d.get("rerun"):
                lines.append(f"  {n} run{'s are' if n > 1 else ' is'} being redone: results.h5 keeps "
                             f"{'their' if n > 1 else 'its'} earlier result (counted above as pending) until the "
                             f"rerun finishes: tonguepipe study run {self.folder}")
        if self.paths and set(self.paths) != {"exact"}:
            lines.append("solved by: " + ", ".join(f"{n} {p}" for p, n in sorted(self.paths.items())))
        if self.verification is not None or set(self.paths) - {"exact", "fixed-step"}:
            from .verification import verify_text

            lines.append(verify_text(self.verification))
        for rid, label, why in self.failures[:show]:
            lines.append(f"  failed {rid}{f' ({label})' if label else ''}: {why}")
        if len(self.failures) > show:
            lines.append(f"  ... and {len(self.failures) - show} more failures")
        return "\n".join(lines)


def study_status(study: str | os.PathLike | Study) -> StudyStatus:
    st = study if isinstance(study, Study) else load_study(study)
    counts = {"ok": 0, "failed": 0, "pending": 0}
    failures, walls, retried, paths = [], [], 0, {}
    seen, stamps = set(), {}
    for k, rid in enumerate(st.run_ids):
        if rid in seen:
            continue
        seen.add(rid)
        stamps[rid] = done_stamp(st.run(rid).done)
        done = read_done(st.run_dir(rid))
        if done is None:
            counts["pending"] += 1
            continue
        s = done.get("status", "failed")
        counts[s] = counts.get(s, 0) + 1
        walls.append(float(done.get("wall_time", np.nan)))
        if s != "ok":
            failures.append((rid, st.labels[k], done.get("reason", "")))
        else:
            path = str(done.get("path", "exact"))
            paths[path] = paths.get(path, 0) + 1
            retried += len(done.get("attempts", [])) > 1
    harvested, differs, damaged = None, {}, ""
    store = st.files.store
    if store.exists():
        try:
            from tonguepipe.store import open_results

            with open_results(store) as r:
                harvested = r.completed
                rows = {rid: (str(s), str(p)) for rid, s, p in zip(r.run_id, r.status, r.done_stamp, strict=True)}
        except Exception as exc:  # status must work even when the store is being written
            from tonguepipe.store import StoreDamaged

            harvested, rows = None, {}
            damaged = str(exc) if isinstance(exc, StoreDamaged) else ""
        for rid, stamp in stamps.items():
            row_status, row_stamp = rows.get(rid, ("pending", ""))
            if stamp and stamp != row_stamp:
                differs["unharvested"] = differs.get("unharvested", 0) + 1
            elif not stamp and row_status != "pending":
                differs["rerun"] = differs.get("rerun", 0) + 1
    from .verification import read_verify

    return StudyStatus(st.name, len(seen), counts, failures, np.array(walls, dtype=float), retried, harvested,
                       paths, read_verify(st), differs, str(st.folder), st.model_changes(), damaged)
