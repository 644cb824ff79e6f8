"""Writing a run's HDF5 file while it runs: chunked, compressed, flushed every few seconds.

Layout (docs/result-file.md): root attributes (provenance, status), /scenario (resolved
parameters), /time, /bodies/<path>/..., /sensors/<name>/..., /forces/<element>/...,
/excitations/<name>/value. Every dataset carries `unit` and `frame` attributes.

The writer keeps the samples of each dataset until they fill an HDF5 chunk (CHUNK_ROWS), then
shuffles and deflates the chunk itself and hands HDF5 the compressed bytes (H5Dwrite_chunk; the
datasets declare the same shuffle + gzip filters, so any HDF5 reader decodes them). Each chunk is
compressed once, and while zlib compresses Python's lock is free, so that the integrator on the
other thread never waits for it (HDF5's own filters would run under the lock, in every flush).
A flush writes what HDF5 holds in memory (metadata: the chunks are written as they fill);
`finish` writes the samples of the last, partly filled chunk.
"""

from __future__ import annotations

import json
import time
import zlib
from dataclasses import asdict
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from modelkit import __version__
from modelkit.mbs.assembly import Assembly
from modelkit.mbs.families import FAMILIES
from modelkit.results.outputs import (OutputPlan, SensorPlan, driven_marker_motion, node_frame, operating_channels,
                                      rotations, sensor_channels)
from modelkit.solve.time_integration import Chunk

SENSOR_UNITS = {"position": "m", "velocity": "m/s", "acceleration": "m/s^2", "orientation": "1",
                "angular_velocity": "rad/s", "angular_acceleration": "rad/s^2"}
FLUSH_SECONDS = 2.0
CHUNK_ROWS = 1024  # samples per HDF5 chunk
GZIP_LEVEL = 3


class ResultWriter:
    """One result file; `append` chunks as they come, `finish` with the final status."""

    def __init__(self, path: Path, assembly: Assembly, provenance: dict[str, Any]) -> None:
        self.path = path
        self.assembly = assembly
        self.plan = OutputPlan.of(assembly)
        path.parent.mkdir(parents=True, exist_ok=True)
        self.file = h5py.File(path, "w", libver="latest")
        self._last_flush = time.monotonic()
        self.samples = 0  # appended
        self._written = 0  # in the file's chunks
        system = assembly.system
        root = self.file.attrs
        root["modelkit_version"] = __version__
        root["created"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
        root["status"] = "running"
        root["message"] = ""
        root["scenario"] = system.scenario
        root["model"] = system.model
        root["loadcase"] = system.loadcase
        root["scenario_sha256"] = system.scenario_sha256
        root["solver"] = json.dumps(asdict(system.solver))
        for key, value in provenance.items():
            root[key] = value
        scenario = self.file.create_group("scenario")
        table = np.array([(p.path, p.value, p.unit, p.source) for p in system.parameters],
                         dtype=[("path", h5py.string_dtype()), ("value", "f8"), ("unit", h5py.string_dtype()),
                                ("source", h5py.string_dtype())])
        scenario.create_dataset("parameters", data=table)
        scenario.attrs["tree"] = json.dumps([asdict(n) for n in system.tree])
        self.datasets: list[tuple[h5py.Dataset, Any]] = []
        self._pending: list[list[np.ndarray]] = []  # per dataset, the rows not yet in a chunk
        self._rows_written: list[int] = []  # per dataset, the rows in its chunks
        # per chunk of samples being appended: sensor channels and marker axes, each computed once
        self._sensors: dict[str, dict[str, np.ndarray]] = {}
        self._frames: dict[int, np.ndarray] = {}
        self._channel("time", (), "s", "", lambda c: c.time)
        for b in self.plan.bodies:
            g = f"bodies/{assembly.body_paths[b]}"
            origin = "frame origin (flexible body)" if assembly.body_paths[b] in assembly.flexible_paths else "centre of mass"
            self._channel(f"{g}/position", (3,), "m", "global", lambda c, b=b: c.pos[:, b], origin)
            self._channel(f"{g}/quaternion", (4,), "1", "global", lambda c, b=b: c.quat[:, b], "w, x, y, z; body to global")
            self._channel(f"{g}/velocity", (3,), "m/s", "global", lambda c, b=b: c.u[:, 6 * b:6 * b + 3])
            self._channel(f"{g}/angular_velocity", (3,), "rad/s", "body", lambda c, b=b: c.u[:, 6 * b + 3:6 * b + 6])
            self._channel(f"{g}/acceleration", (3,), "m/s^2", "global", lambda c, b=b: c.w[:, 6 * b:6 * b + 3])
            self._channel(f"{g}/angular_acceleration", (3,), "rad/s^2", "body", lambda c, b=b: c.w[:, 6 * b + 3:6 * b + 6])
        flex, nb6 = assembly.flexible, 6 * assembly.n_bodies
        for f, (b, qo, n) in enumerate(zip(flex.body, flex.qo, flex.n)):
            if b not in self.plan.bodies:
                continue
            g, lo, hi = f"bodies/{assembly.body_paths[b]}", int(qo), int(qo + n)
            note = "Craig-Bampton modal coordinates (mass-normalised free modes of the reduced body)"
            self._channel(f"{g}/modal", (int(n),), "1", "body", lambda c, lo=lo, hi=hi: c.q[:, lo:hi], note)
            self._channel(f"{g}/modal_velocity", (int(n),), "1/s", "body",
                          lambda c, lo=lo, hi=hi: c.u[:, nb6 + lo:nb6 + hi], note)
        if assembly.n_states:
            # the element states (series-damper deflections, motor currents, cage angles ...), so
            # that a linear analysis can take its operating point at an instant of the run
            self._channel("states", (assembly.n_states,), "1", "", lambda c: c.z,
                          "element states in SI units, in the order of the attribute `names`")
            self.file["states"].attrs["names"] = json.dumps(list(assembly.state_names()))
        for s in self.plan.sensors:
            frame = "global" if s.frame == "global" else f"body {s.frame}"
            for q in s.quantities:
                self._channel(f"sensors/{s.name}/{q}", (4,) if q == "orientation" else (3,), SENSOR_UNITS[q], frame,
                              lambda c, s=s, q=q: self._sensor(s, c)[q], f"marker {s.marker}")
        marker_index = {p: i for i, p in enumerate(assembly.marker_paths)}
        for e in self.plan.elements:
            element = system.elements[e]
            g = f"forces/{assembly.element_paths[e]}"
            note = f"{element.family} from {element.marker_from} to {element.marker_to}; load on the 'to' marker"
            self._channel(f"{g}/force", (3,), "N", "global", lambda c, e=e: c.force[:, e], note)
            self._channel(f"{g}/torque", (3,), "N*m", "global", lambda c, e=e: c.torque[:, e], note)
            m = marker_index[element.marker_from]
            self._channel(f"{g}/force_local", (3,), "N", f"marker {element.marker_from}",
                          lambda c, e=e, m=m: self._local(c, m, c.force[:, e]), note)
            self._channel(f"{g}/torque_local", (3,), "N*m", f"marker {element.marker_from}",
                          lambda c, e=e, m=m: self._local(c, m, c.torque[:, e]), note)
            for k, (name, unit, description) in enumerate(FAMILIES[element.family].values):
                self._channel(f"{g}/{name}", (), unit, "", lambda c, e=e, k=k: c.values[:, e, k], description)
        self._operating: dict[str, np.ndarray] = {}  # the operating channels of the chunk being appended
        for op in self.plan.operating:
            note = op.description + (f" (display in {op.display_unit})" if op.display_unit else "")
            self._channel(f"operating/{op.name}", (), op.unit, "", lambda c, name=op.name: self._operating[name], note)
            attrs = self.file[f"operating/{op.name}"].attrs
            if op.display_unit:
                attrs["display_unit"] = op.display_unit
            if op.kind == "order":
                attrs["order"] = op.order
                attrs["order_of"] = op.source
        for k, name in enumerate(assembly.excitation_paths):
            x = system.excitations[k]
            unit = "N*m" if x.family == "torque" else "N"
            self._channel(f"excitations/{name}/value", (), unit, "", lambda c, k=k: c.excitation[:, k],
                          f"{x.family} at {x.marker}")

    def _sensor(self, plan: SensorPlan, chunk: Chunk) -> dict[str, np.ndarray]:
        if plan.name not in self._sensors:
            self._sensors[plan.name] = sensor_channels(plan, chunk)
        return self._sensors[plan.name]

    def _local(self, chunk: Chunk, marker: int, vectors: np.ndarray) -> np.ndarray:
        """Vectors resolved in the axes of a marker (its body's rotation times its local frame)."""
        if marker not in self._frames:
            self._frames[marker] = self._marker_axes(chunk, marker)
        return np.einsum("kji,kj->ki", self._frames[marker], vectors)

    def _marker_axes(self, chunk: Chunk, marker: int) -> np.ndarray:
        """(k, 3, 3) axes of a marker (global) at the samples of a chunk."""
        markers = self.assembly.model.markers
        kind, body = self.assembly.body_row(int(markers.body[marker]))
        local = markers.rotation[marker]
        if kind == "free":
            return rotations(chunk.quat[:, body]) @ local
        if kind == "driven":
            plan = SensorPlan("", "", kind, body, np.zeros(3), local, "global", -1, (),
                              (self.assembly.model.prescribed, self.assembly.model.tables, 6 * self.assembly.n_bodies))
            return driven_marker_motion(plan, chunk.time)[3] @ local
        if kind == "node":
            plan = SensorPlan("", "", kind, body, np.zeros(3), local, "global", -1, (),
                              (self.assembly.model.prescribed, self.assembly.model.tables, 6 * self.assembly.n_bodies),
                              self.assembly.flexible)
            return node_frame(plan, chunk) @ local
        return np.broadcast_to(local, (chunk.time.shape[0], 3, 3))

    def _channel(self, name: str, shape: tuple[int, ...], unit: str, frame: str, source, note: str = "") -> None:
        ds = self.file.create_dataset(name, shape=(0, *shape), maxshape=(None, *shape), chunks=(CHUNK_ROWS, *shape),
                                      dtype="<f8", compression="gzip", compression_opts=GZIP_LEVEL, shuffle=True)
        ds.attrs["unit"] = unit
        ds.attrs["frame"] = frame
        if note:
            ds.attrs["description"] = note
        self.datasets.append((ds, source))
        self._pending.append([])
        self._rows_written.append(0)

    def append(self, chunk: Chunk) -> None:
        self._operating = operating_channels(self.plan.operating, chunk)
        self._sensors, self._frames = {}, {}
        for (_, source), pending in zip(self.datasets, self._pending):
            pending.append(np.asarray(source(chunk), dtype="<f8"))
        self.samples += chunk.time.shape[0]
        if self.samples - self._written >= CHUNK_ROWS:
            self._write_chunks(self._written + (self.samples - self._written) // CHUNK_ROWS * CHUNK_ROWS)
        if time.monotonic() - self._last_flush > FLUSH_SECONDS:
            self.file.flush()
            self._last_flush = time.monotonic()

    def _write_chunks(self, end: int) -> None:
        """Write the pending rows up to sample `end` as whole chunks (the last one padded with
        zeros beyond the dataset's extent, as HDF5 stores edge chunks). Each dataset counts its
        own rows in chunks and takes its new count and pending rows only once its chunks are
        written, so that a Ctrl-C in between leaves every dataset consistent for `finish`."""
        for i, (ds, _) in enumerate(self.datasets):
            first = self._rows_written[i]
            if first == end:
                continue
            rows = np.concatenate(self._pending[i])
            ds.resize(end, axis=0)
            for start in range(0, end - first, CHUNK_ROWS):
                block = rows[start:start + CHUNK_ROWS]
                if block.shape[0] < CHUNK_ROWS:
                    block = np.concatenate([block, np.zeros((CHUNK_ROWS - block.shape[0], *block.shape[1:]), "<f8")])
                ds.id.write_direct_chunk((first + start,) + (0,) * (rows.ndim - 1), _deflated(block))
            self._pending[i], self._rows_written[i] = [rows[end - first:]], end
        self._written = end

    def solver_progress(self, time_s: float, wall_s: float, counts: dict[str, int]) -> None:
        """Append one row to /solver: simulated time, wall time and the solver's cumulative counts
        (steps, Newton iterations, Jacobian updates, step subdivisions), so that a run shows where
        its time went."""
        row = {"time": (time_s, "s"), "wall_time": (wall_s, "s"), **{k: (v, "1") for k, v in counts.items()}}
        for name, (value, unit) in row.items():
            path = f"solver/{name}"
            if path not in self.file:
                self.file.create_dataset(path, shape=(0,), maxshape=(None,), dtype="f8", chunks=(256,))
                self.file[path].attrs["unit"] = unit
                self.file[path].attrs["frame"] = ""
                self.file[path].attrs["description"] = ("cumulative count at the end of each chunk of samples"
                                                        if unit == "1" else f"{name} at the end of each chunk of samples")
            ds = self.file[path]
            ds.resize(ds.shape[0] + 1, axis=0)
            ds[-1] = value

    def finish(self, status: str, message: str = "", attributes: dict[str, Any] | None = None) -> None:
        if self.samples > self._written:
            self._write_chunks(self.samples)
        self.file.attrs["status"] = status
        self.file.attrs["message"] = message
        for key, value in (attributes or {}).items():
            self.file.attrs[key] = value
        self.file.flush()
        self.file.close()


def _deflated(block: np.ndarray) -> bytes:
    """A chunk of 8-byte values through HDF5's shuffle filter (byte k of every value together,
    k = 0..7) and deflate (zlib format, as HDF5's gzip filter writes it)."""
    shuffled = np.ascontiguousarray(block).view(np.uint8).reshape(-1, 8).T.tobytes()
    return zlib.compress(shuffled, GZIP_LEVEL)
