"""The ``cosim`` console script: Ctrl-C while the command line is still being imported (1-2 s of
numpy, scipy, matplotlib) ends it with exit code 130 and one line, as it does later."""

from __future__ import annotations

import signal
import sys


def main() -> int:
    """Import :mod:`sapcosim.cosim.cli` and run its :func:`~sapcosim.cosim.cli.main`."""
    # (a shell's background job starts with SIGINT ignored; the command takes it, as cli.main does)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        from sapcosim.cosim.cli import main as cli_main
    except KeyboardInterrupt:
        sys.stderr.write("cosim: interrupted (SIGINT) while starting; nothing was done\n")
        return 130
    return cli_main()
