"""mkdocs hooks: the pages that are made from the code, so that they cannot drift from it.

- ``reference/cli.md``: every command's ``--help``, from the argparse parsers.
- ``tutorials/figures/``: each tutorial script under ``docs/tutorials/`` is run and writes the
  figures its page shows (``FEMODAL_DOCS_FIGURES`` names the folder).
- ``validation.md``: each ``<!-- validation: CASE -->`` marker becomes the table of what the test
  suite measured for CASE (``build/validation.json``, written by ``pytest``; run the tests first).
- ``guide/reliability.md``: the ``<!-- bad-input-cases -->`` marker becomes the table of bad
  inputs the tests feed every command (``tests/test_app_common.py``, ``CASES``).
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


def on_page_markdown(markdown, page, config, files):
    if page.file.src_uri == "guide/reliability.md":
        return markdown.replace("<!-- bad-input-cases -->", bad_input_table())
    if page.file.src_uri != "validation.md":
        return markdown
    if not VALIDATION.exists():
        raise RuntimeError(
            f"{VALIDATION} is missing: run the tests first (python3 -m pytest), they write it."
        )
    records = json.loads(VALIDATION.read_text())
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

    return MARKER.sub(table, markdown)
