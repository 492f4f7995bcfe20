"""The one error type for bad input, raised by every layer and caught once by the CLI.

A message is one line that names the problem (the file, key, node or option); the CLI prints it as
``cosim: error: ...`` and exits with code 2.  Subclasses only say where the input came from.
"""

from __future__ import annotations


class InputError(ValueError):
    """Bad input (a file, an option, a configuration): the message is one line naming the problem."""
