"""The study workflows as library functions, so that a library user gets what the CLI does (issue 28):

* :func:`run`: `study run`: take the study's lock, dispatch the runs (tonguepipe.dispatch), verify a
  sample of the accelerated ones, harvest into results.h5, and return a :class:`StudyRun` with its exit
  status; the CLI only parses the options into a :class:`~tonguepipe.dispatch.settings.RunSettings` and
  prints the result;
* :func:`create_study`: `study create`, with D3's composition: its 14 patterns from a D2 study's store
  (tonguepipe.analysis.extremes.d3_patterns), so
  ``create_study("d3", CreateSettings(DesignChoice("D3", from_study="d2"), ModelSource(model_dir=...)))``
  works from Python as it does on the command line; the CLI only parses the options into a
  :class:`~tonguepipe.studies.settings.CreateSettings`.

A layer above analysis (D3 needs the extremes analysis) and harvest (a run is harvested afterwards), below
export and the CLI (pyproject.toml's import-linter contract).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from tonguepipe import locks
from tonguepipe.dispatch import RunSettings, RunSummary
from tonguepipe.errors import RunsFailed
from tonguepipe.studies import CreateSettings, Plan, Study, load_study


class RunInterrupted(KeyboardInterrupt):
    """`study run` was interrupted (Ctrl-C); what finished is kept. ``harvested``: whether results.h5 was
    brought up to date with it afterwards (None: not tried, as for a slice, a run list or a Slurm array)."""

    def __init__(self, harvested: bool | None):
        super().__init__("interrupted")
        self.harvested = harvested


@dataclass
class StudyRun:
    """What :func:`run` did: the dispatch's summary, the harvest's counts (None: not harvested), the
    verification record (verify.json's; None: none), and the exit status with the reason when it is not 0."""

    study: Study
    summary: RunSummary
    store: dict | None = None
    verify: dict | None = None
    problem: str = ""
    #: what the run changed of the settings and why (e.g. a contact model solved on FEBio's path)
    notes: list[str] = field(default_factory=list)

    @property
    def exit_status(self) -> int:
        """0 when every run and the verification passed; RunsFailed's exit code (3) otherwise."""
        return RunsFailed.exit_code if self.problem else 0

    @property
    def submitted(self) -> bool:
        """A Slurm submission: the runs happen later, in the array job."""
        return self.summary.script is not None or self.summary.job_id is not None


def run(study: str | os.PathLike | Study, settings: RunSettings | None = None, *,
        on_start: Callable[[int], None] | None = None,
        on_result: Callable[[dict], None] | None = None) -> StudyRun:
    """Run the study's missing and failed runs as ``settings`` say, verify a sample of the accelerated ones
    (``settings.verify``; None: the default sample, for a whole-study run), and harvest them into
    results.h5 (``settings.harvest``, for a whole-study run). The study's lock is held over all of it (so no
    other writer slips in between), unless the selection is a slice. ``on_start``/``on_result``: as
    :func:`tonguepipe.dispatch.run_study`. Ctrl-C harvests what finished and raises :class:`RunInterrupted`.
    """
    from tonguepipe.dispatch.plan import dispatch_runs, study_on_its_model

    settings = settings or RunSettings()
    st = study if isinstance(study, Study) else load_study(study)
    whole = settings.runs.whole
    hold = locks.hold(st.files.lock, f"study {st.name}") if settings.runs.slice_ is None else contextlib.nullcontext()
    with hold:
        st = study_on_its_model(st, new_model=settings.runs.new_model)
        settings, notes = _strategy_for_contact(st, settings)
        try:
            summary = dispatch_runs(st, settings, on_start=on_start, on_result=on_result)
        except KeyboardInterrupt:
            raise RunInterrupted(_harvest_after_interrupt(st, settings)) from None
        out = StudyRun(st, summary, notes=notes)
        if settings.target.name == "slurm":
            return out
        out.verify = _verify(st, settings)
        if settings.harvest and whole:
            from tonguepipe.harvest import harvest_study

            out.store = harvest_study(st.folder)
    out.problem = _problem(out)
    return out


def _strategy_for_contact(st: Study, settings: RunSettings) -> tuple[RunSettings, list[str]]:
    """A model with contact (``assign --palate``) is solved on FEBio's path: the fast and family strategies do
    not continue a contact state from one run to the next (the contact set changes between neighbours), so
    rather than let every run try them and fall back, the study runs exact and says so once."""
    from tonguepipe.layout.model import read_model_json

    if settings.strategy == "exact" or settings.solve.backend != "bundled":
        return settings, []
    if not read_model_json(st.model_dir).get("palate"):
        return settings, []
    note = (f"the model has a palate (contact): its runs are solved on FEBio's path (exact), not by the "
            f"{settings.strategy} strategy, which does not continue contact between runs")
    return settings.with_strategy("exact"), [note]


def _harvest_after_interrupt(st: Study, settings: RunSettings) -> bool | None:
    """What finished is harvested, so that results.h5 and `study status` agree."""
    if not (settings.harvest and settings.runs.whole and settings.target.name != "slurm"):
        return None
    from tonguepipe.errors import TonguepipeError
    from tonguepipe.harvest import harvest_study

    try:
        harvest_study(st.folder)
        return True
    except (KeyboardInterrupt, TonguepipeError, OSError):
        return False


def _verify(st: Study, settings: RunSettings) -> dict | None:
    """The verification sample: the one asked for, else the default sample of the accelerated runs, once
    per whole-study run (not per slice)."""
    from tonguepipe.dispatch.verify import default_sample, verify_study

    n = settings.verify
    if n is None:
        n = default_sample(st) if settings.runs.whole and settings.strategy != "exact" else 0
    if not n:
        return None
    return verify_study(st, n, jobs=settings.jobs, threads=settings.solve.threads, timeout=settings.solve.timeout)


def _problem(out: StudyRun) -> str:
    """Why the run's exit status is not 0 ("" when it is): failed runs, or a verification that failed."""
    s, checked = out.summary, out.verify
    if s.failed:
        return f"{s.failed} of {s.selected} runs failed; reasons: tonguepipe study status {out.study.folder}"
    if checked is None or checked["passed"]:
        return ""
    if checked.get("max_rel_du") is None and checked["n_failed"]:
        return (f"verification failed: {checked['n_failed']} run(s) did not solve along FEBio's path "
                f"({out.study.files.verify})")
    if checked.get("max_rel_du") is not None:
        eq = checked.get("max_rel_du_equilibrium")
        referee = "" if eq is None else f", {eq:.2e} from the tight equilibrium"
        return (f"verification failed: max |Δu| {checked['max_rel_du']:.2e} of max |u| against FEBio's "
                f"path{referee} is over the tolerance {checked['tolerance']:.0e} ({out.study.files.verify})")
    return ""


def create_study(name: str, settings: CreateSettings, *, basis: str | None = None,
                 root: str | os.PathLike | None = None, log: Callable[[str], None] | None = None) -> Plan:
    """`study create`: :func:`tonguepipe.studies.create_study`, with D3's 14 patterns composed from the D2
    study ``settings.design.from_study`` (its runs at each parameter's min and max in P1, Table 5.7's rule;
    ``basis``: the D1 study whose PCA is P1, default the D2 study's own runs at D1's levels). Returns the
    creation's Plan."""
    from tonguepipe.studies import create_study as create

    d = settings.design
    if d.from_study and d.name.upper() == "D3":
        from tonguepipe.analysis.extremes import d3_patterns

        settings = replace(settings, design=replace(d, patterns=d3_patterns(d.from_study, basis=basis)))
    return create(name, settings, root=root, log=log)
