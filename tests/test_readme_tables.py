"""The README's tables of the paper's Table 1 are those of the committed reports."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _script() -> ModuleType:
    spec = importlib.util.spec_from_file_location("readme_tables",
                                                  ROOT / "scripts" / "readme_tables.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_readme_has_the_reports_tables() -> None:
    text = (ROOT / "README.md").read_text()
    assert _script().rewritten(text) == text


def test_a_changed_figure_is_put_back() -> None:
    script = _script()
    text = (ROOT / "README.md").read_text()
    row = "| 1 x 1 | SAP-IAP | 83 [76, 89] | 82 [73, 88] | 78 [72, 83] | 50 |"
    assert row in text
    assert script.rewritten(text.replace(row, row.replace("83 [76, 89]", "99 [76, 89]"))) == text
    with pytest.raises(ValueError):
        script.rewritten("# no such subsection\n")
