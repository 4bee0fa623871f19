"""The layers hold: core femodal <- femodal.rom <- femodal.viz <- femodal.app (import-linter's
contract in pyproject.toml), nothing imports the top-level folders by their own names (they are
femodal.rom, femodal.viz, femodal.meshes), and nothing in the package points outside it."""

import ast
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LAYERS = {"__main__": 4, "app": 3, "viz": 2, "rom": 1}  # the rest of femodal is the core (0)
"""``femodal.__main__`` (``python -m femodal``) is the entry point above the application."""


def _layer(module: str) -> int:
    parts = module.split(".")
    return LAYERS.get(parts[1], 0) if len(parts) > 1 and parts[0] == "femodal" else -1


def _imports(path: Path, module: str):
    tree = ast.parse(path.read_text())
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                yield node.lineno, ".".join(base + ([node.module] if node.module else []))
            else:
                yield node.lineno, node.module


def _modules():
    for folder, name in (
        (ROOT / "femodal", "femodal"),
        (ROOT / "rom", "femodal.rom"),
        (ROOT / "viz", "femodal.viz"),
    ):
        for path in folder.rglob("*.py"):
            rel = path.relative_to(folder).with_suffix("")
            if path.is_relative_to(ROOT / "femodal") and rel.parts[0] in ("rom", "viz", "meshes"):
                continue  # the links: read through their real folders
            parts = [p for p in rel.parts if p != "__init__"]
            yield path, ".".join([name, *parts])


def test_no_module_imports_a_higher_layer():
    bad = []
    for path, module in _modules():
        for line, target in _imports(path, module):
            if target.split(".")[0] in ("rom", "viz", "meshes"):
                bad.append(
                    f"{path.relative_to(ROOT)}:{line} imports top-level '{target}' (use "
                    f"femodal.{target})"
                )
            elif _layer(target) > _layer(module) >= 0:
                bad.append(f"{path.relative_to(ROOT)}:{line}: {module} imports {target}")
    assert not bad, "\n".join(bad)


CROSS_CUTTING = ("test_docs.py", "test_layers.py", "test_api_docstrings.py")
"""Tests of the whole repository (docs, layers, docstrings), which read the application layer
too."""


def _test_imports(path: Path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            yield node.module


def test_core_tests_import_no_application_module():
    """Tests of femodal, femodal.rom and femodal.viz use the library API alone; only the command
    tests (test_app_*.py) and their fixtures import femodal.app."""
    core = [
        p
        for p in (ROOT / "tests").glob("*.py")
        if not p.name.startswith("test_app_")
        and p.name not in CROSS_CUTTING
        and p.name != "study_fixtures.py"
    ]
    bad = [f"{p.name}: {m}" for p in core for m in _test_imports(p) if m.startswith("femodal.app")]
    assert not bad, bad


def test_the_check_catches_a_forbidden_import(tmp_path, monkeypatch):
    """The same walk over a core module that imports the application layer reports it."""
    core = tmp_path / "femodal" / "geometry_x.py"
    core.parent.mkdir()
    core.write_text("from .app import cli\nfrom femodal.rom import creep\n")
    found = [t for _, t in _imports(core, "femodal.geometry_x") if _layer(t) > 0]
    assert found == ["femodal.app", "femodal.rom"]


@pytest.mark.skipif(shutil.which("lint-imports") is None, reason="import-linter not installed")
def test_import_linter_contracts_are_kept():
    done = subprocess.run(["lint-imports"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-3000:]


OUTSIDE = "../" + "shared"  # spelled in two parts so that this file does not match itself


def test_nothing_points_outside_the_repository():
    hits = []
    for path in ROOT.rglob("*"):
        if (
            ".git" in path.parts
            or not path.is_file()
            or path.suffix not in (".py", ".md", ".toml", ".cfg", ".txt", "")
        ):
            continue
        if path.is_relative_to(ROOT / "femodal") and any(
            p in path.parts for p in ("rom", "viz", "meshes")
        ):
            continue
        if OUTSIDE in path.read_text(errors="ignore"):
            hits.append(str(path.relative_to(ROOT)))
    assert hits == [], hits


def test_the_wheel_installs_femodal_only(tmp_path):
    """Installing puts one top-level package into site-packages: the wheel holds femodal/ (with
    femodal/rom, femodal/viz and femodal/meshes and their data) and its dist-info, nothing else."""
    import zipfile

    done = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(ROOT)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    (wheel,) = tmp_path.glob("femodal-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert {n.split("/")[0] for n in names if not n.split("/")[0].endswith(".dist-info")} == {
        "femodal"
    }
    for needed in (
        "femodal/rom/data/kalker_coefficients.csv",
        "femodal/meshes/rails/60E1.csv",
        "femodal/meshes/profiles/MBench_S1002_v3.prw",
        "femodal/viz/plots.py",
        "femodal/app/cli.py",
    ):
        assert needed in names, needed


def _module_edges() -> dict[str, set[str]]:
    """Each module of femodal, femodal.rom and femodal.viz and the modules it imports, at any
    depth of its code (functions and TYPE_CHECKING blocks too): ``from P import name`` is an edge
    to module P.name where that is a module, else to P."""
    modules = dict((module, path) for path, module in _modules())
    edges: dict[str, set[str]] = {module: set() for module in modules}
    for module, path in modules.items():
        tree = ast.parse(path.read_text())
        package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    parts = package.split(".")
                    parts = parts[: len(parts) - node.level + 1]
                    base = ".".join(parts + ([node.module] if node.module else []))
                targets = [
                    f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base
                    for a in node.names
                ]
            else:
                continue
            edges[module] |= {t for t in targets if t in modules and t != module}
    return edges


def _cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return found


def test_no_import_cycle_between_modules():
    """No two modules of femodal, femodal.rom and femodal.viz import each other, directly or round
    a longer loop, not even inside a function: a cycle is mended by moving the shared name down."""
    cycles = _cycles(_module_edges())
    assert not cycles, "import cycles:\n" + "\n".join(" <-> ".join(c) for c in cycles)


def test_the_cycle_check_finds_a_loop():
    edges = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}, "e": set()}
    assert _cycles(edges) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


MAX_MODULE_LINES = 400
MAX_FUNCTION_LINES = 60
"""Function length: from its ``def`` line to its last, less its docstring."""


def _function_lines(node: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    total = node.end_lineno - node.lineno + 1
    first = node.body[0] if node.body else None
    if (
        isinstance(first, ast.Expr)
        and isinstance(first.value, ast.Constant)
        and isinstance(first.value.value, str)
    ):
        total -= first.end_lineno - first.lineno + 1
    return total


def _oversized(paths) -> list[str]:
    out = []
    for path, module in paths:
        text = path.read_text()
        lines = text.count("\n")
        if lines > MAX_MODULE_LINES:
            out.append(f"{module}: {lines} lines (at most {MAX_MODULE_LINES})")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = _function_lines(node)
                if length > MAX_FUNCTION_LINES:
                    out.append(
                        f"{module}.{node.name}: {length} lines (at most {MAX_FUNCTION_LINES})"
                    )
    return out


def test_modules_and_functions_stay_short():
    """The library (femodal's core, rom and viz): no module over 400 lines, no function over 60
    lines (signature and body, docstring excluded); the offenders are printed."""
    library = [(p, m) for p, m in _modules() if not m.startswith("femodal.app")]
    offenders = _oversized(library)
    assert not offenders, "\n".join(offenders)


def test_the_size_check_catches_a_long_function(tmp_path):
    long = tmp_path / "long.py"
    long.write_text('def f():\n    """Doc."""\n' + "    x = 1\n" * 61)
    short = tmp_path / "short.py"
    short.write_text('def f():\n    """Doc\n    on two lines."""\n' + "    x = 1\n" * 59)
    assert _oversized([(long, "long")]) == ["long.f: 62 lines (at most 60)"]
    assert _oversized([(short, "short")]) == []
