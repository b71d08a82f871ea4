"""A live openTCS kernel drives the VDA 5050 bridge (issue 33): the check's entry point,
``python tools/examples/opentcs_check.py [--agvs 3] [--speed-factor 20] [--keep]``; what it does and
its exit statuses are told by the package it runs, ``tools/examples/opentcs/``."""

import sys

from opentcs.cli import main

if __name__ == "__main__":
    sys.exit(main())
