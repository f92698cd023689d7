"""``python -m shadelab.cli``: the same as the ``shadelab`` command."""

import sys

from . import main

sys.exit(main())
