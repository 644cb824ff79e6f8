"""Tables (characteristic curves, time series, lists of orders) from CSV files in the kit.

A CSV file has optional `#` comments, an optional header row whose names may carry units in
brackets (`deflection [mm], force [kN]`), then rows of numbers, as many as the property has
columns (two for curves and time series). Without units in the header the columns are in the
units the property declares.
"""

from __future__ import annotations

import re
from pathlib import Path

from modelkit.kit.errors import KitError, Where
from modelkit.kit.units import UnitError, check_unit, to_si

_UNIT_IN_HEADER = re.compile(r"\[([^\]]+)\]")


def read_table(path: Path, units: tuple[str, ...]) -> list[tuple[float, ...]]:
    """Rows of a CSV with one column per unit, converted to SI; mistakes name the file and line."""
    return read_table_lines(path, units)[0]


def read_table_lines(path: Path, units: tuple[str, ...]) -> tuple[list[tuple[float, ...]], list[int]]:
    """read_table's rows and the 1-based line of each row in the file."""
    rows: list[tuple[float, ...]] = []
    lines: list[int] = []
    columns = len(units)
    column_units = list(units)
    header_seen = False
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        cells = [c.strip() for c in text.split(",")]
        where = Where(path, number)
        if len(cells) != columns:
            raise KitError(f"a table row needs {columns} columns ({', '.join(units)}), found {len(cells)}", where)
        try:
            numbers = [float(c) for c in cells]
        except ValueError:
            if rows or header_seen:
                raise KitError(f"not a number in row {cells}", where) from None
            header_seen = True
            for i, cell in enumerate(cells):
                found = _UNIT_IN_HEADER.search(cell)
                if found:
                    try:
                        check_unit(found.group(1))
                        to_si(f"1 {found.group(1)}", units[i])  # same dimension as the declared unit
                    except UnitError as exc:
                        raise KitError(f"column {i + 1}: {exc}", where) from None
                    column_units[i] = found.group(1)
            continue
        rows.append(tuple(to_si(v, u) for v, u in zip(numbers, column_units)))
        lines.append(number)
    return rows, lines


def check_increasing(rows: list[tuple[float, ...]], what: str, where: Where, min_rows: int = 2) -> None:
    if len(rows) < min_rows:
        raise KitError(f"{what} needs at least {min_rows} row{'s' if min_rows > 1 else ''}", where)
    for x0, x1 in zip((r[0] for r in rows), (r[0] for r in rows[1:])):
        if x1 <= x0:
            raise KitError(f"{what}: the first column must increase strictly ({x0:g} then {x1:g} in SI units)", where)
