"""Physical quantities for kit parameters, backed by one pint registry.

Kit parameters are stored as plain floats in SI base units (m, kg, s, A, K, mol, cd).
Radians count as dimensionless, so angles are stored in rad and speeds of rotation
in rad/s: ``to_si("3000 rpm", "rpm") == 314.159...``. For that reason a literal in hertz or
1/s is refused for a speed of rotation, and one in rpm or rad/s for a frequency: pint would
take 1 Hz as 1 rad/s, where the engineer means one revolution per second, 2 pi rad/s (the
SI Brochure, 9th ed., 2.3.1: the hertz only for periodic phenomena, rad/s for angular
velocity; ISO 80000-3 item 3-17.2 counts a rotational frequency in revolutions per second).

Offset units (degC, degF) denote absolute temperatures: ``to_si("20 degC", "K")`` is
293.15.  Inside compound units pint reads them as differences ("degC/s" == "K/s").
Logarithmic units (dB, octave, decade) are refused.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import lru_cache
from numbers import Real

import pint

ureg = pint.UnitRegistry()
"""The one registry of the package; every Quantity handled by modelkit comes from it."""
# Drive engineers write torque as "Nm"; pint's default reads "Nm" as the textile yarn
# count number_meter (km/kg), which would silently scale such values by 1000.
ureg.define("newton_meter = newton * meter = Nm")

# A leading decimal number, as written in YAML literals such as "2.1e5 N/mm".
_NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")
_TEMPERATURE = ureg.parse_units("K").dimensionality
_FREQUENCY = ureg.parse_units("Hz").dimensionality


class UnitError(ValueError):
    """A unit that cannot be parsed, or a value whose dimension does not fit its unit."""


@dataclass(frozen=True)
class _Unit:
    """A parsed unit with what is needed to convert magnitudes to and from SI."""

    unit: pint.Unit
    base: pint.Unit  # SI base units of the same dimension
    dimensionality: pint.util.UnitsContainer
    factor: float | None  # SI magnitude of one `unit`; None for offset units (degC)
    angle: float  # power of the radian in the unit (rpm, rad/s: 1; Hz, 1/s: 0; N*m/rad: -1)

    def to_si(self, magnitude: float) -> float:
        if self.factor is None:
            return float(ureg.Quantity(magnitude, self.unit).m_as(self.base))
        return magnitude * self.factor

    def from_si(self, value_si: float) -> float:
        if self.factor is None:
            return float(ureg.Quantity(value_si, self.base).m_as(self.unit))
        return value_si / self.factor


@lru_cache(maxsize=None)
def _parse(unit: str) -> _Unit:
    parsed = ureg.parse_units(unit)
    one_si = ureg.Quantity(1.0, parsed).to_base_units()
    zero_si = ureg.Quantity(0.0, parsed).to_base_units().magnitude
    factor: float | None = float(one_si.magnitude)
    if zero_si != 0:
        if parsed.dimensionality != _TEMPERATURE:
            raise UnitError(
                f"logarithmic unit {unit!r} is not supported; give the ratio with unit '1'"
            )
        factor = None
    angle = dict(ureg.Quantity(1.0, parsed).to_root_units().unit_items()).get("radian", 0)
    return _Unit(parsed, one_si.units, parsed.dimensionality, factor, angle)


def _cycles_or_radians(value: str, magnitude: float, source: _Unit, unit: str, literal_unit: str) -> str:
    """The message for a frequency given where a speed of rotation is meant, or the reverse."""
    if source.angle:
        revolutions = source.to_si(magnitude) / (2.0 * math.pi)
        return (f'"{value}" is a speed of rotation, parameter unit {unit!r} a frequency: write '
                f'"{revolutions:.6g} Hz" for one cycle per revolution')
    return (f'"{value}" is ambiguous for a speed of rotation (parameter unit {unit!r}): {literal_unit} '
            f'counts cycles, one revolution is 2 pi rad; write "{magnitude:.6g} rps" '
            f'({60.0 * magnitude:.6g} rpm) or the speed in rad/s')


def _lookup(unit: str, literal: str | None = None) -> _Unit:
    """Parse `unit` (cached); `literal` is the YAML value it came from, for messages."""
    if not isinstance(unit, str):
        raise UnitError(f"unit must be a string, got {unit!r}")
    where = f' in "{literal}"' if literal is not None else ""
    try:
        return _parse(unit.strip())
    except UnitError as exc:
        raise UnitError(f"{exc}{where}") from None
    except pint.UndefinedUnitError as exc:
        names = ", ".join(repr(name) for name in exc.unit_names)
        if not where and names != repr(unit.strip()):
            where = f" in unit {unit!r}"
        raise UnitError(f"unknown unit {names}{where}") from None
    except Exception as exc:  # pint's parser raises TokenError, AssertionError, TypeError, ...
        raise UnitError(f"cannot parse unit {unit!r}{where}") from exc


def split_literal(text: str) -> tuple[float, str]:
    """Split a YAML literal such as "80 km/h" into its number and its unit text."""
    stripped = text.strip()
    match = _NUMBER.match(stripped)
    if match is None:
        raise UnitError(f'"{text}" is not a number with an optional unit, e.g. "80 km/h"')
    return float(match.group()), stripped[match.end() :].strip()


def check_unit(unit: str) -> None:
    """Raise UnitError unless `unit` is a known, parsable unit ("" or "1": dimensionless)."""
    _lookup(unit)


def dimensionality(unit: str) -> str:
    """Readable dimension of `unit`, e.g. "[length] / [time]" for 'km/h'."""
    return str(_lookup(unit).dimensionality)


def to_si(value: str | float | int, unit: str) -> float:
    """Magnitude in SI base units of a YAML literal for a parameter declared in `unit`.

    A bare number (80, 1e5 or the string "1e5") is taken in `unit`; a string with a
    unit ("80 km/h", "210 GPa") is converted from its own unit, whose dimension must
    equal that of `unit`.  ``to_si(80, "km/h") == to_si("80 km/h", "m/s") == 22.22...``
    """
    target = _lookup(unit)
    if isinstance(value, str):
        magnitude, literal_unit = split_literal(value)
        source = _lookup(literal_unit, value) if literal_unit else target
        if source.dimensionality != target.dimensionality:
            raise UnitError(
                f'"{value}" has dimension {source.dimensionality} '
                f"but parameter unit {unit!r} needs {target.dimensionality}"
            )
        if source.dimensionality == _FREQUENCY and source.angle != target.angle:
            raise UnitError(_cycles_or_radians(value, magnitude, source, unit, literal_unit))
    elif isinstance(value, Real) and not isinstance(value, bool):
        magnitude, source = float(value), target
    else:
        raise UnitError(f"value {value!r} for unit {unit!r} is neither a number nor a string")
    if not math.isfinite(magnitude):
        raise UnitError(f"value {value!r} for unit {unit!r} is not a finite number")
    return source.to_si(magnitude)


def option_to_si(option: str, text: str, unit: str) -> float:
    """A command-line quantity (`--t-end 0.5 s`) in SI; a KitError naming the option otherwise."""
    from modelkit.kit.errors import KitError

    try:
        return to_si(text, unit)
    except ValueError as exc:
        raise KitError(f"{option}: {exc}") from None


def from_si(value_si: float, unit: str) -> float:
    """Magnitude in `unit` of a value given in SI base units (inverse of `to_si`)."""
    return _lookup(unit).from_si(value_si)


def format_quantity(value_si: float, unit: str) -> str:
    """Display a value given in SI base units in `unit`, e.g. "80 km/h" (6 significant digits)."""
    number = f"{from_si(value_si, unit):.6g}"
    unit_text = unit.strip()
    return number if unit_text in ("", "1") else f"{number} {unit_text}"


def quantity(value_si: float, unit: str) -> pint.Quantity:
    """Quantity of a value given in SI base units, carrying the SI base units of `unit`.

    ``quantity(22.2, "km/h")`` is ``22.2 m/s``; angles keep the unit rad.
    """
    return ureg.Quantity(float(value_si), _lookup(unit).base)


def si_magnitude(q: pint.Quantity, unit: str) -> float:
    """Magnitude of `q` in SI base units, after checking that it has the dimension of `unit`."""
    target = _lookup(unit)
    if q.dimensionality != target.dimensionality:
        raise UnitError(
            f"value {q:~} has dimension {q.dimensionality} "
            f"but parameter unit {unit!r} needs {target.dimensionality}"
        )
    if q.units == target.base:
        return float(q.magnitude)
    return float(q.m_as(target.base))
