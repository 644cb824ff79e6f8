"""Reading a result file back: channels by path, with their units and frames."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np

from modelkit.kit.errors import KitError, Where, did_you_mean


@dataclass(frozen=True)
class Channel:
    path: str
    data: np.ndarray
    unit: str
    frame: str


class Result:
    """A result file opened for reading; channel paths are `sensors/<name>/acceleration`, ..."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        if not self.path.is_file():
            raise KitError("result file not found", Where(self.path))
        try:
            self._file = h5py.File(self.path, "r")
        except OSError as exc:
            raise KitError(f"not a readable HDF5 result file ({exc})", Where(self.path)) from None
        self.attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in self._file.attrs.items()}

    def __enter__(self) -> Result:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()

    def close(self) -> None:
        self._file.close()

    @property
    def status(self) -> str:
        return str(self.attrs.get("status", "unknown"))

    def require_time_series(self) -> None:
        """A KitError on the file unless it is a time-domain result (modes and FRF files have no /time)."""
        if "time" not in self._file:
            kind = self.attrs.get("kind", "")
            raise KitError(f"not a time-domain result (no /time{'; a ' + kind + ' file' if kind else ''})",
                           Where(self.path))

    @property
    def time(self) -> np.ndarray:
        self.require_time_series()
        return self._file["time"][()]

    @property
    def solver(self) -> dict:
        return json.loads(self.attrs.get("solver", "{}"))

    def channels(self) -> list[tuple[str, str, str, tuple[int, ...]]]:
        """(path, unit, frame, shape) of every dataset with a unit."""
        found: list[tuple[str, str, str, tuple[int, ...]]] = []

        def visit(name: str, obj: object) -> None:
            if isinstance(obj, h5py.Dataset) and "unit" in obj.attrs:
                found.append((name, str(obj.attrs["unit"]), str(obj.attrs["frame"]), obj.shape))

        self._file.visititems(visit)
        return found

    def __getitem__(self, path: str) -> Channel:
        if path not in self._file or not isinstance(self._file[path], h5py.Dataset):
            raise KitError(f"no channel '{path}' in the result" + did_you_mean(path, [c[0] for c in self.channels()]),
                           Where(self.path))
        ds = self._file[path]
        return Channel(path, ds[()], str(ds.attrs.get("unit", "")), str(ds.attrs.get("frame", "")))

    def attributes(self, path: str) -> dict:
        """The attributes of a channel (unit, frame, description, and e.g. an operating channel's
        display_unit, order, order_of), strings decoded."""
        self[path]  # the channel must exist (the usual error otherwise)
        return {k: (v.decode() if isinstance(v, bytes) else v) for k, v in self._file[path].attrs.items()}

    def parameters(self) -> dict[str, tuple[float, str, str]]:
        table = self._file["scenario/parameters"][()]
        return {r["path"].decode(): (float(r["value"]), r["unit"].decode(), r["source"].decode()) for r in table}


def open_result(path: str | Path) -> Result:
    """Open a result file written by `modelkit run`."""
    return Result(Path(path))
