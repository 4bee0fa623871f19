"""mkdocs hooks: the pages that are made from the code, so that they cannot drift from it.

- ``reference/cli.md``: every command's ``--help``, from the argparse parsers.
- ``tutorials/figures/``: each tutorial script under ``docs/tutorials/`` is run and writes the
  figures its page shows (``FEMODAL_DOCS_FIGURES`` names the folder).
- ``validation.md``: each ``<!-- validation: CASE -->`` marker becomes the table of what the test
  suite measured for CASE: ``build/validation.json`` after a test run (checked against the
  committed ``docs/validation_record.json``), else that record (so the docs build without tests;
  ``python3 docs/hooks.py --record`` writes it after a full run).
- ``guide/reliability.md``: the ``<!-- bad-input-cases -->`` marker becomes the table of bad
  inputs the tests feed every command (``tests/test_app_common.py``, ``CASES``).
- ``architecture.md``: the layers (from the import-linter contract in ``pyproject.toml``), the
  pipeline's stages and the folder tree, one line per folder and module (from their docstrings).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import runpy
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
VALIDATION = ROOT / "build" / "validation.json"
RECORD = DOCS / "validation_record.json"
MARKER = re.compile(r"<!-- validation: ([a-z0-9-]+) -->")


def _cli_reference() -> str:
    from femodal.app.cli import build_parser

    parser = build_parser()
    lines = [
        "# Command line",
        "",
        "Generated from the argparse parsers at build time (`femodal COMMAND --help`).",
        "",
        "## femodal",
        "",
        "```text",
        parser.format_help().rstrip(),
        "```",
        "",
    ]
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, command in sub.choices.items():
        lines += [
            f"## femodal {name} {{#{name}}}",
            "",
            "```text",
            command.format_help().rstrip(),
            "```",
            "",
        ]
    return "\n".join(lines)


def _run_tutorials() -> None:
    figures = DOCS / "tutorials" / "figures"
    figures.mkdir(parents=True, exist_ok=True)
    os.environ["FEMODAL_DOCS_FIGURES"] = str(figures)
    os.environ.setdefault("MPLBACKEND", "Agg")
    for script in sorted((DOCS / "tutorials").glob("*.py")):
        argv = sys.argv
        try:
            sys.argv = [str(script)]
            runpy.run_path(str(script), run_name="__main__")
        finally:
            sys.argv = argv


def on_pre_build(config, **kwargs):
    (DOCS / "reference" / "cli.md").write_text(_cli_reference())
    _run_tutorials()


def validation_table(records: list[dict]) -> str:
    """A markdown table of validation records (quantity, reference, source, tolerance, measured)."""
    rows = [
        "| quantity | reference | femodal | deviation | tolerance | source |",
        "|---|---|---|---|---|---|",
    ]
    for r in records:
        rows.append(
            f"| {r['quantity']} | {r['reference']:.6g} | {r['measured']:.6g} | {r['deviation']} | "
            f"{r['tolerance']} | "
            f"{r['source']} |"
        )
    return "\n".join(rows)


def bad_input_table() -> str:
    """The bad-input cases of the tests as a markdown table: what is given, what the one-line
    message names."""
    sys.path.insert(0, str(ROOT / "tests"))
    try:
        cases = runpy.run_path(str(ROOT / "tests" / "test_app_common.py"))["CASES"]
    finally:
        sys.path.remove(str(ROOT / "tests"))
    rows = ["| case | command | the message names |", "|---|---|---|"]
    for name, argv, _config, word in cases:
        command = " ".join(["femodal", *argv]).replace("|", "\\|")
        shown = word.replace("|", "\\|").replace("\n", " ")
        rows.append(f"| {name} | `{command}` | `{shown}` |")
    return "\n".join(rows)


def _differences(fresh: list[dict], recorded: list[dict]) -> list[str]:
    """Where the tests' values and the committed record disagree (keys, or a measured value by
    more than 1e-4 relative)."""
    key = lambda r: (r["case"], r["quantity"])
    a, b = {key(r): r for r in fresh}, {key(r): r for r in recorded}
    out = [f"only measured: {k}" for k in sorted(a.keys() - b.keys())]
    out += [f"only recorded: {k}" for k in sorted(b.keys() - a.keys())]
    for k in sorted(a.keys() & b.keys()):
        x, y = a[k]["measured"], b[k]["measured"]
        if abs(x - y) > 1e-4 * max(abs(x), abs(y)) + 1e-12:
            out.append(f"{k}: measured {x:.6g}, recorded {y:.6g}")
    return out


def validation_records() -> tuple[list[dict], str]:
    """The records the validation page shows and a line saying where they come from.

    After a test run (``build/validation.json``) they are the tests' own, checked against the
    committed record (``docs/validation_record.json``); without one, the committed record."""
    recorded = json.loads(RECORD.read_text()) if RECORD.exists() else None
    if not VALIDATION.exists():
        if recorded is None:
            raise RuntimeError(
                f"{VALIDATION} and {RECORD} are missing: run the tests (python3 -m pytest)."
            )
        return recorded["records"], (
            f"Values recorded by the test suite at commit `{recorded['commit'][:10]}` on "
            f"{recorded['date']} (`docs/validation_record.json`); run the tests to measure them "
            "again."
        )
    fresh = json.loads(VALIDATION.read_text())
    if recorded is not None and os.environ.get("FEMODAL_DOCS_CHECK_RECORD", "1") == "1":
        differ = _differences(fresh, recorded["records"])
        if differ:
            raise RuntimeError(
                f"docs/validation_record.json (commit {recorded['commit'][:10]}) differs from the "
                f"tests' values in {len(differ)} row(s), e.g. {differ[0]}; after a full test run "
                "(default and slow), write it again: python3 docs/hooks.py --record"
            )
    return fresh, "Values measured by the last test run (`build/validation.json`)."


def job_schemas() -> str:
    """Every job file's tables and keys, as Markdown (for the file-schema page)."""
    from femodal.app.jobs.schema import schema_markdown
    from femodal.app.jobs.schema_index import JOBS, job_tables

    parts = []
    for kind in JOBS:
        parts += [
            f"### femodal {kind} {{#job-{kind}}}",
            "",
            f"`femodal {kind} --help-schema` prints the same; the JSON Schema is "
            f"[`schemas/{kind}.schema.json`](../schemas/{kind}.schema.json).",
            "",
            schema_markdown(kind, job_tables(kind)),
        ]
    return "\n".join(parts)


FOLDERS = {"femodal": ROOT / "femodal", "femodal.rom": ROOT / "rom", "femodal.viz": ROOT / "viz"}
"""Where each package's code lives (femodal/rom and femodal/viz are links to rom/ and viz/)."""

STAGES = (
    ("geometry: sections, outlines, profiles", ("femodal.geometry", "femodal.wheel")),
    ("mesh and FE operators", ("femodal.fe",)),
    ("the solve and the modal basis", ("femodal.basis", "femodal.wheelset")),
    ("the reading of modes: families, labels", ("femodal.modes",)),
    ("rail and track", ("femodal.rail",)),
    ("ROMs", ("femodal.rom",)),
    ("contact", ("femodal.rom.contact", "femodal.rom.wheelrail")),
    ("squeal", ("femodal.rom.squeal",)),
    ("sound", ("femodal.sound", "femodal.rom.squeal")),
    ("view and export", ("femodal.viz", "femodal.rom.exchange")),
    ("commands, jobs and studies", ("femodal.app", "femodal.app.jobs", "femodal.app.study")),
)
"""The pipeline's stages and the folders that hold them."""


def _first_sentence(path: Path) -> str:
    """The first sentence of a module's docstring (to the first full stop outside brackets)."""
    import ast

    doc = ast.get_docstring(ast.parse(path.read_text())) or ""
    text = " ".join(doc.split("\n\n")[0].split())
    depth = 0
    for i, c in enumerate(text):
        depth += {"(": 1, "[": 1, ")": -1, "]": -1}.get(c, 0)
        if c == "." and depth <= 0 and (i + 1 == len(text) or text[i + 1] == " "):
            return text[:i]
    return text.rstrip(".")


def _package_path(package: str) -> Path:
    for name, folder in sorted(FOLDERS.items(), key=lambda kv: -len(kv[0])):
        if package == name or package.startswith(name + "."):
            return (
                folder.joinpath(*package[len(name) + 1 :].split(".")) if package != name else folder
            )
    raise KeyError(package)


def _packages() -> list[str]:
    """Every package (folder with an ``__init__``) of femodal, rom and viz, in tree order."""
    found = []
    for name, folder in FOLDERS.items():
        for init in sorted(folder.rglob("__init__.py")):
            rel = init.parent.relative_to(folder)
            if name == "femodal" and rel.parts and rel.parts[0] in ("rom", "viz", "meshes"):
                continue
            found.append(".".join([name, *rel.parts]))
    return sorted(found)


def architecture_tree() -> str:
    """One line per folder (its package docstring's first sentence), then its modules."""
    lines = []
    for package in _packages():
        folder = _package_path(package)
        summary = _first_sentence(folder / "__init__.py")
        lines.append(f"- **`{package}`** (`{folder.relative_to(ROOT)}/`): {summary}.")
        for module in sorted(folder.glob("*.py")):
            if module.name == "__init__.py" or module.name.startswith("_"):
                continue
            first = _first_sentence(module)
            if first.startswith("Deprecated alias"):
                continue
            lines.append(f"    - `{module.stem}`: {first}.")
    return "\n".join(lines)


def architecture_layers() -> str:
    """The layers of the core contract in pyproject.toml, top first, as a text diagram."""
    import tomllib

    contracts = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    core = next(c for c in contracts["contracts"] if c.get("containers") == ["femodal"])
    rows = []
    for layer in core["layers"]:
        names = re.split(r"\s*[|:]\s*", layer)
        sep = " | " if "|" in layer else ", "
        rows.append("  " + sep.join(f"femodal.{n}" for n in names))
    return "```text\n" + "\n      ^\n".join(rows) + "\n```"


def pipeline_table() -> str:
    """Where each stage of the pipeline lives (:data:`STAGES`), checked against the tree."""
    known = set(_packages()) | {"femodal.app", "femodal.app.jobs", "femodal.app.study"}
    rows = ["| stage | folders |", "|---|---|"]
    for stage, packages in STAGES:
        missing = [p for p in packages if p not in known]
        if missing:
            raise RuntimeError(f"docs/hooks.py STAGES names {missing}, which are not packages.")
        rows.append(f"| {stage} | {', '.join(f'`{p}`' for p in packages)} |")
    return "\n".join(rows)


def on_page_markdown(markdown, page, config, files):
    if page.file.src_uri == "architecture.md":
        return (
            markdown.replace("<!-- architecture-layers -->", architecture_layers())
            .replace("<!-- architecture-stages -->", pipeline_table())
            .replace("<!-- architecture-tree -->", architecture_tree())
        )
    if page.file.src_uri == "reference/files.md":
        return markdown.replace("<!-- job-schemas -->", job_schemas())
    if page.file.src_uri == "guide/reliability.md":
        return markdown.replace("<!-- bad-input-cases -->", bad_input_table())
    if page.file.src_uri != "validation.md":
        return markdown
    records, provenance = validation_records()
    cases = set(MARKER.findall(markdown))
    unknown = sorted({r["case"] for r in records} - cases)
    if unknown:
        raise RuntimeError(
            f"validation cases {unknown} were measured but have no section in docs/validation.md."
        )

    def table(m):
        mine = [r for r in records if r["case"] == m.group(1)]
        if not mine:
            raise RuntimeError(f"docs/validation.md: no test recorded case '{m.group(1)}'.")
        return validation_table(mine)

    return MARKER.sub(table, markdown).replace("<!-- validation-provenance -->", provenance)


ROLE = re.compile(r":(?:class|func|mod|meth|data|attr|obj|exc):(?=<code>)")


def on_page_content(html, page, config, files):
    # numpy-style docstrings name objects with Sphinx roles (:class:`X`); mkdocstrings leaves the
    # role as text before the code span: drop it
    return ROLE.sub("", html)


def record() -> None:
    """Write docs/validation_record.json from build/validation.json, with the commit and date."""
    import datetime
    import subprocess

    commit = subprocess.run(
        ["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.strip()
    data = {
        "commit": commit,
        "date": datetime.date.today().isoformat(),
        "records": json.loads(VALIDATION.read_text()),
    }
    RECORD.write_text(json.dumps(data, indent=1) + "\n")
    print(f"wrote {RECORD} ({len(data['records'])} records, commit {commit[:10]})")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="docs hooks: --record the validation values")
    parser.add_argument("--record", action="store_true", help="write docs/validation_record.json")
    parser.add_argument("--schemas", action="store_true", help="write docs/schemas/*.schema.json")
    args = parser.parse_args()
    if args.record:
        record()
    if args.schemas:
        from femodal.app.jobs.schema_flags import write_json_schemas

        for path in write_json_schemas(DOCS / "schemas"):
            print(f"wrote {path}")
