"""AssignProperties (SPEC §3): muscles, laminae, fibres, attachments and control schemes.

Library: :func:`assign_properties` (arrays in, :class:`Assignment` out), :func:`load_scheme`,
:func:`builtin_schemes`, :func:`load_model` (a model folder's model.json, validated). The model folder
itself is written by :func:`tonguepipe.deck.model_dir.write_model_dir`.
"""

from .core import Assignment, assign_properties
from .modelfile import load_model
from .properties import TISSUES
from .schemes import Scheme, builtin_schemes, load_scheme

__all__ = ["Assignment", "Scheme", "TISSUES", "assign_properties", "builtin_schemes", "load_model", "load_scheme"]
