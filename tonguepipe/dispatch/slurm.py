"""Slurm target: an sbatch job-array script whose task i runs ``tonguepipe study run STUDY --slice i/n``.

Submit now, harvest later: each array task writes its runs' done.json files; ``tonguepipe harvest`` (or
``study status``) reads them when the job is over.
"""

from __future__ import annotations

import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from tonguepipe.atomic import atomic_write_text
from tonguepipe.errors import DispatchError
from tonguepipe.studies import Study

from .plan import RunSummary, select_tasks


def tonguepipe_command() -> str:
    exe = Path(sys.executable).with_name("tonguepipe")
    return str(exe) if exe.exists() else (shutil.which("tonguepipe") or f"{sys.executable} -m tonguepipe")


def job_script(st: Study, *, n_tasks: int, backend: str, timeout: float | None, threads: int,
               force: bool = False) -> str:
    """The text of the sbatch script for ``n_tasks`` array tasks."""
    folder = st.folder.resolve()
    logs = st.files.slurm.resolve()
    cmd = [*shlex.split(tonguepipe_command()), "study", "run", str(folder), "--target", "local", "--jobs", "1",
           "--threads", str(threads), "--backend", backend, "--quiet"]
    if timeout:
        cmd += ["--timeout", str(timeout)]
    if force:
        cmd += ["--force"]
    line = " ".join(shlex.quote(c) for c in cmd) + f' --slice "${{SLURM_ARRAY_TASK_ID}}/{n_tasks}"'
    thread_lines = "\n".join(f"export {v}={threads}" for v in
                             ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS"))
    return f"""#!/bin/bash
#SBATCH --job-name=tp-{st.name}
#SBATCH --array=0-{n_tasks - 1}
#SBATCH --ntasks=1
#SBATCH --cpus-per-task={threads}
#SBATCH --output={logs}/task-%A_%a.out
#SBATCH --chdir={Path.cwd()}
# tonguepipe study {st.name}: {st.n_runs} runs in {n_tasks} array tasks; harvest with
#   tonguepipe harvest {folder}
set -euo pipefail
{thread_lines}
: "${{SLURM_ARRAY_TASK_ID:?run this script with sbatch (or set SLURM_ARRAY_TASK_ID)}}"
{line}
"""


def submit_array(st: Study, *, jobs: int, backend: str, timeout: float | None, threads: int, force: bool,
                 submit: bool = True) -> RunSummary:
    """Write ``<study>/slurm/job.sh`` (array size = min(jobs, runs to do)) and submit it with sbatch."""
    todo = select_tasks(st, force=force, backend=backend)
    summary = RunSummary(total=len(set(st.run_ids)), selected=len(todo))
    if not todo:
        return summary
    n_tasks = max(1, min(jobs, len(todo)))
    folder = st.files.slurm
    folder.mkdir(exist_ok=True)
    script = folder / "job.sh"
    atomic_write_text(script, job_script(st, n_tasks=n_tasks, backend=backend, timeout=timeout, threads=threads,
                                         force=force))
    script.chmod(0o755)
    summary.script = str(script)
    if not submit:
        return summary
    sbatch = shutil.which("sbatch")
    if sbatch is None:
        raise DispatchError(f"sbatch not found on PATH; the job script is written at {script}: submit it on the cluster")
    proc = subprocess.run([sbatch, "--parsable", str(script)], capture_output=True, text=True)
    if proc.returncode != 0:
        raise DispatchError(f"sbatch {script} failed: {proc.stderr.strip() or proc.stdout.strip()}")
    summary.job_id = proc.stdout.strip().split(";")[0]
    return summary
