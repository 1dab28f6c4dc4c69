"""The example script reproduces the golden flutter table (and plots when it can)."""

from __future__ import annotations

import importlib.util
import pathlib

import pytest

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "flutter_table.py"


def load():
    spec = importlib.util.spec_from_file_location("flutter_table", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_reproduces_golden_table():
    mod = load()
    _, rows, _ = mod.table_rows()
    want = mod.golden_rows(mod.GOLDEN)
    assert len(rows) == len(want) == 37
    assert rows == want
    assert mod.main([]) == 0


def test_plot(tmp_path):
    pytest.importorskip("matplotlib")
    mod = load()
    out = tmp_path / "flutter.svg"
    assert mod.main(["--plot", str(out)]) == 0
    assert out.stat().st_size > 1000
