"""Typed exceptions of the library.

Everything the library raises on purpose derives from :class:`TonguepipeError`; the CLI translates
them, in one place (``tonguepipe.cli.main``), into a one-line message and a non-zero exit code.
Messages name the file (or object) and the problem, so they read well on their own.

Exit codes (docs/cli.md): 0 ok, 1 input or data error (every error below unless it says otherwise),
2 usage (:class:`UsageError`, as click's own usage errors), 3 finished but some runs failed
(:class:`RunsFailed`), 130 interrupted.
"""


class TonguepipeError(Exception):
    """Base class: a problem the user can act on (bad input, missing file, failed run...)."""

    exit_code = 1


class UsageError(TonguepipeError):
    """The command line itself is wrong: options that do not go together, a malformed option value."""

    exit_code = 2


class RunsFailed(TonguepipeError):
    """The command finished its work, but some of the runs (or meshes of a series) failed."""

    exit_code = 3


class Interrupted(TonguepipeError):
    """The user interrupted the command (Ctrl-C); the message says what was kept and how to go on."""

    exit_code = 130


class InputFileError(TonguepipeError):
    """A file is missing, unreadable or malformed. Say which file and what is wrong."""


class AnatomyError(TonguepipeError):
    """An anatomy folder or volume is inconsistent (wrong shape, empty region, bad fibres)."""


class MeshError(TonguepipeError):
    """A mesh is invalid (inverted elements, non-manifold surface, bad node/element files)."""


class AssignError(TonguepipeError):
    """AssignProperties failed: unknown muscle or control, bad scheme, mesh outside the volume."""


class DeckError(TonguepipeError):
    """A FEBio deck could not be written or read back."""


class StudyError(TonguepipeError):
    """A study or design is invalid (unknown control, levels out of range, name clash)."""


class ActivationError(DeckError, StudyError):
    """A value is not an activation level (tonguepipe.activation: a number in [0, 1] MPa), or a deck's
    activation cannot be read back. Both a deck's and a study's error: the one check serves either."""


class DispatchError(TonguepipeError):
    """Runs could not be dispatched (unreachable scheduler, missing solver binary)."""


class StoreError(TonguepipeError):
    """The results store is missing, unreadable or inconsistent."""


class BusyError(TonguepipeError):
    """Another process holds what this one needs (a study, a run, the results store): try again later.

    Exit code 75 (EX_TEMPFAIL of sysexits.h): nothing is wrong with the input, the same command will
    work once the other process is done."""

    exit_code = 75


class AnalysisError(TonguepipeError):
    """An analysis cannot be done on the data given (too few runs, mismatched meshes)."""


class ValidationError(TonguepipeError):
    """A validation or reproduction job cannot go on (no series, nothing selected, a design the model
    cannot express)."""
