"""The numbers behind a plot: a CSV file (header `name [unit]`) and an HDF5 group of the result
file (`/post/<tool>/<label>/<column>`, each dataset with a `unit` attribute), so every figure can
be redrawn or compared without the tool that made it."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np


@dataclass(frozen=True)
class Column:
    name: str
    values: np.ndarray  # (n,) or (n, m) for a map (written to HDF5 only)
    unit: str


def write_csv(path: Path, columns: list[Column]) -> Path:
    """One row per sample of the 1-D columns (all of the same length), header `name [unit]`."""
    flat = [c for c in columns if np.ndim(c.values) == 1]
    lengths = {len(c.values) for c in flat}
    if len(lengths) != 1:
        raise ValueError(f"CSV columns differ in length: {sorted(lengths)}")
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([f"{c.name} [{c.unit}]" for c in flat])
        for row in zip(*(np.asarray(c.values) for c in flat)):
            w.writerow([f"{v:.9g}" for v in row])
    return path


def write_group(result: Path, tool: str, label: str, columns: list[Column], attributes: dict | None = None) -> str:
    """Write the columns to `/post/<tool>/<label>` of the HDF5 file `result` (replaced if present);
    returns the group path."""
    group = f"post/{tool}/{label}"
    written = f"{group}.being_written"  # the old group stays until the new one is complete
    with h5py.File(result, "a") as f:
        if written in f:
            del f[written]
        g = f.create_group(written)
        for c in columns:
            d = g.create_dataset(c.name, data=np.asarray(c.values))
            d.attrs["unit"] = c.unit
            d.attrs["frame"] = ""
        for key, value in (attributes or {}).items():
            g.attrs[key] = value
        if group in f:
            del f[group]
        f.move(written, group)
    return group
