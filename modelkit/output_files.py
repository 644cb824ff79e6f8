"""The files a command will write, checked before it starts: a wrong suffix (`-o scenario.yaml`
would overwrite the scenario, `--csv result.h5` the result), a folder, or a place that cannot be
written would otherwise lose a file or fail after minutes of work."""

from __future__ import annotations

import os
from pathlib import Path

from modelkit.kit.errors import KitError

RESULT = (".h5", ".hdf5")
PLOT = (".png", ".pdf", ".svg")


def checked_output(path: Path | str | None, option: str, suffixes: tuple[str, ...]) -> Path | None:
    """`path` if a command may write it: one of `suffixes`, not a folder, in a folder that exists
    (or can be made) and is writable; else a KitError naming `option`. None (the option not given:
    the command's default name) stays None."""
    if path is None:
        return None
    path = Path(path)
    if path.suffix.lower() not in suffixes:
        raise KitError(f"{option} {path}: the file must end in {' or '.join(suffixes)}")
    if path.is_dir():
        raise KitError(f"{option} {path}: is a folder; give a file name")
    folder = path.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise KitError(f"{option} {path}: {folder} is not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise KitError(f"{option} {path}: cannot write in {folder}")
    return path
