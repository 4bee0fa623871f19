"""The documentation (docs/, mkdocs): cited anchors exist, nothing points outside the repository,
the tutorials run and make the figures their pages show, the CLI reference covers every command."""

import importlib.util
import json
import re
import runpy
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
CITATION = re.compile(r"docs/([a-z0-9_/-]+\.md)#([a-z0-9-]+)")
HEADING = re.compile(r"^#+\s+(.*?)\s*(?:\{#([a-z0-9-]+)\})?\s*$", re.M)


def tracked_files() -> list[Path]:
    names = subprocess.run(
        ["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.split()
    return [
        ROOT / n
        for n in names
        if (ROOT / n).is_file()
        and Path(n).suffix in (".py", ".md", ".toml", ".yml", ".cfg", ".txt")
    ]


def anchors(page: Path) -> set[str]:
    """Explicit {#anchor} ids and the toc slugs of a page's headings."""
    found = set()
    for title, explicit in HEADING.findall(page.read_text()):
        found.add(explicit or re.sub(r"[^a-z0-9 -]", "", title.lower()).strip().replace(" ", "-"))
    return found


def test_every_cited_docs_anchor_exists():
    cited = {
        (page, anchor, path.relative_to(ROOT))
        for path in tracked_files()
        for page, anchor in CITATION.findall(path.read_text())
    }
    assert len(cited) > 50  # the code and tests cite the theory manual throughout
    missing = sorted(
        f"{where}: docs/{page}#{anchor}"
        for page, anchor, where in cited
        if not (DOCS / page).exists() or anchor not in anchors(DOCS / page)
    )
    assert not missing, missing


def test_nothing_points_outside_the_repository():
    old_manual, outside = "physics" + ".md", "../" + "shared"
    offenders = [
        str(p.relative_to(ROOT))
        for p in tracked_files()
        if old_manual in p.read_text() or outside in p.read_text()
    ]
    assert not offenders, offenders


TUTORIALS = sorted((DOCS / "tutorials").glob("*.py"))


@pytest.mark.parametrize("script", TUTORIALS, ids=[s.stem for s in TUTORIALS])
def test_tutorial_runs_and_makes_the_figures_its_page_shows(script, tmp_path, monkeypatch):
    monkeypatch.setenv("FEMODAL_DOCS_FIGURES", str(tmp_path))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.setattr(sys, "argv", [str(script)])
    runpy.run_path(str(script), run_name="__main__")
    shown = re.findall(r"\]\(figures/([^)]+)\)", script.with_suffix(".md").read_text())
    assert shown and all((tmp_path / name).exists() for name in shown), shown


@pytest.mark.parametrize("script", TUTORIALS, ids=[s.stem for s in TUTORIALS])
def test_tutorial_page_includes_its_script(script):
    """The page shows the script through a pymdownx snippet line, which a Markdown code
    formatter must not have rewritten (``--8 < --`` renders as literal text)."""
    marker = f'--8<-- "docs/tutorials/{script.name}"'
    assert marker in script.with_suffix(".md").read_text()


def test_cli_reference_has_every_command():
    sys.path.insert(0, str(DOCS))
    try:
        from hooks import _cli_reference
    finally:
        sys.path.remove(str(DOCS))
    from femodal.app.cli import COMMANDS

    text = _cli_reference()
    assert all(f"## femodal {name} {{#{name}}}" in text for name in COMMANDS)
    assert text.count("usage: femodal") == len(COMMANDS) + 1


def _python_blocks(page: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", page.read_text(), re.S)


@pytest.mark.parametrize("page", ["README.md", "docs/architecture.md"])
def test_the_python_snippets_of_the_readme_and_the_architecture_page_run(
    page, tmp_path, monkeypatch
):
    """The README tour and the architecture page's example use the library API alone and run."""
    blocks = _python_blocks(ROOT / page)
    assert blocks and not any("femodal.app" in b for b in blocks)
    monkeypatch.chdir(tmp_path)  # the README tour writes basis.h5 into the working folder
    for block in blocks:
        exec(compile(block, page, "exec"), {"__name__": "__snippet__"})


def test_the_validation_page_reads_the_committed_record_without_a_test_run(tmp_path, monkeypatch):
    sys.path.insert(0, str(ROOT / "docs"))
    try:
        import hooks
    finally:
        sys.path.remove(str(ROOT / "docs"))
    row = {"case": "c", "quantity": "q", "measured": 1.0}
    record = tmp_path / "record.json"
    record.write_text(json.dumps({"commit": "abc1234567", "date": "2026-12-20", "records": [row]}))
    monkeypatch.setattr(hooks, "RECORD", record)
    monkeypatch.setattr(hooks, "VALIDATION", tmp_path / "missing.json")
    records, provenance = hooks.validation_records()
    assert records == [row] and "abc1234567" in provenance
    # after a test run the tests' values are checked against the record
    fresh = tmp_path / "validation.json"
    fresh.write_text(json.dumps([{**row, "measured": 1.01}]))
    monkeypatch.setattr(hooks, "VALIDATION", fresh)
    with pytest.raises(RuntimeError, match="differs from the tests' values"):
        hooks.validation_records()
    assert hooks._differences([row], [row]) == []
    assert hooks._differences([row], []) == ["only measured: ('c', 'q')"]


def _public_modules() -> list[str]:
    """Every module of femodal but the application layer, the data folder, private modules and
    the deprecated aliases of moved modules."""
    import pkgutil

    import femodal

    names = []
    for info in pkgutil.walk_packages(femodal.__path__, "femodal."):
        parts = info.name.split(".")
        if parts[1] in ("app", "meshes") or any(p.startswith("_") for p in parts[1:]):
            continue
        spec = importlib.util.find_spec(info.name)
        doc = Path(spec.origin).read_text()
        if "Deprecated alias of" in doc.split("\n", 1)[0]:
            continue
        names.append(info.name)
    return names


def test_the_api_pages_cover_every_public_module_once():
    pages = sorted((DOCS / "reference" / "api").glob("*.md"))
    listed = [m for page in pages for m in re.findall(r"^::: (\S+)$", page.read_text(), re.M)]
    assert sorted(listed) == sorted(set(listed)), "a module is on two pages"
    assert sorted(listed) == sorted(_public_modules())


def test_the_architecture_page_is_made_from_the_tree():
    """One line per folder (its package docstring) and per module, the floors from the contract,
    the stages checked against the packages: the page cannot drift from the code."""
    sys.path.insert(0, str(DOCS))
    import hooks

    tree = hooks.architecture_tree()
    for package in ("femodal.fe", "femodal.modes", "femodal.basis", "femodal.rom.squeal"):
        assert f"**`{package}`**" in tree
    assert "    - `reading`: The reading of a solved wheel" in tree
    layers = hooks.architecture_layers()
    assert (
        layers.index("femodal.wheelset")
        < layers.index("femodal.modes")
        < layers.index("femodal.fe")
    )
    page = (DOCS / "architecture.md").read_text()
    for marker in ("layers", "stages", "tree"):
        assert f"<!-- architecture-{marker} -->" in page
    assert "femodal.rom.contact" in hooks.pipeline_table()
