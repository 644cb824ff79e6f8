"""Tests of modelkit.kit.units.

Expected values come from the SI definitions, not from pint: BIPM, "The International
System of Units", 9th edition (2019), tables 2, 4 and 8 — hour = 3600 s, degree =
pi/180 rad, prefixes k = 1e3, m = 1e-3, G = 1e9, N = kg m s^-2, Pa = N m^-2, Hz = s^-1,
and T/K = t/degC + 273.15 (section 2.3.1).  The revolution is 2*pi rad.
"""

import math

import pytest

from modelkit.kit.units import (
    UnitError,
    check_unit,
    dimensionality,
    format_quantity,
    from_si,
    quantity,
    si_magnitude,
    to_si,
    ureg,
)

# (literal, declared unit, SI value computed by hand from the definitions above)
CONVERSIONS = [
    ("80 km/h", "km/h", 80 * 1000 / 3600),  # 1 km/h = 1/3.6 m/s
    ("3000 rpm", "rpm", 3000 * 2 * math.pi / 60),  # 1 rpm = 2 pi rad / 60 s
    ("2.1e5 N/mm", "N/mm", 2.1e5 * 1000),  # 1 N/mm = 1000 N/m
    ("210 GPa", "GPa", 210e9),  # 1 GPa = 1e9 Pa
    ("12 deg", "deg", 12 * math.pi / 180),  # 1 deg = pi/180 rad
    ("0.5 mm", "mm", 0.5e-3),
    ("15 kN", "kN", 15e3),
    ("50 Hz", "Hz", 50.0),
    ("0.8 kg*m^2", "kg*m^2", 0.8),
    ("1200 N*m/rad", "N*m/rad", 1200.0),  # rad is dimensionless
    ("3 mm/s", "mm/s", 3e-3),
    ("40 g*mm", "g*mm", 40e-6),  # 1 g*mm = 1e-3 kg * 1e-3 m = 1e-6 kg*m
    ("0.25", "1", 0.25),
    ("7", "", 7.0),
]


@pytest.mark.parametrize(("literal", "unit", "expected"), CONVERSIONS)
def test_literal_with_unit_is_converted_to_si(literal: str, unit: str, expected: float) -> None:
    assert to_si(literal, unit) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize(("literal", "unit", "expected"), CONVERSIONS)
def test_bare_number_is_taken_in_the_declared_unit(
    literal: str, unit: str, expected: float
) -> None:
    number = float(literal.split()[0])
    assert to_si(number, unit) == pytest.approx(expected, rel=1e-12)
    assert to_si(literal.split()[0], unit) == pytest.approx(expected, rel=1e-12)


def test_nm_is_newton_metre_not_pints_textile_count() -> None:
    assert to_si("50 Nm", "N*m") == pytest.approx(50.0, rel=1e-12)
    assert to_si("2 kNm", "Nm") == pytest.approx(2000.0, rel=1e-12)


def test_literal_unit_may_differ_from_declared_unit_of_same_dimension() -> None:
    assert to_si("80 km/h", "m/s") == pytest.approx(80 / 3.6, rel=1e-12)
    assert to_si("22.5 mm", "m") == pytest.approx(0.0225, rel=1e-12)
    assert to_si("1 h", "s") == pytest.approx(3600.0, rel=1e-12)


def test_speed_of_rotation_and_frequency_are_not_mixed() -> None:
    # One revolution per second is 60 rpm = 2 pi rad/s (ISO 80000-3, item 3-17.2); pint, with the
    # radian dimensionless, would read "50 Hz" for an rpm parameter as 50 rad/s = 477 rpm.
    assert to_si("50 rps", "rpm") == pytest.approx(2 * math.pi * 50, rel=1e-12)
    assert to_si("3000 rpm", "rad/s") == pytest.approx(2 * math.pi * 50, rel=1e-12)
    assert to_si("50 rad/s", "rpm") == pytest.approx(50.0, rel=1e-12)
    with pytest.raises(UnitError) as info:
        to_si("50 Hz", "rpm")
    assert str(info.value) == ('"50 Hz" is ambiguous for a speed of rotation (parameter unit \'rpm\'): Hz counts '
                               'cycles, one revolution is 2 pi rad; write "50 rps" (3000 rpm) or the speed in rad/s')
    with pytest.raises(UnitError, match="1/s counts cycles"):
        to_si("314 1/s", "rad/s")
    with pytest.raises(UnitError) as info:
        to_si("300 rpm", "kHz")
    assert str(info.value).endswith('write "5 Hz" for one cycle per revolution')
    # within one side nothing changes: frequencies among themselves, angles among themselves
    assert to_si("2 kHz", "Hz") == pytest.approx(2000.0, rel=1e-12)
    assert to_si("90 deg/s", "rad/s") == pytest.approx(math.pi / 2, rel=1e-12)
    assert to_si(50, "rpm") == pytest.approx(2 * math.pi * 50 / 60, rel=1e-12)  # a bare number is in rpm


def test_integer_and_exponent_strings_are_bare_numbers() -> None:
    assert to_si(80, "km/h") == pytest.approx(22.2222222222, rel=1e-10)
    assert to_si("22", "km/h") == pytest.approx(22 / 3.6, rel=1e-12)
    assert to_si("1e5", "N/mm") == pytest.approx(1e8, rel=1e-12)
    assert to_si("-0.5", "mm") == pytest.approx(-5e-4, rel=1e-12)


def test_dimension_mismatch_is_reported_in_one_sentence() -> None:
    with pytest.raises(UnitError) as info:
        to_si("80 km", "km/h")
    assert str(info.value) == (
        "\"80 km\" has dimension [length] but parameter unit 'km/h' needs [length] / [time]"
    )


def test_unknown_unit_in_literal_is_named() -> None:
    with pytest.raises(UnitError) as info:
        to_si("80 kmh", "km/h")
    assert str(info.value) == "unknown unit 'kmh' in \"80 kmh\""


@pytest.mark.parametrize("unit", ["kmh", "km/hx", "m)", "N/", "2 m", "dB", "octave"])
def test_check_unit_refuses_unknown_unparsable_and_logarithmic_units(unit: str) -> None:
    with pytest.raises(UnitError):
        check_unit(unit)


@pytest.mark.parametrize(
    "unit", ["rpm", "km/h", "N/mm", "GPa", "kN", "deg", "Hz", "kg*m^2", "N*m/rad", "mm/s",
             "g*mm", "1", "", "degC"]
)
def test_check_unit_accepts_the_kit_units(unit: str) -> None:
    check_unit(unit)


def test_unknown_part_of_compound_unit_is_named() -> None:
    with pytest.raises(UnitError, match="unknown unit 'hx' in unit 'km/hx'"):
        check_unit("km/hx")


@pytest.mark.parametrize("value", [True, False, None, [1.0], "abc", "km/h", "1,5 mm"])
def test_values_that_are_not_numbers_are_refused(value: object) -> None:
    with pytest.raises(UnitError):
        to_si(value, "mm")  # type: ignore[arg-type]


@pytest.mark.parametrize("value", [math.nan, math.inf, "1e999 mm"])
def test_non_finite_values_are_refused(value: object) -> None:
    with pytest.raises(UnitError, match="not a finite number"):
        to_si(value, "mm")  # type: ignore[arg-type]


def test_offset_temperatures_are_absolute() -> None:
    # T/K = t/degC + 273.15 (SI Brochure, 2.3.1)
    assert to_si("20 degC", "K") == pytest.approx(293.15, rel=1e-12)
    assert to_si(20, "degC") == pytest.approx(293.15, rel=1e-12)
    assert from_si(293.15, "degC") == pytest.approx(20.0, rel=1e-12)
    assert format_quantity(293.15, "degC") == "20 degC"


def test_from_si_inverts_to_si() -> None:
    for literal, unit, _ in CONVERSIONS:
        number = float(literal.split()[0])
        assert from_si(to_si(literal, unit), unit) == pytest.approx(number, rel=1e-12)


def test_format_quantity_uses_six_significant_digits() -> None:
    assert format_quantity(80 / 3.6, "km/h") == "80 km/h"
    assert format_quantity(2.1e9, "N/mm") == "2.1e+06 N/mm"
    assert format_quantity(2.1e8, "N/mm") == "210000 N/mm"
    assert format_quantity(math.pi * 1e-3, "mm") == "3.14159 mm"
    assert format_quantity(0.5, "1") == "0.5"
    assert format_quantity(0.5, "") == "0.5"


def test_quantity_carries_si_base_units() -> None:
    q = quantity(80 / 3.6, "km/h")
    assert q.units == ureg.parse_units("m/s")
    assert q.magnitude == pytest.approx(22.2222222222, rel=1e-10)
    assert quantity(1.0, "N/mm").units == ureg.parse_units("kg/s^2")
    assert quantity(0.2, "1").dimensionless


def test_si_magnitude_checks_dimension() -> None:
    assert si_magnitude(ureg.Quantity(3.0, "mm"), "m") == pytest.approx(3e-3, rel=1e-12)
    assert si_magnitude(ureg.Quantity(2.0, "kN/mm"), "N/m") == pytest.approx(2e6, rel=1e-12)
    assert si_magnitude(quantity(5.0, "rpm"), "rpm") == 5.0
    with pytest.raises(UnitError, match=r"needs \[time\]"):
        si_magnitude(ureg.Quantity(3.0, "mm"), "s")


def test_dimensionality_is_readable() -> None:
    assert dimensionality("km/h") == "[length] / [time]"
    assert dimensionality("mm") == "[length]"
    assert dimensionality("") == "dimensionless"
    assert dimensionality("deg") == "dimensionless"
