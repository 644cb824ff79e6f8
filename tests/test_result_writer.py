"""The result writer: samples appended in chunks of any size reach the file exactly, in HDF5's
own shuffle + gzip encoding (the writer compresses whole chunks itself), also when the run stops
in the middle of a chunk."""

from __future__ import annotations

from dataclasses import fields, replace
from pathlib import Path

import h5py
import numpy as np
import pytest

from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.mbs.assembly import assemble
from modelkit.results.writer import CHUNK_ROWS, ResultWriter
from modelkit.solve.time_integration import Chunk, integrator

KIT = Path(__file__).resolve().parents[1]
T_END = 0.25  # the chain at h = 1e-4 s, a sample per step: 2501 samples


@pytest.fixture(scope="module")
def chain():
    kit, _ = read_kit(KIT)
    system = resolve_scenario(kit, kit.scenarios["chain_axial"])
    system = replace(system, solver=replace(system.solver, t_end=T_END))
    assembly = assemble(system)
    samples = list(integrator(assembly, system.solver).chunks(T_END))
    whole = Chunk(*(np.concatenate([getattr(c, f.name) for c in samples]) for f in fields(Chunk)))
    return assembly, whole


def _pieces(whole: Chunk, sizes: list[int]) -> list[Chunk]:
    """The samples of `whole` cut into consecutive chunks of the given sizes (the rest last)."""
    edges = np.cumsum([0, *sizes, whole.time.size - sum(sizes)])
    return [Chunk(*(getattr(whole, f.name)[a:b] for f in fields(Chunk))) for a, b in zip(edges[:-1], edges[1:])]


def test_chunks_of_any_size_reach_the_file_exactly(chain, tmp_path: Path) -> None:
    assembly, whole = chain
    path = tmp_path / "chain.h5"
    writer = ResultWriter(path, assembly, {})
    for piece in _pieces(whole, [1, 700, 3, 1024, 511]):
        writer.append(piece)
    writer.finish("complete")
    with h5py.File(path) as f:
        assert f["time"].compression == "gzip" and f["time"].shuffle and f["time"].chunks == (CHUNK_ROWS,)
        assert np.array_equal(f["time"][:], whole.time)  # bit for bit, the padded last chunk cut off
        body = f"bodies/{assembly.body_paths[-1]}"
        assert np.array_equal(f[f"{body}/position"][:], whole.pos[:, -1])
        assert np.array_equal(f[f"{body}/acceleration"][:], whole.w[:, 6 * (assembly.n_bodies - 1):6 * assembly.n_bodies - 3])
        assert f["time"].id.get_storage_size() < 0.8 * whole.time.nbytes  # compressed


def test_a_run_that_stops_keeps_every_sample_appended(chain, tmp_path: Path) -> None:
    # a solver failure or Ctrl-C ends the run between two chunks: the samples of the unfinished
    # HDF5 chunk are written by `finish`
    assembly, whole = chain
    path = tmp_path / "stopped.h5"
    writer = ResultWriter(path, assembly, {})
    writer.append(_pieces(whole, [1500])[0])
    writer.finish("failed", "stopped by the test")
    with h5py.File(path) as f:
        assert f.attrs["status"] == "failed"
        assert f["time"].shape == (1500,) and np.array_equal(f["time"][:], whole.time[:1500])
