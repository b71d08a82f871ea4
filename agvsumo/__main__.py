"""``python -m agvsumo``: the same entry point as the ``agvsumo`` console script."""

import sys

from agvsumo.cli import main

sys.exit(main())
