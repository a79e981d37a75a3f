"""What a cluster job asks for: wall time and memory per task, from the study's dry-run estimate with a
margin unless given, plus partition, account, extra sbatch options and an array throttle.

Shared by the Slurm job array (:mod:`.slurm`) and Dask's Slurm workers (:mod:`.dask_cluster`). Every value
that ends up in a batch script is checked here, so a script never carries a value Slurm would misread.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

from tonguepipe.errors import UsageError
from tonguepipe.studies import Study

#: Peak memory of one solve: a base (the interpreter, numpy/scipy/numba/MKL loaded) plus a part that grows
#: with the mesh (assembly arrays and Pardiso's factor). Measured with /usr/bin/time -f %M:
#: tonguepipe-solve on the 1,886-node DEV deck c02_sl: 317 MB; the solver benchmark on the 46,399-node
#: phantom mesh: 1.83 GiB (docs/performance.md). A line through both: 250 MB + 35 kB per node.
MEM_BASE_MB = 250
MEM_PER_NODE_KB = 35
#: Requested memory = estimate x this (Slurm kills a task over its --mem; a retry may refactor).
MEM_MARGIN = 1.5
#: Requested time = startup + runs x per-run estimate x this. The dry-run estimate is a floor (linear in
#: the node count; large meshes cost more per node) and a failed run is retried with fixed stepping.
TIME_MARGIN = 4.0
#: Seconds a task spends before its first solve: interpreter, imports, numba cache load, the model read.
STARTUP_S = 120
#: The shortest time limit asked for (schedulers round small limits up anyway).
MIN_TIME_S = 600

_TIME = re.compile(r"^(?:(\d+)-)?(\d+)(?::(\d{1,2}))?(?::(\d{1,2}))?$")
_MEM = re.compile(r"^(\d+(?:\.\d+)?)([KMGT]?)B?$", re.IGNORECASE)
_OPT_NAME = re.compile(r"^--?[A-Za-z][A-Za-z0-9-]*$")
#: Characters a value may carry unquoted in an #SBATCH line.
_PLAIN = re.compile(r"^[A-Za-z0-9_.,:/@%+=-]+$")


def parse_time(text: str) -> int:
    """A Slurm time (minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS) in seconds."""
    m = _TIME.match(str(text).strip())
    if not m:
        raise UsageError(f"--time {text!r}: give minutes or [D-]HH:MM:SS, e.g. 90 or 1:30:00")
    days, a, b, c = m.groups()
    if days is not None:            # D-HH[:MM[:SS]]
        secs = int(days) * 86400 + int(a) * 3600 + int(b or 0) * 60 + int(c or 0)
    elif c is not None:             # HH:MM:SS
        secs = int(a) * 3600 + int(b) * 60 + int(c)
    elif b is not None:             # MM:SS
        secs = int(a) * 60 + int(b)
    else:                           # minutes
        secs = int(a) * 60
    if secs <= 0:
        raise UsageError(f"--time {text!r}: must be positive")
    return secs


def format_time(seconds: float) -> str:
    """Seconds as Slurm's D-HH:MM:SS (whole minutes, rounded up)."""
    m = max(1, math.ceil(seconds / 60))
    d, m = divmod(m, 1440)
    h, m = divmod(m, 60)
    return f"{d}-{h:02d}:{m:02d}:00" if d else f"{h:02d}:{m:02d}:00"


def parse_mem(text: str) -> int:
    """A Slurm memory size (2500, 2500M, 4G, 4GB; no unit = MB) in MB."""
    m = _MEM.match(str(text).strip())
    if not m:
        raise UsageError(f"--mem {text!r}: give a size such as 2500M or 4G")
    scale = {"": 1, "K": 1 / 1024, "M": 1, "G": 1024, "T": 1024 * 1024}[m.group(2).upper()]
    mb = math.ceil(float(m.group(1)) * scale)
    if mb <= 0:
        raise UsageError(f"--mem {text!r}: must be positive")
    return mb


def format_mem(mb: int) -> str:
    return f"{mb // 1024}G" if mb % 1024 == 0 else f"{mb}M"


def per_run_estimate(st: Study) -> tuple[float, int]:
    """(seconds, MB) one run of ``st`` costs (:func:`run_estimate` of its model's nodes)."""
    return run_estimate(int(st.model.n_nodes or 0))


def run_estimate(n_nodes: int) -> tuple[float, int]:
    """(seconds, MB) one run of a model of ``n_nodes`` nodes costs: the dry-run time estimate and the memory
    model above (the one place both are derived: Slurm's requests, `study create --json`)."""
    from tonguepipe.studies.create import SECONDS_PER_NODE

    return SECONDS_PER_NODE * n_nodes, MEM_BASE_MB + math.ceil(n_nodes * MEM_PER_NODE_KB / 1024)


def check_value(value: str, what: str) -> str:
    """Refuse a value that would break out of a script line (newlines, control characters)."""
    if any(ord(ch) < 32 or ord(ch) == 127 for ch in str(value)):
        raise UsageError(f"{what} {value!r}: control characters (a newline, a tab) are not allowed")
    return str(value)


def directive_value(value: str, what: str) -> str:
    """A value as sbatch reads it in an ``#SBATCH`` line: plain, or in double quotes with ``\\`` and ``"``
    escaped (sbatch's own parser for script options takes both)."""
    value = check_value(value, what)
    if _PLAIN.match(value):
        return value
    return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'


def parse_sbatch_opt(text: str) -> str:
    """One ``--sbatch-opt``: ``--qos=long``, ``--exclusive``, ``--constraint=skylake|cascade``,
    ``--comment=two words``, ``-C gpu``; returned as the text of its #SBATCH line."""
    text = check_value(text, "--sbatch-opt").strip()
    if "=" in text.split(" ", 1)[0]:
        name, value = text.split("=", 1)
    elif " " in text:
        name, value = text.split(" ", 1)
    else:
        name, value = text, None
    if not _OPT_NAME.match(name):
        raise UsageError(f"--sbatch-opt {text!r}: expected an sbatch option such as --qos=long")
    if name in ("--array", "-a", "--dependency", "-d", "--wrap"):
        raise UsageError(f"--sbatch-opt {text!r}: tonguepipe sets {name} itself")
    if value is None:
        return name
    sep = "=" if name.startswith("--") else " "
    return f"{name}{sep}{directive_value(value.strip(), '--sbatch-opt')}"


@dataclass(frozen=True)
class ClusterResources:
    """What each cluster task asks for. ``time_s``/``mem_mb`` None = from the estimate."""

    time_s: int | None = None
    mem_mb: int | None = None
    partition: str | None = None
    account: str | None = None
    sbatch_opts: tuple[str, ...] = field(default_factory=tuple)
    throttle: int | None = None

    @classmethod
    def from_options(cls, *, time: str | None = None, mem: str | None = None, partition: str | None = None,
                     account: str | None = None, sbatch_opts: list[str] | tuple[str, ...] = (),
                     throttle: int | None = None) -> ClusterResources:
        """Check the command line's values (one :class:`UsageError` for the first bad one)."""
        if throttle is not None and throttle < 1:
            raise UsageError(f"--throttle {throttle}: must be at least 1")
        for what, v in (("--partition", partition), ("--account", account)):
            if v is not None and not _PLAIN.match(check_value(v, what)):
                raise UsageError(f"{what} {v!r}: names may use letters, digits and _ . , - only")
        return cls(time_s=None if time is None else parse_time(time), mem_mb=None if mem is None else parse_mem(mem),
                   partition=partition, account=account,
                   sbatch_opts=tuple(parse_sbatch_opt(o) for o in sbatch_opts), throttle=throttle)

    def resolve(self, st: Study, runs_per_task: int, *, timeout: float | None = None,
                threads: int = 1) -> dict:
        """Time (s) and memory (MB) per task: the given ones, else estimates for ``runs_per_task`` runs.

        With a per-attempt ``timeout`` the worst case is known exactly (each run at most two attempts), so
        the time asked for is the smaller of that bound and the estimate with its margin."""
        run_s, run_mb = per_run_estimate(st)
        est_time = STARTUP_S + runs_per_task * run_s * TIME_MARGIN
        if timeout:
            est_time = min(est_time, STARTUP_S + runs_per_task * 2 * timeout)
        time_s = self.time_s if self.time_s is not None else max(MIN_TIME_S, int(math.ceil(est_time)))
        mem_mb = self.mem_mb if self.mem_mb is not None else int(math.ceil(run_mb * MEM_MARGIN / 100) * 100)
        return {"time_s": int(time_s), "time": format_time(time_s), "mem_mb": int(mem_mb),
                "mem": format_mem(int(mem_mb)), "cpus": int(threads), "runs_per_task": int(runs_per_task),
                "estimated_run_s": round(run_s, 2), "estimated_run_mb": int(run_mb),
                "time_from": "--time" if self.time_s is not None else "estimate",
                "mem_from": "--mem" if self.mem_mb is not None else "estimate",
                "partition": self.partition, "account": self.account, "sbatch_opts": list(self.sbatch_opts),
                "throttle": self.throttle}
