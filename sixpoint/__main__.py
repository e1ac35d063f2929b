"""``python -m sixpoint``: see :mod:`sixpoint.cli`."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
