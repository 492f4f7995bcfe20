"""Files told gzipped or plain by their content (``sap.gzipped``), whatever their names say."""

from __future__ import annotations

import gzip
from pathlib import Path

import pytest

from sapcosim.sap.gzipped import is_gzipped, open_plain, plain_bytes

TEXT = "<net>\u00e4</net>\n"


def test_gzipped_and_plain_read_the_same(tmp_path: Path) -> None:
    packed = tmp_path / "a.net.xml"  # gzipped under a plain name
    packed.write_bytes(gzip.compress(TEXT.encode()))
    plain = tmp_path / "b.net.xml.gz"  # plain under a gzip name
    plain.write_text(TEXT, encoding="utf-8")
    assert is_gzipped(packed) and not is_gzipped(plain)
    for path in (packed, plain):
        with open_plain(path) as fh:
            assert fh.read() == TEXT.encode()
        with open_plain(path, "rt", encoding="utf-8") as fh:
            assert fh.read() == TEXT
        assert plain_bytes(path.read_bytes()) == TEXT.encode()


def test_empty_file_is_plain(tmp_path: Path) -> None:
    empty = tmp_path / "empty.xml"
    empty.write_bytes(b"")
    assert not is_gzipped(empty)
    assert plain_bytes(b"") == b""


def test_only_reading(tmp_path: Path) -> None:
    path = tmp_path / "x.xml"
    path.write_text(TEXT, encoding="utf-8")
    with pytest.raises(ValueError, match="reads only"):
        open_plain(path, "wb")
    assert path.read_text(encoding="utf-8") == TEXT
