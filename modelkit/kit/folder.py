"""The kit folder: where each kind of document lives, and loading it into a `Kit`."""

from __future__ import annotations

import hashlib
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Generic, TypeVar

from modelkit.kit.documents import (
    CampaignDoc,
    ComponentDoc,
    Document,
    ImplementationDoc,
    LoadcaseDoc,
    ModelDoc,
    ScenarioDoc,
    parse_document,
)
from modelkit.kit.errors import KitError, Where
from modelkit.kit.yaml_source import SourceMap, load_yaml_text

D = TypeVar("D", bound=Document)

FOLDERS = {"model": "models", "loadcase": "loadcases", "scenario": "scenarios", "campaign": "campaigns"}


@dataclass
class Entry(Generic[D]):
    """One parsed document with its file and line map."""

    name: str
    path: Path
    doc: D
    source: SourceMap

    def where(self, *loc: str | int) -> Where:
        return self.source.where(*loc)


@dataclass
class ComponentEntry(Entry[ComponentDoc]):
    implementations: dict[str, Entry[ImplementationDoc]] = field(default_factory=dict)


@dataclass
class Kit:
    """All documents of a kit folder, by kind and name."""

    root: Path
    components: dict[str, ComponentEntry] = field(default_factory=dict)
    models: dict[str, Entry[ModelDoc]] = field(default_factory=dict)
    loadcases: dict[str, Entry[LoadcaseDoc]] = field(default_factory=dict)
    scenarios: dict[str, Entry[ScenarioDoc]] = field(default_factory=dict)
    campaigns: dict[str, Entry[CampaignDoc]] = field(default_factory=dict)

    def entries(self) -> Iterator[Entry]:
        for component in self.components.values():
            yield component
            yield from component.implementations.values()
        for table in (self.models, self.loadcases, self.scenarios, self.campaigns):
            yield from table.values()


@dataclass(frozen=True)
class DocumentFile:
    """A document file found in the kit folder: its kind, its name and where it lives."""

    kind: str
    name: str
    path: Path
    component: str | None = None


def find_kit_root(start: Path) -> Path:
    """The nearest folder at or above `start` that has a `components/` folder."""
    start = start.resolve()
    for folder in [start, *start.parents]:
        if (folder / "components").is_dir():
            return folder
    raise KitError(
        f"no kit found at or above {start} (a kit is a folder with components/; "
        "use --kit DIR or `modelkit init DIR`)"
    )


def _visible(path: Path) -> bool:
    return not path.name.startswith(("_", "."))


def document_files(root: Path) -> tuple[list[DocumentFile], list[KitError]]:
    """Every document of the kit by its place in the layout, plus layout mistakes."""
    files: list[DocumentFile] = []
    problems: list[KitError] = []
    components = root / "components"
    for folder in sorted(p for p in components.iterdir() if p.is_dir() and _visible(p)):
        spec = folder / "component.yaml"
        if not spec.is_file():
            problems.append(KitError(f"component folder '{folder.name}' has no component.yaml", Where(folder)))
            continue
        files.append(DocumentFile("component", folder.name, spec))
        for impl in sorted(p for p in folder.iterdir() if p.is_dir() and _visible(p)):
            doc = impl / "implementation.yaml"
            if not doc.is_file():
                problems.append(
                    KitError(f"implementation folder '{impl.name}' has no implementation.yaml", Where(impl))
                )
                continue
            files.append(DocumentFile("implementation", impl.name, doc, component=folder.name))
    for kind, folder_name in FOLDERS.items():
        folder = root / folder_name
        if folder.is_dir():
            for path in sorted(folder.glob("*.yaml")):
                if _visible(path) and path.is_file():  # a folder named x.yaml is not a document
                    files.append(DocumentFile(kind, path.stem, path))
    return files, problems


def file_sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def parse_file(file: DocumentFile, text: str) -> Entry:
    """Parse one document file's text into an Entry (KitError with file and line on mistakes)."""
    data, source = load_yaml_text(text, file.path)
    doc = parse_document(data, source, file.kind, file.name)
    if file.kind == "component":
        return ComponentEntry(file.name, file.path, doc, source)  # type: ignore[arg-type]
    return Entry(file.name, file.path, doc, source)


def add_entry(kit: Kit, file: DocumentFile, entry: Entry) -> None:
    """Put a parsed document into its place in the kit (components before their implementations)."""
    if file.kind == "component":
        kit.components[file.name] = entry  # type: ignore[assignment]
    elif file.kind == "implementation":
        assert file.component is not None
        kit.components[file.component].implementations[file.name] = entry
    else:
        getattr(kit, FOLDERS[file.kind])[file.name] = entry


def read_kit(root: Path) -> tuple[Kit, list[KitError]]:
    """Read and parse every document of the kit from disk, collecting all problems."""
    files, problems = document_files(root)
    kit = Kit(root)
    for file in files:
        if file.kind == "implementation" and file.component not in kit.components:
            continue
        try:
            add_entry(kit, file, parse_file(file, file.path.read_text(encoding="utf-8")))
        except KitError as exc:
            problems.append(exc)
    return kit, problems


def kit_relative(root: Path, path: Path) -> str:
    """`path` relative to the kit root, with forward slashes (as recorded in the index)."""
    return path.resolve().relative_to(root.resolve()).as_posix()


def data_file(entry: Entry, reference: str, root: Path, *loc: str | int) -> Path:
    """Resolve a data-file reference written in `entry`: relative to the document, inside the kit."""
    path = (entry.path.parent / reference).resolve()
    try:
        path.relative_to(root.resolve())
    except ValueError:
        raise KitError(f"data file '{reference}' lies outside the kit folder {root}", entry.where(*loc)) from None
    return path
