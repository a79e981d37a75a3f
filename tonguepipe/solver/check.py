"""Input validation of a ``.feb`` deck without solving it: ``check_deck(path) -> FEModel``.

Everything the solver checks before its first time step, as one call the pipeline's ``deck check`` can make:
the reader's checks (XML without entity expansion or network access; ``<Include>``/``from=`` cycles named as
cycles; node, element, set, material and load-curve ids within 1..2^31 − 1; finite coordinates, fibres and
numbers; every material parameter within FEBio's admissible range (materials/registry.py) and the Mooney-Rivlin
matrix's positive shear modulus; every reference resolved), then the model build (each material law with its
own checks, e.g. FEBio's Poisson-ratio bounds of the orthotropic laws) and the reference configuration (no
inverted element). Raises :class:`FebInputError` with one line naming file, line and tag.
"""

from __future__ import annotations

import os

from .fe_model import FebError, FebInputError, FEModel
from .feb import read_feb


def check_deck(path: str | os.PathLike) -> FEModel:
    """The model of a valid deck; FebInputError (one line) for the first problem found."""
    from .api import _check_initial_state, build_domains

    model = read_feb(path)
    try:
        domains = build_domains(model)
        _check_initial_state(model, domains)
    except FebInputError:
        raise
    except (FebError, ValueError) as exc:
        raise FebInputError(f"{model.path}: {exc}") from None
    return model
