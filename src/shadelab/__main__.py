"""``python -m shadelab``: the same as the ``shadelab`` command."""

import sys

from .cli import main

sys.exit(main())
