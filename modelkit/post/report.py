"""`modelkit report RESULT`: a small HTML page with the standard plots of a run for a quick look:
the operating speeds over time, the order map and the RMS shares of the declared orders at every
acceleration sensor, and the band shares of the element forces of the mounts and couplings
(the blocked forces into the structure). Every figure is made by a modelkit.post.tools command,
so its numbers are in the result's /post group as well."""

from __future__ import annotations

import html
from pathlib import Path

import numpy as np

from modelkit.post import tools
from modelkit.post.orders import orders_from_result
from modelkit.post.output import Column
from modelkit.post.plots import line_plot
from modelkit.results.reader import open_result


def _operating_plot(result: Path, folder: Path) -> Path | None:
    with open_result(result) as r:
        speeds = [(p, r[p]) for p, unit, _, shape in r.channels() if p.startswith("operating/") and unit == "rad/s"]
        if not speeds:
            return None
        t = r.time
    ys = [Column(p.split("/", 1)[1], c.data * 60 / (2 * np.pi), "rpm") for p, c in speeds]
    return line_plot(folder / "speeds.png", Column("time", t, "s"), ys, "operating speeds", y_label="speed [rpm]")


def write_report(result: Path, output: Path | None = None) -> Path:
    """Write the report page (and its figures in a folder next to it); returns the page."""
    page = output or result.with_suffix(".html")
    folder = page.with_suffix("")
    with open_result(result) as r:
        r.require_time_series()  # before anything is written
        sensors = sorted({p.split("/")[1] for p, unit, _, shape in r.channels()
                          if p.startswith("sensors/") and p.endswith("/acceleration")})
        loads = [p for p, *_ in r.channels() if p.startswith("forces/") and p.endswith("/force")
                 and any(k in p for k in ("mount", "coupling", "spring", "damper"))]
        status, scenario = r.status, r.attrs.get("scenario", "")
    folder.mkdir(parents=True, exist_ok=True)
    declared = sorted(orders_from_result(result))
    sections: list[tuple[str, list[Path], list[tuple[str, str]]]] = []
    speeds = _operating_plot(result, folder)
    if speeds:
        sections.append(("Operating speeds", [speeds], []))
    for name in sensors:
        channel = f"{name}.acceleration.z"
        if declared:
            w = tools.orders(result, channel, declared[:1], revolutions=2.0, plot=folder / f"{name}.orders.png",
                             csv=folder / f"{name}.orders.csv")
            sections.append((f"Order map at {name} (vertical)", w.plots, w.summary))
            w = tools.vkf(result, channel, declared, plot=folder / f"{name}.vkf.png", csv=folder / f"{name}.vkf.csv")
            sections.append((f"RMS shares over speed at {name}", w.plots[1:], w.summary))
        else:
            w = tools.spectrogram(result, channel, plot=folder / f"{name}.spectrogram.png",
                                  csv=folder / f"{name}.spectrogram.csv")
            sections.append((f"Spectrogram at {name} (vertical)", w.plots, w.summary))
    if len(loads) >= 2:
        w = tools.contributions(result, [f"{p}:z" for p in loads], plot=folder / "forces.png", csv=folder / "forces.csv")
        sections.append(("Vertical element forces: energy share per 1/3-octave band", w.plots, w.summary))
    parts = [f"<h1>{html.escape(scenario or result.stem)}</h1>",
             f"<p>result <code>{html.escape(str(result))}</code>, status {html.escape(status)}</p>"]
    for title, plots, summary in sections:
        parts.append(f"<h2>{html.escape(title)}</h2>")
        parts += [f'<img src="{html.escape(folder.name)}/{html.escape(p.name)}" alt="{html.escape(title)}">' for p in plots]
        if summary:
            rows = "".join(f"<tr><td>{html.escape(k)}</td><td>{html.escape(v)}</td></tr>" for k, v in summary)
            parts.append(f"<table>{rows}</table>")
    page.write_text("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>modelkit report</title>"
                    "<style>body{font-family:sans-serif;max-width:1000px}img{max-width:100%}"
                    "td{padding:2px 8px}</style></head><body>\n" + "\n".join(parts) + "\n</body></html>\n")
    return page
