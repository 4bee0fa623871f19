"""The femodal command (femodal.app.cli): help for every command, exit codes from a real process."""

import subprocess
import sys

import pytest

from femodal.app.cli import main


def test_help_for_every_command(capsys):
    for argv in (
        ["--help"],
        ["wheel", "--help"],
        ["rail", "--help"],
        ["rom", "--help"],
        ["rom", "wheel", "--help"],
        ["view", "--help"],
        ["report", "--help"],
        ["study", "--help"],
        ["rom", "rail", "--help"],
        ["export", "--help"],
        ["squeal", "--help"],
    ):
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 0
    assert "modes" in capsys.readouterr().out


def _helps():
    """Every command's help text (and ``rom``'s subcommands')."""
    import argparse

    from femodal.app.cli import build_parser

    def walk(parser):
        yield parser.prog, parser.format_help()
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for sub in action.choices.values():
                    yield from walk(sub)

    return list(walk(build_parser()))


def test_every_help_fits_80_columns_on_a_wide_terminal(monkeypatch):
    monkeypatch.setenv("COLUMNS", "200")
    wide = {prog: [line for line in text.splitlines() if len(line) > 80] for prog, text in _helps()}
    assert not any(wide.values()), {p: lines for p, lines in wide.items() if lines}


def test_a_long_example_wraps_as_a_shell_continuation():
    from femodal.app.common import wrap_description

    text = "Examples\n--------\n  femodal export " + "out/a/basis.h5 " * 6 + "--to uff"
    lines = wrap_description(text, 40).splitlines()
    assert lines[:2] == ["Examples", "--------"]
    assert all(line.endswith(" \\") for line in lines[2:-1]) and len(lines) > 3
    assert " ".join(line.rstrip(" \\").strip() for line in lines[2:]) == text.split("\n")[2].strip()


def test_console_script_exit_code(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "femodal.app.cli", "wheel", str(tmp_path / "missing.toml")],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 2 and "cannot be read" in result.stderr


def test_python_m_femodal_lists_each_command_once_and_loads_no_numerical_library():
    """``python -m femodal --help``: the command list once, lines within 80 columns, and no
    numpy, scipy, gmsh, matplotlib, rerun, dask, pyvista or h5py imported for it."""
    code = (
        "import runpy, sys; sys.argv = ['femodal', '--help']\n"
        "try:\n    runpy.run_module('femodal', run_name='__main__')\n"
        "except SystemExit:\n    pass\n"
        "heavy = [m for m in ('numpy', 'scipy', 'gmsh', 'matplotlib', 'rerun', 'distributed',"
        " 'pyvista', 'h5py') if m in sys.modules]\n"
        "print('HEAVY', heavy)"
    )
    done = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        env={"COLUMNS": "80", "PATH": ""},
    )
    lines = done.stdout.splitlines()
    assert lines[-1] == "HEAVY []", done.stdout + done.stderr
    listed = [line.split()[0] for line in lines if line.startswith("    ") and line.split()]
    assert sorted(listed) == sorted(set(listed)) and "wheel" in listed
    assert max(len(line) for line in lines[:-1]) <= 80


def test_every_help_keeps_its_lists_one_item_a_line(monkeypatch):
    """An indented item of a command's description ("  basis.h5   what it holds", a job table)
    starts a line of its --help at its own indent, also when the item follows a paragraph
    without a blank line; the paragraph above does not swallow it."""
    import re

    from femodal.app.cli import COMMANDS, _module

    monkeypatch.setenv("COLUMNS", "80")
    helps = dict(_helps())
    missing = {}
    for name in COMMANDS:
        doc = _module(name).__doc__ or ""
        items = [
            m.group(1)
            for m in re.finditer(r"^  (\S[^\n]*?)(?:  |$)", doc, re.M)
            if not m.group(1).startswith(("femodal", "python", "-"))
        ]
        text = helps[f"femodal {name}"]
        lost = [item for item in items if not re.search(r"^  " + re.escape(item), text, re.M)]
        if lost:
            missing[name] = lost
    assert not missing, missing


def test_an_item_after_a_paragraph_is_its_own_line():
    from femodal.app.common import wrap_description

    text = "Writes into DIR:\n  basis.h5   the basis\n  modes.json   " + "its table " * 10
    lines = wrap_description(text, 40).splitlines()
    assert lines[0] == "Writes into DIR:" and lines[1].startswith("  basis.h5")
    assert lines[2].startswith("  modes.json") and lines[3].startswith(" " * 15)
