"""``python -m sixpoint.study.simulated.protocol``: the crossed search (:func:`.search.main`)."""

import sys

from .search import main

sys.exit(main())
