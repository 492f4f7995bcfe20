"""Whether the Ray cluster a batch names answers, before anything is run or written.

``ray.init(address="host:port")`` retries an address where nothing listens for minutes, printing
warnings, so ``cosim batch --executor ray --address`` checks first that something accepts a TCP
connection there (a cluster's GCS port, or a Ray client server's ``ray://`` port).  ``auto`` and
no address at all are left to Ray: it answers those at once.
"""

from __future__ import annotations

import os
import socket

from sapcosim.cosim.batch_config import ConfigError

#: seconds to wait for the cluster's port to accept a connection
CONNECT_TIMEOUT_S = 10.0


def host_port(address: str) -> tuple[str, int] | None:
    """``(host, port)`` of a ``host:port`` or ``ray://host:port`` address (IPv6 in brackets);
    None for ``auto`` / ``local``; ConfigError for anything else."""
    text = address.strip()
    if text in ("auto", "local"):
        return None
    rest = text.removeprefix("ray://")
    host, sep, port = rest.rpartition(":")
    host = host.removeprefix("[").removesuffix("]")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ConfigError(f"--address {address!r}: give the Ray cluster as host:port (the head's "
                          f"GCS port, e.g. 10.0.0.5:6379), ray://host:port or auto")
    return host, int(port)


def check_ray_address(address: str | None, timeout_s: float = CONNECT_TIMEOUT_S) -> None:
    """Raise ConfigError (one line) unless the cluster at ``address`` (or at ``RAY_ADDRESS``
    where ``address`` is None) accepts a connection within ``timeout_s`` seconds."""
    given = address if address is not None else os.environ.get("RAY_ADDRESS") or None
    if given is None:
        return
    where = host_port(given)
    if where is None:
        return
    try:
        with socket.create_connection(where, timeout=timeout_s):
            pass
    except OSError as exc:
        why = "timed out" if isinstance(exc, TimeoutError) else (exc.strerror or str(exc))
        named = "--address" if address is not None else "RAY_ADDRESS"
        raise ConfigError(f"{named} {given}: no Ray cluster answers there ({why}); start one "
                          f"with `ray start --head` and give the address it prints") from None
