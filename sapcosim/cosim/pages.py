"""What the browser pages (``replay.html`` of a run, ``index.html`` of a batch) share: their
inlined assets, data inlined as JSON, HTML escaping.

A page is one file that opens from the file system with no server and no network: its CSS and
JavaScript (``sapcosim/cosim/page_assets/``) and its data are inlined, images are ``data:`` URIs.
"""

from __future__ import annotations

import base64
import html
import json
import math
from importlib import resources
from pathlib import Path
from typing import Any

#: the assets' folder inside the package (shipped as package data)
_ASSETS = "page_assets"


def asset(name: str) -> str:
    """The text of a page asset (``replay.js``, ``replay.css``, ``index.css``...)."""
    return resources.files("sapcosim.cosim").joinpath(_ASSETS, name).read_text(encoding="utf-8")


def finite(obj: Any) -> Any:
    """``obj`` (JSON-like) with every NaN or infinite float replaced by None (JSON has neither)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {str(k): finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite(v) for v in obj]
    return obj


def json_script(element_id: str, data: Any) -> str:
    """A ``<script type="application/json">`` element holding ``data`` (``<`` escaped, so no text
    in the data can end the element)."""
    text = json.dumps(finite(data), separators=(",", ":"), allow_nan=False, ensure_ascii=False)
    text = text.replace("<", "\\u003c").replace("\u2028", "\\u2028").replace("\u2029", "\\u2029")
    return f'<script type="application/json" id="{esc(element_id)}">{text}</script>'


def esc(text: object) -> str:
    """``text`` escaped for HTML content and quoted attribute values."""
    return html.escape(str(text), quote=True)


def png_data_uri(path: Path) -> str:
    """A PNG file as a ``data:`` URI (the page carries its images)."""
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def page(title: str, css: str, body: str, script: str = "") -> str:
    """A whole HTML document: ``css`` and ``script`` inlined, no external resource (the empty
    ``data:`` icon keeps the browser from asking for a favicon)."""
    js = f"<script>\n{script}\n</script>\n" if script else ""
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            f"<title>{esc(title)}</title>\n<link rel=\"icon\" href=\"data:,\">\n"
            f"<style>\n{css}\n</style>\n</head>\n<body>\n{body}\n{js}</body>\n</html>\n")
