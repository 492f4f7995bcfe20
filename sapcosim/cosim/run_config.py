"""``cosim run``'s configuration files, as SUMO tools have them: ``-c FILE`` reads a command's
options from a file (command-line options override it), ``--save-configuration FILE`` writes the
options in effect and stops.

A file is TOML, one ``key = value`` per option (``planner = "ctp"``, ``ugv-speed = 5.0``;
dashes or underscores), or SUMO-style XML (``<configuration><planner value="ctp"/>...``, in any
sections, as ``sumo -C`` writes them).  A relative path in it is relative to the file, as SUMO
reads one.  An unknown key is an :class:`InputError` naming it.
"""

from __future__ import annotations

import json
import os
import tomllib
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from difflib import get_close_matches
from pathlib import Path
from typing import Any

import click

from sapcosim.sap.errors import InputError

#: options that are about the configuration itself, never written to or read from one
META = {"configuration", "save_configuration"}
#: options a saved configuration leaves out though a file may set them: ``--force`` is a choice
#: for one folder, not a setting to carry to the next run (files saved before still read)
NOT_SAVED = {"force"}


def _params(command: click.Command) -> dict[str, click.Parameter]:
    return {p.name: p for p in command.params if p.name and p.name not in META and p.name != "help"}


def read_configuration(path: Path, command: click.Command) -> dict[str, Any]:
    """The options of ``command`` in the configuration file ``path`` (name -> value)."""
    if not path.is_file():
        raise InputError(f"-c: no configuration file {path}")
    text = path.read_text(encoding="utf-8")
    raw: dict[str, Any]
    if path.suffix.lower() == ".xml":
        try:
            root = ET.fromstring(text)
        except ET.ParseError as exc:
            raise InputError(f"{path}: not XML ({exc})") from None
        raw = {}
        for el in root.iter():
            if "value" in el.attrib:
                raw[el.tag] = el.attrib["value"]
    else:
        try:
            raw = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise InputError(f"{path}: not TOML ({exc})") from None
    params = _params(command)
    out: dict[str, Any] = {}
    for key, value in raw.items():
        name = key.replace("-", "_")
        param = params.get(name)
        if param is None or isinstance(value, dict):
            near = get_close_matches(name, list(params), 1)
            hint = f" (did you mean {near[0].replace('_', '-')!r}?)" if near else ""
            raise InputError(f"{path}: unknown option {key!r}{hint}")
        if path.suffix.lower() != ".xml":  # (XML values are text, which click then parses)
            _check_type(path, key, param, value)
        if isinstance(param, click.Option) and param.multiple and isinstance(value, str):
            value = [v for v in value.split(",") if v]  # (XML: a comma-separated list)
        if isinstance(param.type, click.Path):  # relative to the file, as SUMO reads them
            value = ([_beside(path, v) for v in value] if isinstance(value, list)
                     else _beside(path, value))
        out[name] = value
    return out


def _check_type(config: Path, key: str, param: click.Parameter, value: Any) -> None:
    """Refuse a TOML value of another type than ``param`` takes (click would turn ``1.5`` into
    the integer 1 and ``true`` into the number 1.0 without a word)."""
    kind = param.type
    multiple = isinstance(param, click.Option) and param.multiple
    values = value if multiple and isinstance(value, list) else [value]
    if isinstance(param, click.Option) and param.is_flag:
        ok, name = all(isinstance(v, bool) for v in values), "true or false"
    elif isinstance(kind, click.types.IntParamType):
        ok = all(isinstance(v, int) and not isinstance(v, bool) for v in values)
        name = "an integer"
    elif isinstance(kind, click.types.FloatParamType):
        ok = all(isinstance(v, int | float) and not isinstance(v, bool) for v in values)
        name = "a number"
    elif isinstance(kind, click.types.BoolParamType):
        ok, name = all(isinstance(v, bool) for v in values), "true or false"
    else:
        ok = all(isinstance(v, str) for v in values)
        name = "text (a quoted string)" if not multiple else "text, or a list of texts"
    if not ok:
        raise InputError(f"{config}: option {key!r} must be {name}, not {value!r}")


def _beside(config: Path, value: Any) -> Any:
    """A path option's value read from ``config``: relative to the file's folder."""
    if not isinstance(value, str) or not value or Path(value).is_absolute():
        return value
    return str((config.parent / value).resolve())


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    return json.dumps(str(value))  # a TOML basic string


def configuration_text(values: Mapping[str, Any], suffix: str) -> str:
    """The options ``values`` (name -> value; None: not set) as a configuration file's text."""
    kept = [(k.replace("_", "-"), v) for k, v in values.items()
            if k not in META | NOT_SAVED and v is not None and v != () and v != []]
    if suffix.lower() == ".xml":
        root = ET.Element("configuration")
        for key, value in kept:
            text = ",".join(map(str, value)) if isinstance(value, (list, tuple)) else (
                str(value).lower() if isinstance(value, bool) else str(value))
            ET.SubElement(root, key, value=text)
        ET.indent(root)
        return ET.tostring(root, encoding="unicode") + "\n"
    return "".join(f"{key} = {_toml_value(value)}\n" for key, value in kept)


def save_configuration(path: Path, values: Mapping[str, Any],
                       command: click.Command | None = None) -> None:
    """Write ``values`` to the new file ``path`` (an existing file is refused: never replaced).
    The values of ``command``'s path options are written relative to the file's folder, as
    :func:`read_configuration` reads them (they were given relative to the current folder)."""
    if path.exists():
        raise InputError(f"--save-configuration: {path} exists (it is never replaced; name a new "
                         f"file)")
    if not path.parent.is_dir():
        raise InputError(f"--save-configuration: no folder {path.parent}")
    values = dict(values)
    for name, param in (_params(command) if command is not None else {}).items():
        if isinstance(param.type, click.Path) and values.get(name) not in (None, "", (), []):
            value = values[name]
            values[name] = ([_from_file(path, v) for v in value]
                            if isinstance(value, (list, tuple)) else _from_file(path, value))
    path.write_text(configuration_text(values, path.suffix), encoding="utf-8")


def _from_file(config: Path, value: Any) -> Any:
    """A path option's value (relative to the current folder) as ``config`` names it: relative
    to the file's folder (absolute where it was)."""
    if not isinstance(value, str) or not value or Path(value).is_absolute():
        return value
    return os.path.relpath(Path(value).resolve(), config.parent.resolve())


def configuration_option(command_name: str) -> Any:
    """The ``-c / --configuration FILE`` option of a command: its file's values become the
    defaults (the command line overrides them)."""

    def load(ctx: click.Context, _param: click.Parameter, value: str | None) -> str | None:
        if value is not None:
            assert ctx.command is not None
            values = read_configuration(Path(value), ctx.command)
            ctx.default_map = {**(ctx.default_map or {}), **values}
        return value

    return click.option("-c", "--configuration", type=click.Path(dir_okay=False), default=None,
                        is_eager=True, expose_value=False, callback=load,
                        help=f"Read {command_name}'s options from this TOML or SUMO-style XML file "
                             f"(the command line overrides it).")

