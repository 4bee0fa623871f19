"""Every command the README shows and every file in examples/ runs as documented.

The command lines are read from the README's shell block and from each example's header (the
lines that start with ``femodal`` or ``python3 examples/``), and run in order in a copy of
examples/ and meshes/, so a documented command that stops working fails here. They solve the
full examples (studies take minutes): marked slow, run by CI's second step.
"""

import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from femodal.app.cli import main

ROOT = Path(__file__).resolve().parents[1]
COMMAND = re.compile(
    r"^\s*(?:#\s*)?(?:Run:\s*)?((?:femodal|python3 examples/)\S*\s.*?)\s*(?:#.*)?$"
)


def _commands(lines) -> list[str]:
    return [m.group(1) for line in lines if (m := COMMAND.match(line))]


def readme_commands() -> list[str]:
    """The commands of the README's ``bash`` tour block."""
    text = (ROOT / "README.md").read_text()
    block = re.search(r"```bash\n(.*?)```", text, re.S).group(1)
    return _commands(block.splitlines())


def example_commands(path: Path) -> list[str]:
    """The command lines in an example's header comment or docstring."""
    head = path.read_text().split("\n[", 1)[0] if path.suffix == ".toml" else path.read_text()
    if path.suffix == ".py":
        head = head.split('"""', 2)[1]
    return _commands(head.splitlines())


EXAMPLES = sorted(p for p in (ROOT / "examples").iterdir() if p.suffix in (".toml", ".py"))


def test_every_example_documents_a_command_that_runs_it():
    """Each example names itself in one of its own command lines (or in the README's)."""
    readme = " ".join(readme_commands())
    for path in EXAMPLES:
        commands = " ".join(example_commands(path)) + " " + readme
        assert f"examples/{path.name}" in commands, path.name


def _run(command: str, cwd: Path) -> None:
    words = shlex.split(command)
    if words[0] == "python3":
        done = subprocess.run(
            [sys.executable, *words[1:]], cwd=cwd, capture_output=True, text=True, timeout=600
        )
        assert done.returncode == 0, f"{command}\n{done.stderr[-3000:]}"
        return
    try:
        code = main([w for w in words[1:] if w != "--spawn"])
    except SystemExit as exc:  # --help
        code = exc.code
    assert code == 0, command


@pytest.fixture
def sandbox(tmp_path, monkeypatch):
    """A working folder with the repository's examples/ and meshes/, as a user's checkout."""
    for name in ("examples", "meshes"):
        shutil.copytree(ROOT / name, tmp_path / name)
    monkeypatch.chdir(tmp_path)
    return tmp_path


@pytest.mark.slow
def test_the_readme_commands_run(sandbox):
    for command in readme_commands():
        _run(command, sandbox)
    assert (sandbox / "out" / "wear" / "report.html").is_file()


@pytest.mark.slow
@pytest.mark.parametrize("path", EXAMPLES, ids=[p.name for p in EXAMPLES])
def test_the_example_runs_as_its_header_says(path, sandbox):
    commands = example_commands(path)
    if not any(f"examples/{path.name}" in c for c in commands):
        commands = [c for c in readme_commands() if f"examples/{path.name}" in c]
    needs_basis = any("out/example/basis.h5" in c for c in commands)
    if needs_basis and not any(c.startswith("femodal wheel --example") for c in commands):
        commands.insert(0, "femodal wheel --example --out out/example --quiet")
    for command in commands:
        _run(command, sandbox)
