"""Files that may be gzip-compressed (``.net.xml.gz``, ``.osm.gz``): told by their first two
bytes, the gzip magic number, never by their name."""

from __future__ import annotations

import gzip
from pathlib import Path
from typing import IO, Any, cast

#: The first two bytes of every gzip member (RFC 1952).
GZIP_MAGIC = b"\x1f\x8b"


def is_gzipped(path: Path) -> bool:
    """Whether the file at ``path`` starts with the gzip magic number."""
    with path.open("rb") as raw:
        return raw.read(2) == GZIP_MAGIC


def open_plain(path: Path, mode: str = "rb", **text_options: Any) -> IO[Any]:
    """``path`` opened for reading with its content decompressed if it is gzipped; ``mode`` is
    ``"rb"`` or ``"rt"`` (``text_options``, e.g. ``encoding``, go to the text reader)."""
    if mode not in ("rb", "rt"):
        raise ValueError(f"open_plain reads only ('rb' or 'rt'), not {mode!r}")
    if is_gzipped(path):
        return cast(IO[Any], gzip.open(path, mode, **text_options))
    return cast(IO[Any], path.open(mode, **text_options))


def plain_bytes(data: bytes) -> bytes:
    """``data``, decompressed if it is gzipped."""
    return gzip.decompress(data) if data[:2] == GZIP_MAGIC else data
