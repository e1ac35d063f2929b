"""``python -m sixpoint.study.simulated.protocol``: the crossed search (:func:`.command.main`)."""

import sys

from .command import main

sys.exit(main())
