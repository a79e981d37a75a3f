"""AssignProperties (docs/design/pipeline.md §2): muscles, laminae, fibres, attachments and control schemes.

Library: :func:`assign_properties` (arrays in, :class:`Assignment` out), :func:`load_scheme`,
:func:`builtin_schemes`. The model folder is written by :func:`tonguepipe.deck.model_dir.write_model_dir`
and read back with :class:`tonguepipe.layout.model.ModelDir`.
"""

from .core import Assignment, assign_properties
from .properties import TISSUES
from .schemes import Scheme, builtin_schemes, load_scheme

__all__ = ["Assignment", "Scheme", "TISSUES", "assign_properties", "builtin_schemes", "load_scheme"]
