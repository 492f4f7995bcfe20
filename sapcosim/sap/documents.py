"""Reading a configuration document (scenario JSON, batch or hazard TOML): the file, its syntax and
its keys, with one-line errors that name the file and the key."""

from __future__ import annotations

import difflib
import json
import tomllib
from collections.abc import Collection
from pathlib import Path
from typing import Any, Literal

from sapcosim.sap.errors import InputError


def read_document(path: str | Path, what: str, fmt: Literal["json", "toml"],
                  error: type[InputError] = InputError) -> Any:
    """Parse the ``fmt`` file ``path``, the ``what`` of a command (e.g. ``"scenario"``); a missing
    file, a file that is not text or a malformed document raises ``error`` naming the file."""
    p = Path(path)
    if not p.is_file():
        raise error(f"{what} file not found: {p}")
    try:
        text = p.read_text()
    except UnicodeDecodeError:
        raise error(f"{p}: not a text file") from None
    if fmt == "json":
        try:
            return json.loads(text)
        except json.JSONDecodeError as exc:
            raise error(f"{p}: malformed JSON ({exc.msg} at line {exc.lineno})") from None
        except RecursionError:
            raise error(f"{p}: JSON nested too deeply to be a {what}") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise error(f"{p.name}: malformed TOML ({exc})".replace("\n", " ")) from None


def check_keys(obj: Any, allowed: Collection[str], where: str, required: Collection[str] = (),
               error: type[InputError] = InputError, kind: str = "a table") -> dict[str, Any]:
    """``obj`` as a table whose keys are all ``allowed`` and include every ``required`` one, else
    ``error``: "WHERE must be KIND", "unknown key 'k' in WHERE (did you mean ...?)", "missing key
    'k' in WHERE"."""
    if not isinstance(obj, dict):
        raise error(f"{where} must be {kind}")
    for key in sorted(set(obj) - set(allowed)):
        near = difflib.get_close_matches(str(key), sorted(allowed), n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        raise error(f"unknown key {key!r} in {where}{hint}")
    for key in sorted(set(required) - set(obj)):
        raise error(f"missing key {key!r} in {where}")
    return obj
