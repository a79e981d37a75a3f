"""The per-run function every dispatch target calls: run a deck, judge it from its log, retry once with
the fallback stepping (docs/design/deck-conventions.md §3: fixed 20 x 0.005 s), and write done.json last, atomically.

A failure keeps its reason (timeout, crash, negative Jacobian, error termination) in done.json and in the
run's history.jsonl; nothing is dropped. A run folder without done.json is unfinished and reruns.

One solver per run: the worker holds the run folder's lock (flock) while it works, so a second process
given the same run (two `study run` at once, Slurm array tasks, a stray worker) reports it ``busy`` and
leaves it alone; and a run finished by someone else since it was selected (its done.json changed) is
``skipped``, not solved twice.

Nothing in a run folder is trusted (issue 26): a run folder that is not a folder (a file, a symbolic link,
gone) fails that run alone, with a reason and no done.json; decks whose content no longer gives the run's id
(edited since `study create`) fail the run; temporary files a kill left are removed once the run is held.
"""

from __future__ import annotations

import errno
import json
import os
import socket
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from tonguepipe import locks
from tonguepipe.backends import get_backend
from tonguepipe.backends.base import SolverRun
from tonguepipe.backends.settings import SolveSettings
from tonguepipe.errors import BusyError, InputFileError, TonguepipeError
from tonguepipe.layout.study import RunDir, real_folder, run_id_of
from tonguepipe.studies.archive import archive_run, parse_log

#: Statuses of a record that did not run the solver: another process holds the run / has finished it.
NOT_RUN = ("busy", "skipped")


@dataclass(frozen=True)
class RunTask:
    """Everything a worker needs for one run (picklable; no open files, no study object)."""

    run_dir: str
    run_id: str
    #: how the run is solved: backend, strategy, timeout and threads per attempt, plot file
    solve: SolveSettings = field(default_factory=SolveSettings)
    fallback: bool = True
    #: archive as the run ends: final arrays to final.npz, logs gzipped without their data rows, so a big
    #: study never holds every run's text log at once
    archive: bool = True
    #: the run's done.json as it was when the run was selected (RunDir.done_stamp; "" = none): if it has
    #: changed when the worker gets the run, another process has finished it meanwhile
    seen: str = ""
    #: the study's model hash (study.json): with the decks it must give the run's id ("" = not checked)
    model_hash: str = ""


def judge(sr: SolverRun) -> dict:
    """One attempt's verdict from what the backend saw and what its log says (the parsed log, if any,
    under the private key ``_log``)."""
    attempt = {"returncode": sr.returncode, "wall_time": round(sr.wall_time, 4), "log": sr.log.name,
               "message": sr.message, "counters": list(sr.counters) if sr.counters else None}
    if sr.timed_out:
        return {**attempt, "status": "failed", "reason": "timeout"}
    if not sr.log.exists():
        why = f"crash (exit code {sr.returncode}, no log)" if sr.returncode else "no log written"
        if sr.message:
            why += f": {sr.message}"
        return {**attempt, "status": "failed", "reason": why}
    try:
        lg = parse_log(sr.log)
    except (InputFileError, TonguepipeError) as exc:
        return {**attempt, "status": "failed", "reason": f"unreadable log: {exc}"}
    attempt["_log"] = lg
    if lg.counters:
        attempt["counters"] = list(lg.counters)
    if lg.ok and sr.returncode == 0 and lg.final("ux;uy;uz") is not None:
        return {**attempt, "status": "ok", "reason": ""}
    if lg.ok and lg.final("ux;uy;uz") is None:
        return {**attempt, "status": "failed", "reason": "no displacement record in the log"}
    if lg.termination == "none" and sr.returncode < 0:
        reason = f"crash (killed by signal {-sr.returncode})"
    elif lg.termination == "none":
        reason = f"crash (exit code {sr.returncode}, log ends without a termination line)"
    else:
        reason = lg.reason
    return {**attempt, "status": "failed", "reason": reason, "negative_jacobians": lg.negative_jacobians}


def execute_run(task: RunTask) -> dict:
    """Run one study run to completion (with its one fallback retry) and write its done.json.

    Returns the done record: status, reason, attempts, counters, wall_time (s, solver time summed over
    attempts), log (relative path of the attempt that counts), path (which solution path produced the
    answer: exact, fast, family, fast-fallback, exact-fallback, fixed-step; each attempt has its own, and the family
    strategy's details under ``solve``), overhead (s spent here beyond the solver);
    or, without running anything, {run_id, status: "busy" | "skipped", reason}.
    """
    run = RunDir(Path(task.run_dir))
    try:
        real_folder(run.folder, "run folder")
        with locks.hold(run.lock, f"run {task.run_id}"):
            if run.done_stamp() != task.seen:
                return {"run_id": task.run_id, "status": "skipped", "reason": "finished meanwhile by another process"}
            run.remove_temporaries()  # left by a kill or a full disk (we hold the run: none is live)
            changed = _identity_problem(task, run)
            if changed:
                return _fail_without_solving(task, run, changed)
            return _execute(task, run)
    except BusyError as exc:  # the lock is taken: another process solves this run now
        return {"run_id": task.run_id, "status": "busy", "reason": str(exc)}
    except InputFileError as exc:  # the run folder is not one: this run fails, the study goes on
        return {"run_id": task.run_id, "status": "failed",
                "reason": f"{exc}; recreate the run folder with `tonguepipe study create` (same arguments)"}


def _identity_problem(task: RunTask, run: RunDir) -> str:
    """Why the run's decks are not the run's any more ("" if they are): the id is their content address."""
    for p in (*run.decks, run.fallback_deck.parent, run.log, run.fallback_deck.parent / run.log.name):
        if p.is_symlink():
            return f"{p.relative_to(run.folder)} is a symbolic link; refused (nothing is followed out of a study)"
    if not task.model_hash:
        return ""
    try:
        now = run_id_of(run.decks, task.model_hash)
    except OSError as exc:
        return f"a deck is unreadable ({exc.strerror or exc}: {exc.filename})"
    if now != task.run_id:
        return f"its decks changed after `study create` wrote them (they now give run id {now})"
    return ""


def _fail_without_solving(task: RunTask, run: RunDir, reason: str) -> dict:
    done = {"run_id": task.run_id, "status": "failed", "reason": reason, "message": "", "counters": [0, 0, 0, 0],
            "wall_time": 0.0, "attempts": [], "backend": task.solve.backend,
            "finished": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    _append_history(run, done)
    run.write_done(done)
    return done


def _append_history(run: RunDir, done: dict) -> None:
    """One line in history.jsonl, never through a symbolic link (a planted link would write outside)."""
    line = json.dumps({k: done.get(k) for k in ("status", "reason", "wall_time", "backend", "finished")}) + "\n"
    try:
        fd = os.open(run.history, os.O_WRONLY | os.O_APPEND | os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC, 0o666)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise InputFileError(f"{run.history}: a symbolic link; refused") from None
        raise
    try:
        os.write(fd, line.encode())
    finally:
        os.close(fd)


def _execute(task: RunTask, run: RunDir) -> dict:
    t_start = time.perf_counter()
    run_dir = run.folder
    backend = get_backend(task.solve.backend, **task.solve.backend_options())
    if run.done.exists():
        run.done.unlink()  # a forced rerun: the new verdict replaces the old (both stay in history.jsonl)
    attempts = []
    decks = [("auto", run.deck)]
    if task.fallback and run.fallback_deck.is_file():
        decks.append(("fixed", run.fallback_deck))
    for stepping, deck in decks:
        log = run.log_of(deck)
        for old in (log, log.with_name(log.name + ".gz")):
            if old.exists() or old.is_symlink():
                old.unlink()
        cpu0 = _cpu_seconds()
        # the fixed-step retry is the last resort: FEBio's path on the fixed-step deck, whatever the strategy
        sr = backend.run(deck, log=log, timeout=task.solve.timeout, threads=task.solve.threads,
                         strategy="exact" if stepping == "fixed" else None)
        cpu = _cpu_seconds() - cpu0
        verdict = judge(sr)
        verdict["cpu_time"] = round(cpu, 4)
        verdict["stepping"] = stepping
        verdict["path"] = "fixed-step" if stepping == "fixed" else sr.path
        if sr.detail:
            verdict["solve"] = sr.detail
        verdict["log"] = str(log.relative_to(run_dir))
        attempts.append(verdict)
        if verdict["status"] == "ok":
            break
    parsed = [a.pop("_log", None) for a in attempts]
    last = attempts[-1]
    solver_wall = sum(a["wall_time"] for a in attempts)
    done = {
        "run_id": task.run_id,
        "status": last["status"],
        "reason": "" if last["status"] == "ok" else "; ".join(f"{a['stepping']}: {a['reason']}" for a in attempts),
        "message": "retried with fixed stepping" if len(attempts) > 1 and last["status"] == "ok" else "",
        "log": last["log"],
        "counters": last.get("counters") or [0, 0, 0, 0],
        "wall_time": round(solver_wall, 4),
        "cpu_time": round(sum(a["cpu_time"] for a in attempts), 4),
        "attempts": attempts,
        "path": last["path"],
        "backend": task.solve.backend,
        "threads": task.solve.threads,
        "host": socket.gethostname(),
        "pid": os.getpid(),
        "finished": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    if task.archive:
        archive_run(run_dir, done, log=parsed[-1])
    done["overhead"] = round(time.perf_counter() - t_start - solver_wall, 4)
    _append_history(run, done)
    run.write_done(done)  # last: the run is now finished
    return done


def _cpu_seconds() -> float:
    """CPU seconds used so far by this process (all threads) and its waited-for children (a solver
    subprocess): unlike wall time, this does not grow when other jobs share the cores."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def task_dict(task: RunTask) -> dict:
    return asdict(task)
