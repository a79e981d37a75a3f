"""Slurm target: a job array whose task i runs ``tonguepipe study run STUDY --runs-from LIST --slice i/n``,
and a harvest job that runs after the whole array (``--dependency=afterany``).

Submit now, harvest later: each array task writes its runs' done.json files; the harvest job (or
``tonguepipe harvest``) puts them into the store. Every submission is one line of
``<study>/slurm/submissions.jsonl`` (job ids, resources), which ``study status`` reads to ask ``sacct``
(or, where accounting is off, ``squeue``) how the jobs are doing. Resubmitting submits only the runs that
are not finished, spread evenly over the new array: that is how a half-finished array resumes.

Every value written into a script is quoted for its place (``#SBATCH`` lines as sbatch reads them, the
command line with :func:`shlex.quote`) or refused (control characters), so no study name or path can
inject a command.
"""

from __future__ import annotations

import json
import re
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

from tonguepipe.atomic import atomic_write_text
from tonguepipe.backends.base import THREAD_VARIABLES
from tonguepipe.backends.settings import SolveSettings
from tonguepipe.errors import DispatchError
from tonguepipe.family.schedule import family_order
from tonguepipe.studies import Study

from .resources import ClusterResources, check_value, directive_value, format_time
from .selection import RunSummary, select_tasks

SUBMISSIONS = "submissions.jsonl"
#: States of a job that has ended (sacct's words); any other state means it is still queued or running.
ENDED = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "OUT_OF_MEMORY", "NODE_FAIL", "PREEMPTED",
         "BOOT_FAIL", "DEADLINE", "REVOKED"}
#: Ended states that mean the task was stopped by a limit or the system, not by its own exit.
STOPPED = {"TIMEOUT", "OUT_OF_MEMORY", "NODE_FAIL", "PREEMPTED", "BOOT_FAIL", "DEADLINE", "CANCELLED"}
#: The harvest job asks for this much, whatever the study (it reads one run at a time).
HARVEST_MEM_MB = 1024
HARVEST_TIME_PER_RUN_S = 0.2


def tonguepipe_command() -> list[str]:
    """How a batch job starts this tonguepipe: the console script beside this interpreter (the venv on
    the shared filesystem), else the one on PATH, else ``python -m tonguepipe``."""
    exe = Path(sys.executable).with_name("tonguepipe")
    if exe.exists():
        return [str(exe)]
    found = shutil.which("tonguepipe")
    return [found] if found else [sys.executable, "-m", "tonguepipe"]


def job_name(st: Study, suffix: str = "") -> str:
    """``tp-<study>``: the study name reduced to characters every Slurm tool shows as they are."""
    return "tp-" + re.sub(r"[^A-Za-z0-9_.-]", "_", st.name)[:60] + suffix


def _directives(pairs: list[tuple[str, str | None]], extra: tuple[str, ...]) -> str:
    lines = [f"#SBATCH --{k}={directive_value(v, '--' + k)}" for k, v in pairs if v is not None]
    lines += [f"#SBATCH {o}" for o in extra]
    return "\n".join(lines)


def _resource_pairs(res: dict) -> list[tuple[str, str | None]]:
    return [("time", res["time"]), ("mem", res["mem"]), ("partition", res.get("partition")),
            ("account", res.get("account"))]


def job_script(st: Study, solve: SolveSettings, *, n_tasks: int, run_list: Path, resources: dict,
               force: bool = False) -> str:
    """The text of the sbatch script for ``n_tasks`` array tasks over the runs listed in ``run_list``, each
    run solved as ``solve`` says."""
    backend, timeout, threads = solve.backend, solve.timeout, solve.threads
    plot, strategy = solve.plot, solve.strategy.name
    folder = st.folder.resolve()
    logs = st.files.slurm.resolve()
    cmd = [*tonguepipe_command(), "study", "run", str(folder), "--target", "local", "--jobs", "1",
           "--threads", str(int(threads)), "--backend", backend, "--quiet", "--no-harvest",
           "--runs-from", str(run_list)]
    if timeout:
        cmd += ["--timeout", repr(float(timeout))]
    if force:
        cmd += ["--force"]
    if plot:
        cmd += ["--plot"]
    if strategy != "exact":
        cmd += ["--strategy", strategy]
    for part in cmd:
        check_value(part, "job script argument")
    line = " ".join(shlex.quote(c) for c in cmd) + f' --slice "${{SLURM_ARRAY_TASK_ID}}/{int(n_tasks)}"'
    array = f"0-{int(n_tasks) - 1}" + (f"%{int(resources['throttle'])}" if resources.get("throttle") else "")
    head = _directives([("job-name", job_name(st)), ("array", array), ("ntasks", "1"),
                        ("cpus-per-task", str(int(threads))), *_resource_pairs(resources),
                        ("output", f"{logs}/task-%A_%a.out"), ("chdir", str(Path.cwd()))],
                       tuple(resources.get("sbatch_opts", ())))
    exports = "\n".join(f"export {v}={int(threads)}" for v in THREAD_VARIABLES)
    return f"""#!/bin/bash
{head}
# tonguepipe study {check_value(st.name, 'study name')}: {resources['runs']} runs in {int(n_tasks)} array tasks,
# up to {resources['runs_per_task']} runs per task; time {resources['time']} ({resources['time_from']}), memory
# {resources['mem']} ({resources['mem_from']}) per task. The harvest job (harvest.sh) runs after the array.
# Resume a half-finished array: run `tonguepipe study run {folder} --target slurm` again.
set -euo pipefail
{exports}
: "${{SLURM_ARRAY_TASK_ID:?run this script with sbatch (or set SLURM_ARRAY_TASK_ID)}}"
{line}
"""


def harvest_script(st: Study, resources: dict) -> str:
    """The text of the sbatch script of the harvest job (submitted with --dependency=afterany)."""
    folder = st.folder.resolve()
    n_runs = len(set(st.run_ids))
    res = {**resources, "time": format_time(max(600, 300 + HARVEST_TIME_PER_RUN_S * n_runs)),
           "mem": f"{HARVEST_MEM_MB}M"}
    head = _directives([("job-name", job_name(st, "-harvest")), ("ntasks", "1"), ("cpus-per-task", "1"),
                        *_resource_pairs(res), ("output", f"{st.files.slurm.resolve()}/harvest-%j.out"),
                        ("chdir", str(Path.cwd()))], tuple(resources.get("sbatch_opts", ())))
    cmd = " ".join(shlex.quote(check_value(c, "job script argument"))
                   for c in [*tonguepipe_command(), "harvest", str(folder)])
    return f"""#!/bin/bash
{head}
# tonguepipe study {check_value(st.name, 'study name')}: harvest the runs' results into results.h5
set -euo pipefail
{cmd}
"""


def submissions(st: Study) -> list[dict]:
    """Every submission of the study, oldest first (lines of slurm/submissions.jsonl)."""
    path = st.files.slurm / SUBMISSIONS
    out = []
    try:
        lines = path.read_text().splitlines()
    except OSError:
        return []
    for ln in lines:
        try:
            rec = json.loads(ln)
        except (json.JSONDecodeError, RecursionError):
            continue  # a line cut by a kill; the others still count
        if isinstance(rec, dict):  # anything else was not written by us (e.g. `[1,2]`): skipped as well
            out.append(rec)
    return out


def _sbatch_exe(script: Path) -> str:
    sbatch = shutil.which("sbatch")
    if sbatch is None:
        raise DispatchError(f"sbatch not found on PATH; the job script is written at {script}: submit it on the cluster")
    return sbatch


def sbatch_test(script: Path, what: str) -> None:
    """``sbatch --test-only``: would Slurm take this job? :class:`DispatchError` with its reason if not."""
    proc = subprocess.run([_sbatch_exe(script), "--test-only", str(script)], capture_output=True, text=True)
    if proc.returncode != 0:
        why = (proc.stderr.strip() or proc.stdout.strip()).splitlines()
        raise DispatchError(f"Slurm refuses {what} ({script}): {why[-1] if why else f'exit code {proc.returncode}'}")


def _sbatch(args: list[str], script: Path) -> str:
    sbatch = _sbatch_exe(script)
    proc = subprocess.run([sbatch, "--parsable", *args, str(script)], capture_output=True, text=True)
    if proc.returncode != 0:
        why = (proc.stderr.strip() or proc.stdout.strip()).splitlines()
        raise DispatchError(f"sbatch {script} failed: {why[-1] if why else f'exit code {proc.returncode}'}")
    return proc.stdout.strip().split(";")[0]


def submit_array(st: Study, settings) -> RunSummary:
    """``settings``: a :class:`tonguepipe.dispatch.settings.RunSettings` (not imported here: the settings
    check a Dask cluster's options, and dask_cluster uses this module). Write the array script (array size = min(jobs, runs to do): ``settings.target.array_size`` or
    ``settings.jobs``), the harvest script and the run list under ``<study>/slurm/``, and submit them with
    sbatch (the harvest job after the array) unless ``settings.target.submit`` is off."""
    solve, target, force = settings.solve, settings.target, settings.runs.force
    jobs, timeout, threads = target.array_size or settings.jobs, solve.timeout, solve.threads
    resources, submit, harvest = target.resources, target.submit, settings.harvest
    todo = select_tasks(st, solve, force=force)
    if solve.strategy.name == "family":   # basis-building runs first in the list, so every task's slice starts with some
        todo = family_order(st, todo)
    summary = RunSummary(total=len(set(st.run_ids)), selected=len(todo))
    if not todo:
        return summary
    n_tasks = max(1, min(int(jobs), len(todo)))
    per_task = -(-len(todo) // n_tasks)
    res = (resources or ClusterResources()).resolve(st, per_task, timeout=timeout, threads=threads)
    res["runs"] = len(todo)
    folder = st.files.slurm
    folder.mkdir(exist_ok=True)
    _remove_leftovers(st)
    k = len(submissions(st)) + 1
    run_list = (folder / f"runs-{k}.txt").resolve()
    atomic_write_text(run_list, "".join(t.run_id + "\n" for t in todo))
    script = folder / "job.sh"
    atomic_write_text(script, job_script(st, solve, n_tasks=n_tasks, run_list=run_list, resources=res,
                                         force=force))
    script.chmod(0o755)
    hscript = folder / "harvest.sh"
    atomic_write_text(hscript, harvest_script(st, res))
    hscript.chmod(0o755)
    summary.script = str(script)
    summary.resources = {**res, "n_tasks": n_tasks, "harvest_script": str(hscript), "run_list": str(run_list)}
    if not submit:
        return summary
    summary.job_id = _sbatch([], script)
    if harvest:
        summary.harvest_job_id = _sbatch([f"--dependency=afterany:{summary.job_id}", "--kill-on-invalid-dep=yes"],
                                         hscript)
    record = {"submission": k, "array_job": summary.job_id, "harvest_job": summary.harvest_job_id,
              "n_tasks": n_tasks, "runs": len(todo), "run_list": str(run_list),
              "submitted": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
              "time": res["time"], "mem": res["mem"], "threads": int(threads)}
    with open(folder / SUBMISSIONS, "a") as fh:
        fh.write(json.dumps(record) + "\n")
    return summary


def _remove_leftovers(st: Study) -> None:
    """What an earlier submission that was refused or killed left in slurm/ (issue 26): run lists that no
    submission names, temporary files of the atomic writes. Called holding the study's lock."""
    folder = st.files.slurm
    named = {Path(str(r.get("run_list", ""))).name for r in submissions(st) if isinstance(r, dict)}
    for p in folder.iterdir():
        if (p.name.startswith(".") or (p.name.startswith("runs-") and p.suffix == ".txt" and p.name not in named)) \
                and p.is_file():
            p.unlink()


# ------------------------------------------------------------------------------------ status (sacct)


def _rss_mb(text: str) -> float | None:
    m = re.match(r"^([\d.]+)([KMGT]?)$", text.strip())
    if not m:
        return None
    return float(m.group(1)) * {"": 1 / 2**20, "K": 1 / 1024, "M": 1, "G": 1024, "T": 2**20}[m.group(2)]


def _count_range(spec: str) -> int:
    """How many array tasks a collapsed id such as ``[3-9%2]`` or ``[1,4-5]`` stands for."""
    spec = spec.strip("[]").split("%")[0]
    n = 0
    for part in spec.split(","):
        a, _, b = part.partition("-")
        n += (int(b) - int(a) + 1) if b else 1
    return n


def parse_sacct(text: str, array_job: str, harvest_job: str | None) -> dict:
    """sacct --parsable2 --noheader --format=JobID,State,ExitCode,ElapsedRaw,MaxRSS -> per-task states,
    the harvest job's state, the longest elapsed time (s) and the largest MaxRSS (MB) of the array's tasks."""
    tasks: dict[str, str] = {}
    pending_collapsed = 0
    exit_codes: dict[str, str] = {}
    harvest_state = None
    max_elapsed = 0
    max_rss = 0.0
    for ln in text.splitlines():
        parts = ln.split("|")
        if len(parts) < 5:
            continue
        jid, state, code, elapsed, rss = parts[:5]
        state = state.split()[0] if state else "UNKNOWN"
        base, _, step = jid.partition(".")
        if base.startswith(array_job + "_"):
            task = base[len(array_job) + 1:]
            if not step:
                if task.startswith("["):
                    pending_collapsed += _count_range(task)
                else:
                    tasks[task] = state
                    exit_codes[task] = code
                    if elapsed.isdigit():
                        max_elapsed = max(max_elapsed, int(elapsed))
            mb = _rss_mb(rss) if rss else None
            if mb is not None:
                max_rss = max(max_rss, mb)
        elif base == array_job and not step:
            pending_collapsed += 1  # the whole array not started yet shows as one line
        elif harvest_job and base == harvest_job and not step:
            harvest_state = state
    states: dict[str, int] = {}
    for s in tasks.values():
        states[s] = states.get(s, 0) + 1
    if pending_collapsed:
        states["PENDING"] = states.get("PENDING", 0) + pending_collapsed
    runs_failed_tasks = sum(1 for t, s in tasks.items() if s == "FAILED" and exit_codes.get(t, "").startswith("3:"))
    return {"states": states, "harvest_state": harvest_state, "max_elapsed_s": max_elapsed,
            "max_rss_mb": round(max_rss, 1) if max_rss else None, "tasks_with_failed_runs": runs_failed_tasks}


def parse_squeue(text: str, array_job: str, harvest_job: str | None, n_tasks: int) -> dict:
    """squeue -h -r -o '%i|%T' (queued and running jobs only): the tasks not listed have ended."""
    states: dict[str, int] = {}
    harvest_state = None
    active = 0
    for ln in text.splitlines():
        jid, _, state = ln.strip().partition("|")
        if jid.startswith(array_job + "_") or jid == array_job:
            task = jid[len(array_job) + 1:]
            k = _count_range(task) if task.startswith("[") else 1
            states[state] = states.get(state, 0) + k
            active += k
        elif harvest_job and jid == harvest_job:
            harvest_state = state
    if n_tasks - active > 0:
        states["ENDED"] = n_tasks - active
    return {"states": states, "harvest_state": harvest_state or ("ENDED" if harvest_job else None),
            "max_elapsed_s": None, "max_rss_mb": None, "tasks_with_failed_runs": None}


def _query(cmd: list[str]) -> str | None:
    exe = shutil.which(cmd[0])
    if exe is None:
        return None
    try:
        proc = subprocess.run([exe, *cmd[1:]], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return proc.stdout if proc.returncode == 0 else None


def slurm_status(st: Study) -> dict | None:
    """How the study's latest Slurm submission is doing (None if it was never submitted): its array's
    tasks by state, the harvest job's state, the largest elapsed time and memory against what was asked
    for. From ``sacct`` (accounting), else ``squeue`` (queued and running jobs only), else unknown."""
    subs = [s for s in submissions(st) if s.get("array_job")]
    if not subs:
        return None
    last = subs[-1]
    n = last.get("n_tasks", 0)
    aj, hj, n = str(last["array_job"]), last.get("harvest_job"), n if isinstance(n, int) else 0
    ids = ",".join([aj] + ([str(hj)] if hj else []))
    out = {"submission": last.get("submission"), "array_job": aj, "harvest_job": hj, "n_tasks": n,
           "runs": last.get("runs"), "submitted": last.get("submitted"), "time": last.get("time"),
           "mem": last.get("mem"), "submissions": len(subs)}
    text = _query(["sacct", "-j", ids, "--noheader", "--parsable2", "--format=JobID,State,ExitCode,ElapsedRaw,MaxRSS"])
    if text is not None and text.strip():
        return {**out, "source": "sacct", **parse_sacct(text, aj, str(hj) if hj else None)}
    text = _query(["squeue", "-h", "-r", "-j", ids, "-o", "%i|%T"])
    if text is not None:
        return {**out, "source": "squeue", **parse_squeue(text, aj, str(hj) if hj else None, n)}
    return {**out, "source": None, "states": {}, "harvest_state": None, "max_elapsed_s": None, "max_rss_mb": None,
            "tasks_with_failed_runs": None}


def status_text(s: dict) -> str:
    """The lines `study status` prints for a submitted study."""
    states = ", ".join(f"{v} {k}" for k, v in sorted(s["states"].items(), key=lambda kv: -kv[1])) or "unknown"
    lines = [f"slurm: submission {s['submission']}, array job {s['array_job']} ({s['n_tasks']} tasks, "
             f"{s['runs']} runs): {states}" + ("" if s["source"] else " (neither sacct nor squeue answered)")]
    if s.get("harvest_job"):
        lines.append(f"  harvest job {s['harvest_job']}: {s.get('harvest_state') or 'unknown'}")
    if s.get("max_elapsed_s") is not None and s["source"] == "sacct":
        rss = f"{s['max_rss_mb']:.0f} MB" if s.get("max_rss_mb") else "not reported"
        e = int(s["max_elapsed_s"])
        lines.append(f"  longest task {e // 3600:d}:{e // 60 % 60:02d}:{e % 60:02d} of {s['time']} asked; largest "
                     f"memory {rss} of {s['mem']} asked")
    hit = {k: v for k, v in s["states"].items() if k in STOPPED}
    if hit:
        lines.append(f"  {sum(hit.values())} task(s) stopped early ({', '.join(f'{k} {v}' for k, v in hit.items())}):"
                     " their unfinished runs stay pending; resubmit with a larger --time/--mem")
    if s.get("tasks_with_failed_runs"):
        lines.append(f"  {s['tasks_with_failed_runs']} task(s) exited 3: some of their runs failed (listed above)")
    return "\n".join(lines)
