"""Reading YAML documents with `yaml.safe_load` semantics while keeping the line of every node."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from modelkit.kit.errors import KitError, Where

Loc = tuple[str | int, ...]

# libyaml's parser (PyYAML's wheels carry it) composes the same nodes with the same marks about
# ten times faster than the pure-Python one (the fresh kit index parses every file of the kit);
# a file it refuses is parsed again by the pure-Python one, whose messages name more (the tab, the
# alias).
_LOADERS = (yaml.CSafeLoader, yaml.SafeLoader) if yaml.__with_libyaml__ else (yaml.SafeLoader,)


@dataclass
class SourceMap:
    """Lines of the keys and items of one YAML document, addressed by their path in the data."""

    file: Path
    lines: dict[Loc, int] = field(default_factory=dict)

    def line(self, loc: Loc) -> int:
        """Line of the deepest known node on `loc` (a key's line for mappings, an item's for lists)."""
        loc = tuple(str(p) if not isinstance(p, int) else p for p in loc)
        while loc:
            if loc in self.lines:
                return self.lines[loc]
            loc = loc[:-1]
        return self.lines.get((), 1)

    def where(self, *loc: str | int) -> Where:
        return Where(self.file, self.line(tuple(loc)))


def _collect_lines(node: yaml.Node, loc: Loc, lines: dict[Loc, int], file: Path) -> None:
    if isinstance(node, yaml.MappingNode):
        seen: set[str] = set()
        for key_node, value_node in node.value:
            key = str(key_node.value)
            if key in seen:
                raise KitError(f"duplicate key '{key}'", Where(file, key_node.start_mark.line + 1))
            seen.add(key)
            lines[loc + (key,)] = key_node.start_mark.line + 1
            _collect_lines(value_node, loc + (key,), lines, file)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            lines[loc + (i,)] = item.start_mark.line + 1
            _collect_lines(item, loc + (i,), lines, file)


def load_yaml_text(text: str, file: Path) -> tuple[dict[str, Any], SourceMap]:
    """Parse one YAML document (safe subset only) and return its data and its line map.

    Raises KitError with the file and line for syntax errors, duplicate keys, and a top level
    that is not a mapping.
    """
    for loader_class in _LOADERS:
        loader = loader_class(text)
        try:
            node = loader.get_single_node()
            if node is None:
                raise KitError("the file is empty", Where(file, 1))
            smap = SourceMap(file, {(): node.start_mark.line + 1})
            _collect_lines(node, (), smap.lines, file)
            data = loader.construct_document(node)
            break
        except yaml.YAMLError as exc:
            if loader_class is not _LOADERS[-1]:
                continue
            if isinstance(exc, yaml.MarkedYAMLError):
                mark = exc.problem_mark or exc.context_mark
                line = mark.line + 1 if mark is not None else 0
                problem = exc.problem or exc.context or "invalid YAML"
                raise KitError(f"YAML syntax error: {problem}", Where(file, line)) from None
            raise KitError(f"YAML error: {exc}", Where(file, 0)) from None
        finally:
            loader.dispose()
    if not isinstance(data, dict):
        raise KitError(
            f"the top level must be a mapping of keys (kind: ..., ...), not a {type(data).__name__}",
            Where(file, 1),
        )
    return data, smap


def load_yaml_file(path: Path) -> tuple[dict[str, Any], SourceMap]:
    """Read and parse a YAML file; a missing or unreadable file is a KitError."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise KitError("file not found", Where(path, 0)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise KitError(f"cannot read the file: {exc}", Where(path, 0)) from None
    return load_yaml_text(text, path)
