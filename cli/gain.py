"""`modelkit gain`: amplitude gain of one output over in-phase inputs for scenario variants in one plot."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import numpy as np
import typer
from rich.markup import escape

from modelkit_cli import views


def gain(
    scenarios: Annotated[list[str], typer.Argument(help="Scenarios (files or names) with the same analysis inputs.")],
    output: Annotated[str, typer.Option("--output", help="Output of the scenarios' analysis, e.g. FZ_M3.")],
    out: Annotated[Optional[Path], typer.Option("--out", help="PNG (default results/<first scenario>.gain.png); a CSV beside it.")] = None,
    kit: Annotated[Optional[Path], typer.Option("--kit", help="Kit folder.")] = None,
) -> None:
    """Amplitude gain |sum_j H_output,j| over frequency (equal forces at all inputs, in phase; seed 003 Fig. 3)."""
    from modelkit.linear.gain import variant_gains
    from modelkit.output_files import PLOT, checked_output
    from modelkit_cli.app import _open, kit_folder

    first = scenarios[0]
    kit_dir = kit_folder(first, kit)
    kit_obj, _, _ = _open(kit_dir)
    plot = checked_output(out, "--out", PLOT) or kit_obj.root / "results" / f"{Path(first).stem}.gain.png"
    curves = variant_gains(kit_obj, scenarios, output, plot)
    rows = []
    for name, g in curves.gains.items():
        peaks = [k for k in range(1, g.size - 1) if g[k - 1] < g[k] >= g[k + 1]]
        rows.append([name, f"{g.max():.3g}", f"{curves.frequency_hz[int(np.argmax(g))]:.3g}",
                     ", ".join(f"{curves.frequency_hz[k]:.3g} Hz: {g[k]:.3g}" for k in peaks)])
    views.console.print(views.table(escape(f"amplitude gain of {output} [{curves.unit}]"),
                                    ["scenario", "max", "at [Hz]", "peaks"], rows))
    for path in curves.written:
        views.console.print(escape(f"wrote {path}"))
