"""Packaging: every package folder is installed, the CLI installs as `modelkit_cli`, not `cli`, and CI
installs and tests exactly as the README's Quickstart says."""

from __future__ import annotations

import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_every_package_folder_is_listed() -> None:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(config["packages"])
    found = {".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "modelkit").rglob("__init__.py")}
    assert found <= listed, f"add to pyproject.toml packages: {sorted(found - listed)}"
    assert config["package-dir"]["modelkit_cli"] == "cli" and "modelkit_cli" in listed
    assert "cli" not in listed


def _quickstart_commands() -> list[str]:
    readme = (ROOT / "README.md").read_text()
    block = readme.split("## Quickstart", 1)[1].split("\n\n")
    lines = [line.strip() for part in block for line in part.splitlines() if line.startswith("    ")]
    return lines[:2]


def test_ci_runs_the_readme_test_command() -> None:
    # .ci/run must install and test exactly as the README's second Quickstart command does, so
    # that a missing install step fails in CI and not for a user.
    commands = _quickstart_commands()
    assert len(commands) == 2 and all(c.startswith("python3 -m venv .venv && ") for c in commands)
    ci_steps = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()
                if line.strip() and not line.startswith(("#", "set ", "cd ", "modelkit campaign"))]
    assert ci_steps == commands[1].split(" && ")
    # ... and the first installs the same way, without the test extra
    assert commands[0].split(" && ")[:4] == [s.replace('".[test]"', ".") for s in ci_steps[:4]]
