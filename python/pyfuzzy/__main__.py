"""``python -m pyfuzzy``: the command line (see :mod:`pyfuzzy.cli`)."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
