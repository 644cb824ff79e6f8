"""Questions asked of the index: what the kit holds, as plain rows for tables and JSON."""

from __future__ import annotations

import fnmatch
from typing import Any

from sqlalchemy import Integer, select
from sqlalchemy.engine import Engine
from sqlalchemy.orm import Session

from modelkit.kit.errors import KitError, did_you_mean
from modelkit.kit.index import (
    CampaignRow,
    ComponentRow,
    ImplementationRow,
    InterfaceRow,
    LoadcaseRow,
    ModelInstanceRow,
    ModelRow,
    RunRow,
    ScenarioRow,
)

Row = dict[str, Any]

LISTS = {
    "components": ComponentRow,
    "implementations": ImplementationRow,
    "models": ModelRow,
    "loadcases": LoadcaseRow,
    "scenarios": ScenarioRow,
    "campaigns": CampaignRow,
    "runs": RunRow,
}


def _as_row(obj: Any) -> Row:
    """The row's columns, without integer surrogate keys (a run's id, its scenario hash, stays)."""
    return {c.key: getattr(obj, c.key) for c in obj.__table__.columns
            if not (c.key == "id" and isinstance(c.type, Integer))}


def parse_where(clauses: list[str]) -> list[tuple[str, str]]:
    """`--where field=pattern` clauses (fnmatch patterns on the field's text)."""
    result = []
    for clause in clauses:
        key, sep, pattern = clause.partition("=")
        if not sep or not key:
            raise KitError(f"--where '{clause}' must have the form FIELD=PATTERN")
        result.append((key.strip(), pattern.strip()))
    return result


def list_rows(engine: Engine, what: str, component: str | None = None,
              where: list[tuple[str, str]] = ()) -> list[Row]:
    """Rows of one list (`components`, `implementations`, ... `runs`), filtered."""
    if what not in LISTS:
        raise KitError(f"cannot list '{what}'" + did_you_mean(what, LISTS))
    table = LISTS[what]
    with Session(engine) as session:
        rows = [_as_row(r) for r in session.scalars(select(table))]
        if what == "components":
            impls: dict[str, list[str]] = {}
            for impl in session.scalars(select(ImplementationRow).order_by(ImplementationRow.name)):
                impls.setdefault(impl.component, []).append(impl.name)
            for row in rows:
                row["implementations"] = impls.get(row["name"], [])
    if component is not None:
        key = "name" if what == "components" else "component"
        if rows and key not in rows[0]:
            raise KitError(f"--component does not apply to '{what}'")
        known = sorted({r[key] for r in rows})
        if component not in known:
            raise KitError(f"--component: no component '{component}' in the {what}" + did_you_mean(component, known))
        rows = [r for r in rows if r[key] == component]
    for key, pattern in where:
        if rows and key not in rows[0]:
            raise KitError(f"--where: '{what}' have no field '{key}'" + did_you_mean(key, rows[0]))
        rows = [r for r in rows if fnmatch.fnmatchcase(_text(r[key]), pattern)]
    order = "started" if what == "runs" else "name"
    return sorted(rows, key=lambda r: (_text(r.get("component")), _text(r.get(order))))


def _text(value: Any) -> str:
    if isinstance(value, list):
        return ",".join(value)
    return "" if value is None else str(value)


def component_details(engine: Engine, name: str) -> Row:
    """A component's interface (ports, markers, parameters) and its implementations."""
    with Session(engine) as session:
        comp = session.get(ComponentRow, name)
        if comp is None:
            names = list(session.scalars(select(ComponentRow.name)))
            raise KitError(f"unknown component '{name}'" + did_you_mean(name, names))
        items = list(session.scalars(select(InterfaceRow).where(InterfaceRow.component == name)
                                     .order_by(InterfaceRow.id)))
        impls = list(session.scalars(select(ImplementationRow).where(ImplementationRow.component == name)
                                     .order_by(ImplementationRow.name)))
        details = _as_row(comp)
        details["implementations"] = [_as_row(i) for i in impls]
        for kind in ("port", "marker"):
            details[kind + "s"] = [_as_row(i) for i in items if i.item == kind]
        details["parameters"] = [_as_row(i) for i in items if i.item == "parameter" and i.implementation is None]
        details["local_parameters"] = [_as_row(i) for i in items if i.item == "parameter" and i.implementation]
    return details


def model_instances(engine: Engine) -> dict[str, list[Row]]:
    """Instances of every model, by model name (for instance trees)."""
    with Session(engine) as session:
        tree: dict[str, list[Row]] = {}
        for inst in session.scalars(select(ModelInstanceRow).order_by(ModelInstanceRow.id)):
            tree.setdefault(inst.model, []).append(_as_row(inst))
    return tree
