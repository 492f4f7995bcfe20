"""The one error type for bad input, raised by every layer and caught once by the CLI.

A message is one line that names the problem (the file, key, node or option); the CLI prints it as
``cosim: error: ...`` and exits with code 2.  Subclasses only say where the input came from; the
planning core's are here, the network and batch layers add their own (below).
"""

from __future__ import annotations

import numbers
from typing import Any


class InputError(ValueError):
    """Bad input (a file, an option, a configuration): the message is one line naming the problem."""


class ScenarioError(InputError):
    """Bad scenario input; the message is one line naming the problem."""


class UnsolvableError(InputError):
    """No solvable world could be drawn (the scenario's goals are almost never reachable)."""


class TooLargeError(InputError):
    """The graph has too many uncertain roads for exact enumeration."""


def require_int(what: str, value: Any, low: int) -> None:
    """Refuse ``value`` (an :class:`InputError`, ``what`` naming it) unless it is an integer,
    numpy's included, of at least ``low`` (True and 1.0 are not)."""
    if not isinstance(value, numbers.Integral) or isinstance(value, bool) or value < low:
        raise InputError(f"{what} must be an integer >= {low}, not {value!r}")


# the other layers' own: networks.sumo_tools.NetworkError (a SUMO network or tool),
# cosim.batch_config.ConfigError (a batch config or results file)
