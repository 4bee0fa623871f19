"""A run report: one self-contained HTML page from the files a femodal run left in a folder.

Reads what is there: ``modes.json`` and ``basis.h5`` (mode table, mobility figure, mode
renders), ``rail.h5`` and ``cut_ons.csv`` (dispersion, cut-ons), ``wheel_rom.json`` and
``rail_rom.json`` (ROM reports), ``squeal.json`` (unstable frequencies), ``study.json`` and
``occurrence.csv`` (studies) and ``*.rrd`` (links).
Figures are written to ``DIR/figures`` (PNG and SVG); every PNG there (those of other commands
too, e.g. the Nyquist loci and two-mode map of ``femodal squeal``) is embedded in the page.
"""

from __future__ import annotations

import base64
import csv
import html
import json
from datetime import datetime, timezone
from importlib.metadata import version
from pathlib import Path
from typing import Sequence

from femodal.basis.files import load_basis
from femodal.errors import InputError
from femodal.files import atomic_write
from femodal.rail import load_rail_result

from .atlas import mode_atlas_figure
from .plots import dispersion_figure, save_figure, wheel_mobility_figure
from .render import render_mode

__all__ = ["write_report", "report_figures"]


def _table(headers: Sequence[str], rows: Sequence[Sequence]) -> str:
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in headers)
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>" for r in rows
    )
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    wide = ' class="wide"' if path.stem.startswith("mode_atlas") else ""  # readable labels
    return (
        f'<figure{wide}><img src="data:image/png;base64,{data}" '
        f'alt="{html.escape(path.stem)}"><figcaption>{html.escape(path.stem)}</figcaption></figure>'
    )


def report_figures(
    run_dir: Path, renders: Sequence[str] = ("(2,0)", "(3,0)", "(4,0)"), out_dir: Path | None = None
) -> list[Path]:
    """Make the figures of a run folder into ``out_dir/figures`` (default ``run_dir``); returns the
    PNG paths.

    Parameters
    ----------
    run_dir : Path
        A run folder.
    renders : sequence of str
        Modes rendered in 3D.
    out_dir : Path, optional
        Where the figures go.

    Returns
    -------
    list of Path
        The PNG files (axes in SI units).
    """
    figs = Path(out_dir or run_dir) / "figures"
    out = []
    if (run_dir / "basis.h5").exists():
        basis = load_basis(run_dir / "basis.h5")
        out.append(save_figure(wheel_mobility_figure(basis), figs / "wheel_mobility")[0])
        out.append(save_figure(mode_atlas_figure(basis), figs / "mode_atlas")[0])
        try:
            for label in renders:
                if label in basis.label:
                    out.append(
                        render_mode(
                            basis, label, figs / f"mode {label}.png", window_size=(640, 480)
                        )
                    )
        except ImportError:  # pyvista is optional for the report
            pass
    if (run_dir / "rail.h5").exists():
        branches = list(load_rail_result(run_dir / "rail.h5").branches)
        out.append(save_figure(dispersion_figure(branches), figs / "rail_dispersion")[0])
    return out


MODE_COLUMNS = (
    "label",
    "n",
    "m",
    "family",
    "f [Hz]",
    "mult.",
    "damping",
    "contact r / c / z",
    "confidence",
)


def _wheel_modes(path: Path) -> list[str]:
    """The full mode table of modes.json: every column a user checks a label by."""
    rows = json.loads(path.read_text())
    table = []
    for r in rows:
        share = r["contact_share"]
        confidence = (
            f"{r['confidence']:.2f} {r['reason']}" + (" LOW" if r.get("low_confidence") else "")
            if "confidence" in r
            else ""
        )
        table.append(
            [
                r["label"],
                r["n"],
                "" if r["m"] < 0 else r["m"],
                r["family"],
                f"{r['f_hz']:.1f}",
                r["multiplicity"],
                f"{r['damping_ratio']:.2g}",
                f"{share['radial']:.2f} / {share['circumferential']:.2f} / {share['axial']:.2f}",
                confidence,
            ]
        )
    return ["<h2>Modes</h2>" + _table(MODE_COLUMNS, table)]


def _cut_ons(path: Path) -> list[str]:
    rows = [[r["f_hz"], r["label"]] for r in csv.DictReader(path.open())]
    return ["<h2>Rail cut-on frequencies</h2>" + _table(["f [Hz]", "wave"], rows)]


def _wheel_rom(path: Path) -> list[str]:
    r = json.loads(path.read_text())
    return [
        f"<h2>Wheel ROM</h2><p>{len(r['modes'])} modes, {r['n_states']} states, "
        f"{r['n_pseudo_modes']} residual pseudo-modes; max error against the modal sum "
        f"{100 * r['max_relative_error_vs_modal_sum']:.2f} %</p>"
    ]


def _rail_rom(path: Path) -> list[str]:
    fits = json.loads(path.read_text())["fits"]
    rows = [
        [
            f["direction"],
            ", ".join(f"{x:.0f}" for x in f["f_hz"]),
            f"{f['rms_error_db']:.2f}",
            f"{f['max_error_db']:.2f}",
            f["passive"],
            "; ".join(f["notes"]),
        ]
        for f in fits
    ]
    header = ["direction", "f_n [Hz]", "rms [dB]", "max [dB]", "passive", "notes"]
    return ["<h2>Rail ROM</h2>" + _table(header, rows)]


def _squeal(path: Path) -> list[str]:
    s = json.loads(path.read_text())
    rows = [
        [
            f"{u['f_hz']:.1f}",
            f"{u['growth_rate_per_s']:.3g}",
            u["mechanism"],
            ", ".join(f"{k} {100 * v:.0f}%" for k, v in list(u["wheel_participation"].items())[:3]),
        ]
        for u in s["cea"]["unstable"]
    ]
    nyq = [
        [f"{u['f_hz']:.1f}", f"{u['loop_gain']:.2f}", ", ".join(u["responsible_modes"])]
        for u in s["nyquist"]["unstable"]
    ]
    cea = (
        _table(["f [Hz]", "growth [1/s]", "mechanism", "wheel modes"], rows)
        if rows
        else "<p>stable</p>"
    )
    crossings = (
        _table(["f [Hz]", "loop gain", "responsible modes"], nyq)
        if nyq
        else "<p>no crossing above 1</p>"
    )
    return [
        "<h2>Squeal: complex eigenvalues</h2>" + cea,
        "<h2>Squeal: Nyquist crossings</h2>" + crossings,
    ]


def _study(path: Path) -> list[str]:
    st = json.loads(path.read_text())
    ranking = [
        [
            r["rank"],
            r["name"],
            f"{r['score']:.3f}",
            f"{r['squealing_bands_per_variant']:.3f}",
            r["coupling_prone_pairs"],
        ]
        for r in st["ranking"]
    ]
    header = ["rank", "wheel", "score", "squealing bands / variant", "coupling-prone pairs"]
    parts = [
        f"<h2>Study {html.escape(st['name'])} ({html.escape(st['kind'])}, seed {st['seed']})</h2>"
        + _table(header, ranking)
        + f"<p>score: {html.escape(st['score'])}</p>"
    ]
    rows = [
        [
            c["name"],
            x["name"],
            "-" if not x.get("point_rz") else f"{1e3 * x['point_rz'][1]:.2f}",
            f"{x['contact_angle_deg']:.2f}",
            f"{x['normal_load_n'] / 1e3:.1f}",
            f"{x['k_hertz_n_per_m']:.3g}",
        ]
        for c in st.get("contacts", [])
        for x in c["contacts"]
    ]
    if rows:
        header = [
            "state",
            "contact",
            "z on the wheel [mm]",
            "contact angle [deg]",
            "normal load [kN]",
            "k_H [N/m]",
        ]
        parts.append("<h2>Contact per state</h2>" + _table(header, rows))
    if st.get("failed"):
        failed = [[f["name"], f["task"], f["error"]] for f in st["failed"]]
        parts.append(
            "<h2>Failed tasks (states left out)</h2>" + _table(["state", "task", "error"], failed)
        )
    return parts


def _occurrence(path: Path) -> list[str]:
    rows = list(csv.DictReader(path.open()))
    if not rows:
        return []
    bands = sorted({float(r["band_hz"]) for r in rows})
    names = list(dict.fromkeys(r["name"] for r in rows))
    value = {(r["name"], float(r["band_hz"])): float(r["occurrence_percent"]) for r in rows}
    table = _table(
        ["wheel"] + [f"{b:.0f} Hz" for b in bands],
        [[n] + [f"{value[(n, b)]:.0f}" for b in bands] for n in names],
    )
    return ["<h2>Squeal occurrence [%] per one-third-octave band</h2>" + table]


SECTIONS = (
    ("modes.json", _wheel_modes),
    ("cut_ons.csv", _cut_ons),
    ("wheel_rom.json", _wheel_rom),
    ("rail_rom.json", _rail_rom),
    ("squeal.json", _squeal),
    ("study.json", _study),
    ("occurrence.csv", _occurrence),
)
"""The report's sections in page order: the file each is read from and the function that writes
its HTML."""


def _sections(run_dir: Path) -> list[str]:
    parts = [
        part
        for name, make in SECTIONS
        if (run_dir / name).exists()
        for part in make(run_dir / name)
    ]
    rrds = sorted(run_dir.glob("*.rrd"))
    if rrds:
        links = "".join(
            f'<li><a href="{html.escape(p.name)}">{html.escape(p.name)}</a> '
            f"(open with <code>rerun {html.escape(p.name)}</code>)</li>"
            for p in rrds
        )
        parts.append(f"<h2>Recordings</h2><ul>{links}</ul>")
    return parts


def write_report(
    run_dir: str | Path,
    title: str | None = None,
    out_dir: str | Path | None = None,
    command: str | None = None,
) -> Path:
    """Write ``report.html`` (self-contained) and its figures from the files of ``run_dir``.

    Parameters
    ----------
    run_dir : str or Path
        A folder of femodal results (basis.h5, modes.json, rail.h5, squeal.json, ...; SI units).
    title : str, optional
        Page title (default: the folder's name).
    out_dir : str or Path, optional
        Where to write (default ``run_dir``; the CLI stages it).
    command : str, optional
        The command line that made the report, shown with the version and date.

    Returns
    -------
    Path
        The page's path.
    """
    run_dir = Path(run_dir)
    out_dir = Path(out_dir or run_dir)
    if not run_dir.is_dir():
        raise InputError(f"'{run_dir}' is not a folder of femodal results.")
    pictures = report_figures(run_dir, out_dir=out_dir)
    made = {p.name for p in pictures}
    # e.g. squeal's Nyquist
    pictures += sorted(p for p in (run_dir / "figures").glob("*.png") if p.name not in made)
    parts = _sections(run_dir)
    if not parts and not pictures:
        raise InputError(
            f"'{run_dir}' holds no femodal results (modes.json, rail.h5, squeal.json, ...)."
        )
    style = (
        "body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}table{border-collapse:collapse;"
        "margin:1em 0}td,th{border:1px solid #ccc;padding:2px "
        "8px;text-align:right}img{max-width:100%}"
        "figure{display:inline-block;margin:0.5em;max-width:48%}figure.wide{max-width:100%}"
    )
    made_at = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    inputs = ", ".join(sorted(p.name for p in run_dir.iterdir() if p.is_file()))
    provenance = (
        f"<p>femodal {html.escape(version('femodal'))}, {made_at}; from "
        f"{html.escape(str(run_dir))}: {html.escape(inputs)}</p>"
        + (f"<p>command: <code>{html.escape(command)}</code></p>" if command else "")
    )
    page = (
        f"<!DOCTYPE html><html><head><meta charset='utf-8'>"
        f"<title>{html.escape(title or run_dir.name)}</title><style>{style}</style></head><body>"
        f"<h1>{html.escape(title or f'femodal report: {run_dir.name}')}</h1>"
        + provenance
        + "".join(parts)
        + ("<h2>Figures</h2>" + "".join(_img(p) for p in pictures) if pictures else "")
        + "</body></html>"
    )
    out = out_dir / "report.html"
    atomic_write(out, lambda tmp: Path(tmp).write_text(page))
    return out
