"""``python -m mjsnap.cli``."""

import sys

from . import main

sys.exit(main())
