"""The SQLite index: incremental sync by file hash, WAL mode, listing, and `init`."""

from __future__ import annotations

import json
import os
import sqlite3
import time
from pathlib import Path

from conftest import Cli
from modelkit.kit.index import open_kit


def test_sync_reads_only_changed_files(kit_dir: Path) -> None:
    _, _, first = open_kit(kit_dir)
    assert first.written and len(first.parsed) == 12
    _, _, second = open_kit(kit_dir)
    assert second.read == [] and second.parsed == [] and len(second.unchanged) == 12 and not second.written

    spring = kit_dir / "components/spring/component.yaml"
    spring.write_text(spring.read_text().replace("default: 100 N/mm", "default: 120 N/mm"))
    _, engine, third = open_kit(kit_dir)
    assert third.read == third.parsed == ["components/spring/component.yaml"]
    assert third.written
    with sqlite3.connect(kit_dir / ".modelkit/index.db") as db:
        (default,) = db.execute("select \"default\" from interfaces where component='spring' and name='k'").fetchone()
    assert default == "120 N/mm"

    # Touched but identical content: read (size/mtime changed) but not parsed again.
    os.utime(spring, ns=(time.time_ns(), time.time_ns() + 10**9))
    _, _, fourth = open_kit(kit_dir)
    assert fourth.read == ["components/spring/component.yaml"] and fourth.parsed == []


def test_removed_file_leaves_the_index(kit_dir: Path) -> None:
    open_kit(kit_dir)
    (kit_dir / "components/spring/bushing/implementation.yaml").unlink()
    (kit_dir / "components/spring/bushing").rmdir()
    sc = kit_dir / "scenarios/sc.yaml"
    sc.write_text(sc.read_text().replace('"st.s0": bushing', '"st.s0": linear'))
    _, _, report = open_kit(kit_dir)
    assert report.removed == ["components/spring/bushing/implementation.yaml"]
    with sqlite3.connect(kit_dir / ".modelkit/index.db") as db:
        assert db.execute("select name from implementations where component='spring'").fetchall() == [("linear",)]


def test_wal_mode_and_database_url(kit_dir: Path, tmp_path: Path) -> None:
    open_kit(kit_dir)
    with sqlite3.connect(kit_dir / ".modelkit/index.db") as db:
        assert db.execute("pragma journal_mode").fetchone()[0] == "wal"
    other = tmp_path / "elsewhere.db"
    open_kit(kit_dir, f"sqlite:///{other}")
    assert other.is_file()


def test_list_and_show(cli: Cli) -> None:
    result = cli("list", "components", "--json")
    rows = json.loads(result.stdout)
    assert {r["name"]: r["implementations"] for r in rows} == {
        "anchor": ["fixed"], "mass": ["point"], "spring": ["bushing", "linear"]}
    rows = json.loads(cli("list", "implementations", "--component", "spring", "--json").stdout)
    assert [r["name"] for r in rows] == ["bushing", "linear"]
    unknown = cli("list", "implementations", "--component", "sprng")
    assert unknown.exit_code == 2
    assert unknown.stderr.strip() == ("error: --component: no component 'sprng' in the implementations "
                                      "(did you mean 'spring'?)")
    rows = json.loads(cli("list", "implementations", "--where", "name=b*", "--json").stdout)
    assert [r["name"] for r in rows] == ["bushing"]
    shown = cli("show", "component", "spring").stdout
    assert "bushing" in shown and "linear" in shown and "N/mm" in shown and "k_rot" in shown
    assert cli("list", "runs").exit_code == 0
    assert "pair" in cli("show", "model", "tower").stdout


def test_init_makes_an_empty_kit(tmp_path: Path) -> None:
    target = tmp_path / "new"
    assert Cli(tmp_path)("init", str(target)).exit_code == 0
    assert (target / "components").is_dir() and (target / "scenarios").is_dir()
    result = Cli(target)("list", "components", "--json")
    assert result.exit_code == 0 and json.loads(result.stdout) == []
    again = Cli(tmp_path)("init", str(target))
    assert again.exit_code == 2 and "a kit already exists here" in again.stderr


def test_scenarios_are_resolved_only_when_the_kit_changed(kit_dir: Path, monkeypatch) -> None:
    from modelkit.kit import index

    resolved: list[list[str]] = []
    real = index.check_scenarios

    def counting(kit, scenarios):
        resolved.append(list(scenarios))
        return real(kit, scenarios)

    monkeypatch.setattr(index, "check_scenarios", counting)
    open_kit(kit_dir)  # first sync: every scenario
    open_kit(kit_dir)  # nothing changed: none
    sc = kit_dir / "scenarios/sc.yaml"
    sc.write_text(sc.read_text() + "\n")
    open_kit(kit_dir)  # a document changed: every scenario again
    open_kit(kit_dir, scenarios=["sc"])  # a command's own scenario: that one
    assert resolved == [["sc"], [], ["sc"], ["sc"]]


def test_run_is_not_stopped_by_another_broken_scenario(cli: Cli, kit_dir: Path) -> None:
    sc = kit_dir / "scenarios/sc.yaml"
    broken = kit_dir / "scenarios/broken.yaml"
    broken.write_text(sc.read_text().replace('"st.s0": bushing', '"nothing.here": linear', 1))
    assert cli("resolve", "sc").exit_code == 0
    result = cli("db", "check")
    assert result.exit_code == 2 and "scenarios/broken.yaml" in result.stdout + (result.stderr or "")
    assert cli("resolve", "broken").exit_code == 2
