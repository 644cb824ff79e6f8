"""The kit's YAML reader: libyaml's parser and PyYAML's pure-Python one give the same data and the
same line of every node for every file of the bundled kit, and a refused file gets the pure-Python
parser's message (which names the offending character)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from modelkit.kit import yaml_source
from modelkit.kit.errors import KitError

ROOT = Path(__file__).resolve().parents[1]
KIT_FILES = sorted(p for folder in ("components", "models", "loadcases", "scenarios", "campaigns")
                   for p in (ROOT / folder).rglob("*.yaml"))


@pytest.mark.skipif(not yaml.__with_libyaml__, reason="PyYAML built without libyaml")
def test_libyaml_and_pure_python_agree_on_the_bundled_kit(monkeypatch: pytest.MonkeyPatch) -> None:
    assert len(KIT_FILES) > 100
    fast = [yaml_source.load_yaml_text(p.read_text(), p) for p in KIT_FILES]
    monkeypatch.setattr(yaml_source, "_LOADERS", (yaml.SafeLoader,))
    for path, (data, smap) in zip(KIT_FILES, fast):
        pure_data, pure_map = yaml_source.load_yaml_text(path.read_text(), path)
        assert data == pure_data, path
        assert smap.lines == pure_map.lines, path


def test_a_tab_is_named_with_its_line(tmp_path: Path) -> None:
    # libyaml says only "found character that cannot start any token"; the reader re-parses a
    # refused file with the pure-Python parser for its message.
    with pytest.raises(KitError) as err:
        yaml_source.load_yaml_text("kind: model\nparts:\n\tm: {component: mass}\n", tmp_path / "m.yaml")
    assert err.value.where.line == 3
    assert "'\\t' that cannot start any token" in str(err.value)
