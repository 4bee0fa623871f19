"""``python -m femodal``: the ``femodal`` command."""

import sys

from .app.cli import main

sys.exit(main())
