"""The README's Python quick start runs as written, from the source tree."""
import os
import runpy

from conftest import SOURCE_DIR, requires_sim


def test_quick_start(monkeypatch, capsys):
    requires_sim()
    monkeypatch.chdir(SOURCE_DIR)
    runpy.run_path(os.path.join(os.path.dirname(__file__), "quick_start.py"))
    assert "quick start: littledog" in capsys.readouterr().out
