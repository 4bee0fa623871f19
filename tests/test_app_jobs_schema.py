"""Job schemas: they list exactly the keys the parsers accept, every range they state is one the
checks refuse outside, every example validates against its JSON Schema, and the committed schema
files are the generated ones."""

from __future__ import annotations

import copy
import json
import subprocess
import sys
import tomllib
from pathlib import Path

import jsonschema
import pytest

from femodal.app.jobs.schema import WILDCARD, json_schema, schema_text
from femodal.app.jobs.schema_index import JOBS, job_tables
from femodal.app.validate import check_job
from femodal.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
SCHEMAS = ROOT / "docs" / "schemas"
UNKNOWN = "zz_not_a_key"


def _kind(example: Path) -> str:
    head = example.stem.split("_")[0]
    return "wheel" if head == "resilient" else head


EXAMPLE_JOBS = sorted(EXAMPLES.glob("*.toml"))
# the base job of each kind that reaches each table (a [section] wheel for [section] tables)
BASES = {
    "wheel": ["wheel_920_s1002.toml", "resilient_wheel.toml"],
    "wheelset": ["wheelset_disc_braked.toml"],
    "rail": ["rail_60e1_pads.toml"],
    "contact": ["contact_s1002_60e1.toml"],
    "squeal": ["squeal_reference.toml", "squeal_two_mode_table.toml", "squeal_sound.toml"],
    "study": ["study_screening.toml", "study_wear.toml"],
}


def _load(name: str) -> dict:
    return tomllib.loads((EXAMPLES / name).read_text())


def _at(data: dict, table: str) -> dict:
    """The table ``table`` (dotted; an array's first entry, a wildcard's first name) in
    ``data``, made if missing."""
    node = data
    for name in table.split("."):
        if name == WILDCARD:
            name = next(iter(node), "extra")
        value = node.setdefault(name, {})
        if isinstance(value, list):
            value = value[0] if value else value.append({}) or value[0]
        node = value
    return node


def _error(kind: str, data: dict) -> str | None:
    try:
        check_job(kind, data, EXAMPLES, allow_unusual=False)
    except InputError as exc:
        return str(exc)
    return None


def _reachable(kind: str, table: str, key: str, value) -> list[tuple[dict, str | None]]:
    """For each base job of ``kind`` holding ``table`` (or accepting it): the job with
    ``key = value`` there, and its error."""
    out = []
    for name in BASES[kind]:
        data = copy.deepcopy(_load(name))
        _at(data, table)[key] = value
        out.append((data, _error(kind, data)))
    return out


def _own(kind: str, table) -> bool:
    """Not a table a study takes from the wheel and squeal jobs (tested there)."""
    return kind != "study" or not table.name.startswith(("base.", "squeal."))


CASES = [
    (kind, table)
    for kind in JOBS
    for table in job_tables(kind)
    if table.open_keys is None and _own(kind, table)
]


@pytest.mark.parametrize("kind,table", CASES, ids=[f"{k}-{t.name}" for k, t in CASES])
def test_a_table_lists_the_keys_its_parser_accepts(kind, table):
    allowed = None
    for _, error in _reachable(kind, table.name, UNKNOWN, 1.0):
        if error and f"unknown key(s) ['{UNKNOWN}']" in error:
            allowed = error.split("allowed keys: ")[1].rstrip(".")
            break
    assert allowed is not None, f"no base job reaches [{table.name}]"
    children = [
        t.name.rsplit(".", 1)[1]
        for t in job_tables(kind)
        if t.name.rsplit(".", 1)[0] == table.name and "." in t.name
    ]
    # a sub-table (``[wheel.material]``) is a key of its parent too
    assert set(eval(allowed)) | set(children) == {k.name for k in table.keys} | set(children)


@pytest.mark.parametrize("kind", JOBS)
def test_the_top_level_tables_are_those_the_parser_accepts(kind):
    data = _load(BASES[kind][0])
    data[UNKNOWN] = {}
    allowed = eval(_error(kind, data).split("allowed keys: ")[1].rstrip("."))
    assert sorted(allowed) == sorted({t.name.split(".")[0] for t in job_tables(kind)})


def _outside(key) -> list[float]:
    """Values just outside the key's range (an open end itself; a whole number for integers)."""
    rng, step = key.range, (lambda x: 1 if key.kind == "integer" else max(1e-3, abs(x) * 1e-2))
    values = []
    if rng.low is not None:
        values.append(rng.low if rng.low_open else rng.low - step(rng.low))
    if rng.high is not None:
        values.append(rng.high if rng.high_open else rng.high + step(rng.high))
    return [int(v) if key.kind == "integer" else v for v in values]


RANGED = [
    (kind, table.name, key)
    for kind in JOBS
    for table in job_tables(kind)
    for key in table.keys
    if str(key.range) and _own(kind, table)
]


@pytest.mark.parametrize(
    "kind,table,key", RANGED, ids=[f"{k}-{t}-{key.name}" for k, t, key in RANGED]
)
def test_a_stated_range_is_refused_outside_naming_the_key(kind, table, key):
    for value in _outside(key):
        errors = [e for _, e in _reachable(kind, table, key.name, value)]
        assert any(e and key.name in e for e in errors), (value, errors)


@pytest.mark.parametrize("example", EXAMPLE_JOBS, ids=[e.stem for e in EXAMPLE_JOBS])
def test_every_example_validates_against_its_json_schema(example):
    kind = _kind(example)
    jsonschema.validate(tomllib.loads(example.read_text()), json_schema(kind, job_tables(kind)))
    assert check_job(kind, tomllib.loads(example.read_text()), EXAMPLES)


def test_the_json_schema_refuses_an_unknown_key_and_a_wrong_type():
    schema = json_schema("wheel", job_tables("wheel"))
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"wheel": {UNKNOWN: 1}}, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"mesh": {"size_m": "fine"}}, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"mesh": {"size_m": -0.01}}, schema)


@pytest.mark.parametrize("kind", JOBS)
def test_the_committed_json_schema_is_the_generated_one(kind):
    committed = json.loads((SCHEMAS / f"{kind}.schema.json").read_text())
    assert committed == json_schema(f"femodal {kind} job", job_tables(kind)), (
        "regenerate with: python3 docs/hooks.py --schemas"
    )


@pytest.mark.parametrize("kind", JOBS)
def test_help_schema_prints_every_table_within_80_columns(kind):
    text = schema_text(f"femodal {kind}", job_tables(kind))
    assert max(len(line) for line in text.splitlines()) <= 80
    for table in job_tables(kind):
        assert table.heading in text


def test_the_cli_prints_the_schema_and_the_json_schema():
    run = [sys.executable, "-m", "femodal"]
    text = subprocess.run(
        [*run, "wheel", "--help-schema"], capture_output=True, text=True, check=True
    ).stdout
    assert "[wheel]" in text and "web_thickness_m: number [m] = 0.025; > 0" in text
    out = subprocess.run(
        [*run, "squeal", "--json-schema"], capture_output=True, text=True, check=True
    ).stdout
    assert json.loads(out)["properties"]["friction"]["properties"]["law"]["enum"]
