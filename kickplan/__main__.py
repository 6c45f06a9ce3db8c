"""``python -m kickplan`` is the ``kickplan`` command."""

import sys

from kickplan.cli.main import main

sys.exit(main())
