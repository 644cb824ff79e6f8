"""Writing a modal analysis to HDF5: the group /modes (layout in docs/result-file.md)."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from modelkit import __version__
from modelkit.kit.errors import KitError, Where
from modelkit.linear import coordinates as coords
from modelkit.linear.campbell import CampbellData
from modelkit.linear.mac import ModePair
from modelkit.linear.modal import MarkerRows
from modelkit.linear.modal_analysis import ModalAnalysis

STRINGS = h5py.string_dtype()


@dataclass(frozen=True)
class Comparison:
    """MAC of the modes against those of another modes file, and their pairing."""

    other: Path
    rows: str  # "markers" or "coordinates": which common rows were compared
    mac: np.ndarray  # (k, k_other)
    pairs: list[ModePair]


@dataclass(frozen=True)
class Sensitivities:
    """df_i/ds_e of the real modes for a scale (1 + s_e) on element e's stiffness."""

    elements: tuple[str, ...]
    table: np.ndarray  # (k_r, n_elements) Hz


def _dataset(group: h5py.Group, name: str, data: Any, unit: str, description: str) -> None:
    ds = group.create_dataset(name, data=data)
    ds.attrs["unit"] = unit
    ds.attrs["frame"] = ""
    ds.attrs["description"] = description


def _names(group: h5py.Group, name: str, names: tuple[str, ...] | list[str], description: str) -> None:
    ds = group.create_dataset(name, data=np.array(list(names), dtype=object), dtype=STRINGS)
    ds.attrs["unit"] = ""
    ds.attrs["frame"] = ""
    ds.attrs["description"] = description


def write_modes(path: Path, analysis: ModalAnalysis, attributes: dict[str, Any],
                campbell: CampbellData | None = None, markers: MarkerRows | None = None,
                sensitivities: Sensitivities | None = None, comparison: Comparison | None = None) -> Path:
    """A new HDF5 file with root attributes (provenance, `attributes`) and /modes."""
    path.parent.mkdir(parents=True, exist_ok=True)
    modes, energy, system = analysis.modes, analysis.energy, analysis.system
    with h5py.File(path, "w") as f:
        f.attrs["modelkit_version"] = __version__
        f.attrs["created"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
        f.attrs["status"] = "complete"
        f.attrs["message"] = ""
        for key, value in attributes.items():
            f.attrs[key] = value
        g = f.create_group("modes")
        g.attrs["operating_point"] = system.operating_point
        g.attrs["fmax_hz"] = analysis.fmax_hz
        g.attrs["rigid_body_modes"] = analysis.rigid_body_modes
        g.attrs["frequency_frame"] = system.frequency_frame
        g.attrs["spinning_body"] = system.spinning[0].body if system.spinning else ""
        g.attrs["spin_speed"] = system.spinning[0].speed if system.spinning else 0.0
        g.attrs["axisymmetric"] = all(s.axisymmetric for s in system.spinning)
        _names(g, "coordinates", system.coordinates, "rows of the shapes: <body>.x|y|z (m, COM, global), "
               ".rx|ry|rz (rad, body frame), .q<k> (modal coordinate)")
        _names(g, "states", system.states, "rows of the element-state shapes")
        _dataset(g, "number", analysis.numbers, "1", "mode number, ascending natural frequency")
        _dataset(g, "frequencies", modes.natural_frequencies_hz, "Hz", "natural frequency |lambda| / 2 pi")
        _dataset(g, "damped_frequencies", modes.damped_frequencies_hz, "Hz", "Im(lambda) / 2 pi")
        _dataset(g, "damping_ratio", modes.damping_ratios, "1", "-Re(lambda) / |lambda|")
        _dataset(g, "whirl", analysis.whirl, "1", "whirl of the spinning body: +1 forward, -1 backward, 0 none")
        _dataset(g, "eigenvalue", modes.eigenvalues, "1/s", "lambda of the state matrix (complex)")
        _dataset(g, "complex_shapes", modes.shapes, "m, rad, 1", "(n, k) displacement part, largest component 1")
        _dataset(g, "state_shapes", modes.state_shapes, "", "(m, k) element-state part, same scaling")
        if markers is not None:
            m = g.create_group("markers")
            _names(m, "names", markers.names, "rows: <marker path>.x|y|z, global displacement")
            _dataset(m, "complex_shapes", markers.shapes(modes.shapes), "m", "(rows, k) of the complex modes")
            _dataset(m, "real_shapes", markers.shapes(analysis.real_shapes), "m", "(rows, k_r) of the real modes")
        real = g.create_group("real")
        _dataset(real, "frequencies", analysis.real_frequencies_hz, "Hz", "undamped (K, M), rigid-body modes at 0")
        _dataset(real, "shapes", analysis.real_shapes, "m, rad, 1", "(n, k_r) mass-normalised: phi^T M phi = I")
        if sensitivities is not None:
            _names(real, "elements", sensitivities.elements, "columns of sensitivity")
            _dataset(real, "sensitivity", sensitivities.table, "Hz", "(k_r, elements) df/ds for the stiffness of "
                     "each element scaled by (1 + s): phi^T K_e phi / (8 pi^2 f)")
        e = g.create_group("energy")
        _names(e, "bodies", energy.bodies, "rows of the *_by_body shares")
        _names(e, "kinds", coords.KINDS, "rows of the *_by_kind shares")
        for name, values in (("kinetic", energy.kinetic), ("potential", energy.potential),
                             ("kinetic_by_body", energy.kinetic_by_body),
                             ("potential_by_body", energy.potential_by_body),
                             ("kinetic_by_kind", energy.kinetic_by_kind),
                             ("potential_by_kind", energy.potential_by_kind)):
            _dataset(e, name, values, "1",
                     f"{name.replace('_', ' ')} energy share of each complex mode (columns sum to 1)")
        if comparison is not None:
            c = g.create_group("mac")
            c.attrs["other"] = str(comparison.other)
            c.attrs["rows"] = comparison.rows
            _dataset(c, "matrix", comparison.mac, "1", "(k, k_other) MAC of these modes against the other file's")
            pairs = np.array([[p.first + 1, p.second + 1] for p in comparison.pairs], dtype=int).reshape(-1, 2)
            _dataset(c, "pairs", pairs, "1", "mode number here, mode number in the other file (MAC pairing)")
        if campbell is not None:
            c = g.create_group("campbell")
            _dataset(c, "speed", campbell.speeds, campbell.speed_unit, "the drives' angular speed or the vehicle speed")
            _dataset(c, "frequencies", campbell.frequencies_hz, "Hz", "(speeds, tracks) natural frequency, NaN: lost")
            _dataset(c, "damping_ratio", campbell.damping_ratios, "1", "(speeds, tracks)")
            _dataset(c, "whirl", campbell.whirl, "1", "+1 forward, -1 backward, 0 no whirl")
    return path


@dataclass(frozen=True)
class StoredModes:
    """The complex modes of a modes file, on its coordinates and (when written) its markers."""

    path: Path
    frequencies_hz: np.ndarray  # (k,)
    coordinates: tuple[str, ...]
    shapes: np.ndarray  # (n, k) complex
    marker_names: tuple[str, ...]
    marker_shapes: np.ndarray  # (r, k) complex, r = 0 without markers


def read_modes(path: Path) -> StoredModes:
    """The complex modes of a file written by write_modes (a KitError names the file otherwise)."""
    try:
        with h5py.File(path, "r") as f:
            g = f["modes"]
            names = lambda ds: tuple(v.decode() if isinstance(v, bytes) else str(v) for v in ds[:])  # noqa: E731
            markers = g.get("markers")
            return StoredModes(Path(path), g["frequencies"][:], names(g["coordinates"]), g["complex_shapes"][:],
                               names(markers["names"]) if markers is not None else (),
                               markers["complex_shapes"][:] if markers is not None else np.zeros((0, 0)))
    except (OSError, KeyError) as exc:
        raise KitError(f"not a modes file of `modelkit modal` ({exc})", Where(Path(path))) from None
