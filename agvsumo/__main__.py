"""``python -m agvsumo``: the same entry point as the ``agvsumo`` console script."""

import sys

from agvsumo.cli.main import main

sys.exit(main())
