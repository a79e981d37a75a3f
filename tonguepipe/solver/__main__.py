"""``python -m tonguepipe.solver``: the same as ``tonguepipe-solve``."""

import sys

from .cli import main

sys.exit(main())
