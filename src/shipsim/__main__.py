"""``python -m shipsim``: the ``shipsim`` command (``shipsim.cli.main``)."""

import sys

from shipsim.cli import main

sys.exit(main())
