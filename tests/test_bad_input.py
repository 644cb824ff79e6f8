"""Every kind of user mistake: one line naming file and line, exit code 2, the index untouched.

Each case edits one file of the base kit (tests/conftest.py); the expected line is the line of
the edited text, found in the edited file, so the test checks the reported place, not a number
copied from the output.
"""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from conftest import BASE_KIT, Cli, write_kit

RESOLVE = ("resolve", "scenarios/sc.yaml")
SPRING_IMPL = "components/spring/linear/implementation.yaml"
SPRING_ELEMENT = "type: spring_damper\n    from: port.a\n    to: port.b\n    parameters: {stiffness: =k, damping: =c}"
BALLS = "balls: 9, ball_diameter: 10 mm, pitch_diameter: 50 mm"
AIR_BAG = "effective_area: 0.12 m^2, bag_volume: 40 l, reservoir_volume: 60 l, static_load: 60 kN, pipe_diameter: 0"


def _family(family: str, parameters: str) -> str:
    """The base kit's spring element turned into an element of `family` (the kit has no such element),
    one property a line (`parameters` is "name: value, ..."), so that the reported line names the property."""
    lines = "".join(f"\n      {p}" for p in parameters.split(", "))
    return f"type: {family}\n    from: port.a\n    to: port.b\n    parameters:{lines}"


# (id, file, old text, new text, line marker in the new file, message fragment, command)
CASES = [
    ("yaml-syntax", "models/pair.yaml", "s: {component: spring}", "s: {component: spring", "connections:",
     "YAML syntax error", RESOLVE),
    ("duplicate-key", "models/pair.yaml", "  s: {component: spring}", "  s: {component: spring}\n  s: {component: mass}",
     "s: {component: mass}", "duplicate key 's'", RESOLVE),
    ("unknown-field", "models/pair.yaml", "m2: {component: mass, position:", "m2: {component: mass, positon:",
     "positon", "unknown field 'positon' (did you mean 'position'?)", RESOLVE),
    ("wrong-type", "scenarios/sc.yaml", "solver: {t_end: 1 s}", "solver: {t_end: 1 s, rho_inf: high}",
     "rho_inf", "'solver.rho_inf'", RESOLVE),
    ("wrong-kind", "models/pair.yaml", "kind: model", "kind: modle", "kind:", "must have 'kind: model'", RESOLVE),
    ("unknown-component", "models/pair.yaml", "m1: {component: mass}", "m1: {component: mas}", "mas}",
     "unknown component 'mas' (did you mean 'mass'?)", RESOLVE),
    ("unknown-implementation", "scenarios/sc.yaml", '"st.s0": bushing', '"st.s0": bushin', "bushin",
     "unknown implementation 'bushin' of component 'spring' (instance 'st.s0') (did you mean 'bushing'?)", RESOLVE),
    ("unknown-implementation-cli", None, None, None, None,
     "command line: unknown implementation 'ball' of component 'spring'", (*RESOLVE, "--impl", "*.s=ball")),
    ("unknown-model", "models/tower.yaml", "st: {model: stack,", "st: {model: stak,", "stak",
     "unknown model 'stak' (did you mean 'stack'?)", RESOLVE),
    ("unknown-marker", "models/pair.yaml", "s.b: m2.centre", "s.b: m2.centr", "centr",
     "component 'mass' (instance 'm2') has no marker 'centr' (did you mean 'centre'?)", RESOLVE),
    ("unknown-marker-in-loadcase", "loadcases/lc.yaml", "marker: st.pair.top", "marker: st.pair.tip", "st.pair.tip",
     "model 'pair' (instance 'st.pair') exports no marker 'tip' (did you mean 'top'?)", RESOLVE),
    ("port-unconnected", "models/pair.yaml", "  s.b: m2.centre\n", "", "s: {component: spring}",
     "port 'b' of instance 's' is not connected", RESOLVE),
    ("unknown-port", "models/pair.yaml", "s.b: m2.centre", "s.b: m2.centre\n  s.c: m2.top", "s.c:",
     "instance 's' has no port 'c'", RESOLVE),
    ("dimension-mismatch", "loadcases/lc.yaml", "default: 100 N}", "default: 100 km}", "100 km",
     "has dimension [length]", RESOLVE),
    ("unknown-unit", "components/spring/component.yaml", "unit: N/mm,", "unit: N/mmm,", "N/mmm",
     "unknown unit", RESOLVE),
    ("out-of-bounds", "scenarios/sc.yaml", 'overrides:\n  "left.m2.layer": 6 N',
     'overrides:\n  "left.m2.layer": 6 N\n  "st.p.m": 0.01 kg', "0.01 kg",
     "parameter 'st.p.m' = 0.01 kg is below its minimum 0.1 kg", RESOLVE),
    ("out-of-bounds-cli", None, None, None, None,
     "command line: parameter 'st.pair.s.k' = -5 N/mm is below its minimum 0 N/mm", (*RESOLVE, "--set", "st.pair.s.k=-5")),
    ("expression-refused", "scenarios/sc.yaml", '"left.m2.layer": 6 N', "\"left.m2.layer\": \"=__import__('os')\"",
     "__import__", "__import__", RESOLVE),
    ("expression-unknown-name", "components/mass/point/implementation.yaml", "=size / 2", "=siz / 2", "=siz",
     "unknown name 'siz'", RESOLVE),
    ("expression-dimension", "components/mass/point/implementation.yaml", "=size / 2", "=size + m", "=size + m",
     "cannot add", RESOLVE),
    ("parameter-cycle", "scenarios/sc.yaml", '"left.m2.layer": 6 N',
     '"left.m2.layer": 6 N\n  "st.pair.s.k": "=2 * k"', "st.pair.s.k",
     "parameters depend on each other in a cycle: st.pair.s.k -> st.pair.s.k", RESOLVE),
    ("data-file-missing", "loadcases/lc.yaml", "excitations:",
     "excitations:\n  profile:\n    type: prescribed_rotation\n    marker: st.p.centre\n"
     "    parameters: {profile: _data/missing.csv, axis: [0, 0, 1]}", "missing.csv",
     "data file '_data/missing.csv' not found", RESOLVE),
    ("rotation-speed-in-hertz", "loadcases/lc.yaml", "excitations:",
     "excitations:\n  spin:\n    type: prescribed_rotation\n    marker: st.p.centre\n"
     "    parameters: {speed: 50 Hz, axis: [0, 0, 1]}", "50 Hz",
     "\"50 Hz\" is ambiguous for a speed of rotation (parameter unit 'rad/s')", RESOLVE),
    ("data-file-outside", "loadcases/lc.yaml", "excitations:",
     "excitations:\n  profile:\n    type: prescribed_rotation\n    marker: st.p.centre\n"
     "    parameters: {profile: ../../outside.csv, axis: [0, 0, 1]}", "outside.csv",
     "lies outside the kit folder", RESOLVE),
    ("operating-two-kinds", "loadcases/lc.yaml", "excitations:",
     "operating:\n  spin: {speed_of: st.pair.top, velocity_of: st.pair.top}\nexcitations:", "spin:",
     "operating channel 'spin' needs exactly one of speed_of, velocity_of, value_of, order_of (has speed_of, velocity_of)",
     RESOLVE),
    ("operating-order-of-unknown", "loadcases/lc.yaml", "excitations:",
     "operating:\n  spin: {speed_of: st.pair.top}\n  mesh: {order_of: spn, order: 25}\nexcitations:", "order_of: spn",
     "order_of 'spn' must name a speed_of or value_of channel of this loadcase (did you mean 'spin'?)", RESOLVE),
    ("operating-value-of-unknown-element", "loadcases/lc.yaml", "excitations:",
     "operating:\n  f1: {value_of: st.pair.s.sprng, value: electrical_frequency}\nexcitations:", "value_of: st.pair",
     "operating channel 'f1': no force element 'st.pair.s.sprng' (did you mean 'st.pair.s.spring'?)", RESOLVE),
    ("operating-value-of-unknown-value", "loadcases/lc.yaml", "excitations:",
     "operating:\n  f1: {value_of: st.pair.s.spring, value: electrical_frequency}\nexcitations:", "f1:",
     "element 'st.pair.s.spring' (spring_damper) has no value 'electrical_frequency'", RESOLVE),
    ("operating-unit-dimension", "loadcases/lc.yaml", "excitations:",
     "operating:\n  spin: {speed_of: st.pair.top, display_unit: km/h}\nexcitations:", "km/h",
     "has dimension", RESOLVE),
    ("operating-unknown-marker", "loadcases/lc.yaml", "excitations:",
     "operating:\n  spin: {speed_of: st.pair.tip}\nexcitations:", "st.pair.tip",
     "exports no marker 'tip'", RESOLVE),
    ("nesting-cycle", "models/pair.yaml", "  s: {component: spring}", "  s: {component: spring}\n  loop: {model: tower}",
     "loop:", "models are nested in a cycle: pair -> tower -> stack -> pair", RESOLVE),
    ("swap-glob-matches-nothing", "scenarios/sc.yaml", '"st.s0": bushing', '"*.bearing_*": bushing', "bearing",
     "swap '*.bearing_*' matches no component instance", RESOLVE),
    ("override-glob-matches-nothing", None, None, None, None,
     "command line: override '*.preload' matches no parameter", (*RESOLVE, "--set", "*.preload=3 kN")),
    ("interface-missing-marker", "components/mass/point/implementation.yaml", "  top: {body: body", "  tip: {body: body",
     "markers:", "implementation 'point' of component 'mass' does not provide marker 'top'", RESOLVE),
    ("interface-undeclared-parameter", "components/spring/linear/implementation.yaml", "kind: implementation",
     "kind: implementation\nparameters:\n  stiffnes: 3 N/mm", "stiffnes",
     "sets parameter 'stiffnes' that the component does not declare", RESOLVE),
    ("interface-unused-port", "components/spring/linear/implementation.yaml", "to: port.b", "to: port.a", "elements:",
     "never uses port 'b'", RESOLVE),
    ("unknown-family-property", "components/spring/linear/implementation.yaml", "damping: =c", "dampng: =c", "dampng",
     "'spring_damper' has no property 'dampng' (did you mean 'damping'?)", RESOLVE),
    # family property bounds (modelkit/mbs/families.py): open and closed bounds, whole numbers, and the
    # order of two properties, reported at the given one
    ("property-whole-number", SPRING_IMPL, SPRING_ELEMENT,
     _family("ball_bearing", BALLS.replace("balls: 9", "balls: 8.5")), "balls: 8.5",
     "property 'balls' = 8.5 must be a whole number", RESOLVE),
    ("property-open-lower-bound", SPRING_IMPL, SPRING_ELEMENT,
     _family("ball_bearing", BALLS + ", inner_conformity: 0.5"), "inner_conformity",
     "property 'inner_conformity' = 0.5 must be greater than 0.5", RESOLVE),
    ("property-upper-bound", SPRING_IMPL, SPRING_ELEMENT,
     _family("air_spring", AIR_BAG + ", polytropic_exponent: 1.67"), "polytropic_exponent",
     "property 'polytropic_exponent' = 1.67 must be at most 1.4", RESOLVE),
    ("property-open-upper-bound", SPRING_IMPL, SPRING_ELEMENT,
     _family("wheel_rail", "rolling_radius: 460 mm, wheel_poisson_ratio: 0.5"), "wheel_poisson_ratio",
     "property 'wheel_poisson_ratio' = 0.5 must be below 0.5", RESOLVE),
    ("property-order", SPRING_IMPL, SPRING_ELEMENT,
     _family("ball_bearing", BALLS.replace("ball_diameter: 10 mm", "ball_diameter: 60 mm")), "ball_diameter",
     "property 'ball_diameter' (0.06 m) must be below 'pitch_diameter' (0.05 m): the balls sit on the pitch circle",
     RESOLVE),
    ("property-order-at-the-given-one", SPRING_IMPL, SPRING_ELEMENT,
     _family("wheel_rail", "rolling_radius: 460 mm, adhesion_reduction: 0.3"), "adhesion_reduction",
     "property 'slip_reduction' (1) must be at most 'adhesion_reduction' (0.3): Polach's k_S <= k_A", RESOLVE),
    ("t-end-below-one-sample", "scenarios/sc.yaml", "solver: {t_end: 1 s}", "solver: {t_end: 1 us}", "t_end",
     "solver t_end = 1e-06 s is shorter than one output sample", RESOLVE),
    ("reserved-parameter-name", "components/spring/component.yaml", "  c: {unit: N*s/m, default: 10}",
     "  c: {unit: N*s/m, default: 10}\n  pi: {unit: '1', default: 3}", "pi:", "'pi' cannot name a parameter", RESOLVE),
    ("irregularity-unknown-spectrum", "loadcases/lc.yaml", "excitations:",
     "irregularity:\n  spectrum: db_lo\n  wavelengths: [1 m, 50 m]\nexcitations:", "db_lo",
     "unknown irregularity spectrum 'db_lo' (have: db_low, db_high) (did you mean 'db_low'?)", RESOLVE),
    ("irregularity-wavelength-dimension", "loadcases/lc.yaml", "excitations:",
     "irregularity:\n  spectrum: db_low\n  wavelengths: [1 s, 50 m]\nexcitations:", "[1 s",
     "irregularity wavelength", RESOLVE),
    ("irregularity-no-contacts", "loadcases/lc.yaml", "excitations:",
     "irregularity:\n  spectrum: db_low\n  wavelengths: [1 m, 50 m]\n  elements: ['*.contact_*']\nexcitations:",
     "elements:", "irregularity elements '*.contact_*' match no wheel_rail element", RESOLVE),
    ("bad-set-syntax", None, None, None, None, "--set 'st.p.m' must have the form PATH=VALUE",
     (*RESOLVE, "--set", "st.p.m")),
    ("scenario-base-unknown", "scenarios/sc.yaml", "model: tower", "base: sc_rigid\nmodel: tower", "base:",
     "unknown base scenario 'sc_rigid'", RESOLVE),
    ("scenario-base-cycle", "scenarios/sc.yaml", "model: tower", "base: sc\nmodel: tower", "base:",
     "scenario bases form a cycle: sc -> sc", RESOLVE),
    ("scenario-without-model", "scenarios/sc.yaml", "model: tower\n", "", "kind:",
     "scenario needs a `model` (or a `base` scenario that has one)", RESOLVE),
    ("scenario-without-t-end", "scenarios/sc.yaml", "solver: {t_end: 1 s}", "solver: {step: 1 ms}", "kind:",
     "scenario needs `solver: t_end`", RESOLVE),
]


def _line_of(path: Path, marker: str) -> int:
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        if marker in line:
            return number
    raise AssertionError(f"{marker!r} not in {path}")


def _documents(kit: Path) -> list[tuple]:
    with sqlite3.connect(kit / ".modelkit" / "index.db") as db:
        return db.execute("select path, sha256 from documents order by path").fetchall()


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_input_names_file_and_line_and_exits_2(tmp_path: Path, case: tuple) -> None:
    _, rel, old, new, marker, message, command = case
    kit = write_kit(tmp_path / "kit", BASE_KIT)
    cli = Cli(kit)
    assert cli("db", "sync").exit_code == 0
    before = _documents(kit)
    if rel is not None:
        path = kit / rel
        text = path.read_text()
        assert old in text, f"test setup: {old!r} not in {rel}"
        path.write_text(text.replace(old, new, 1))
    result = cli(*command)
    assert result.exit_code == 2, result.stdout + result.stderr
    lines = result.stderr.strip().splitlines()
    assert lines[0].startswith("error: "), result.stderr
    assert message in lines[0], lines[0]
    if rel is not None:
        assert lines[0].startswith(f"error: {rel}:{_line_of(kit / rel, marker)}: "), lines[0]
    assert "Traceback" not in result.stderr + result.stdout
    assert _documents(kit) == before  # nothing written to the index


def test_element_refused_at_assembly_names_its_place(tmp_path: Path) -> None:
    """A family that refuses a combination of properties only when the run assembles the model
    (here an open air-spring pipe without any loss) names the element's line in its implementation;
    the run writes no result and records no run."""
    kit = write_kit(tmp_path / "kit", BASE_KIT)
    impl = kit / SPRING_IMPL
    impl.write_text(impl.read_text().replace(SPRING_ELEMENT, _family(
        "air_spring", AIR_BAG.replace("pipe_diameter: 0", "pipe_diameter: 20 mm"))))
    result = Cli(kit)("run", "scenarios/sc.yaml", "--t-end", "1 ms", "-o", "refused.h5")
    assert result.exit_code == 2, result.stdout + result.stderr
    first = result.stderr.strip().splitlines()[0]
    assert first == (f"error: {SPRING_IMPL}:{_line_of(impl, 'spring:')}: element 'st.pair.s.spring': an open pipe "
                     "needs a pipe_length or a loss_coefficient (else it has no loss)"), first
    assert "Traceback" not in result.stderr + result.stdout
    assert not (kit / "refused.h5").exists()
    with sqlite3.connect(kit / ".modelkit" / "index.db") as db:
        assert db.execute("select count(*) from runs").fetchone() == (0,)


def test_run_output_is_checked_before_the_run(tmp_path: Path) -> None:
    """-o naming a kit document (or any file that is not HDF5) would overwrite it with the result."""
    kit = write_kit(tmp_path / "kit", BASE_KIT)
    scenario = kit / "scenarios/sc.yaml"
    before = scenario.read_text()
    result = Cli(kit)("run", "scenarios/sc.yaml", "--t-end", "1 ms", "-o", "scenarios/sc.yaml")
    assert result.exit_code == 2, result.stdout + result.stderr
    assert result.stderr.strip() == "error: -o scenarios/sc.yaml: the file must end in .h5 or .hdf5"
    assert scenario.read_text() == before
    assert not (kit / ".modelkit").exists()  # refused before the kit is opened: no run recorded


def test_a_folder_named_like_a_document_is_not_read(tmp_path: Path) -> None:
    kit = write_kit(tmp_path / "kit", BASE_KIT)
    (kit / "scenarios/drafts.yaml").mkdir()
    result = Cli(kit)("list", "scenarios")
    assert result.exit_code == 0, result.stdout + result.stderr
    assert "sc" in result.stdout and "drafts" not in result.stdout


def test_missing_scenario_file(cli: Cli) -> None:
    result = cli("resolve", "scenarios/nope.yaml")
    assert result.exit_code == 2
    assert result.stderr.strip() == "error: scenarios/nope.yaml: scenario file not found"


def test_db_check_lists_every_problem_at_once(tmp_path: Path) -> None:
    kit = write_kit(tmp_path / "kit", BASE_KIT)
    pair = kit / "models/pair.yaml"
    pair.write_text(pair.read_text().replace("m1: {component: mass}", "m1: {component: mas}")
                    .replace("s.b: m2.centre", "s.b: m2.centr"))
    result = Cli(kit)("db", "check")
    assert result.exit_code == 2
    errors = result.stderr.strip().splitlines()
    assert f"error: models/pair.yaml:{_line_of(pair, 'mas}')}: unknown component 'mas'" in errors[0], errors
    assert any(f"models/pair.yaml:{_line_of(pair, 'centr')}:" in e and "no marker 'centr'" in e for e in errors), errors
    assert not (kit / ".modelkit").exists()  # check never writes


def test_debug_shows_traceback(cli: Cli) -> None:
    result = cli("--debug", "resolve", "scenarios/sc.yaml", "--set", "st.p.m=5 m")
    assert result.exit_code == 2
    assert "Traceback" in result.stderr


def test_unknown_list_and_show_targets(cli: Cli) -> None:
    result = cli("show", "component", "sprin")
    assert result.exit_code == 2 and "unknown component 'sprin' (did you mean 'spring'?)" in result.stderr
    result = cli("list", "componets")
    assert result.exit_code == 2 and "did you mean 'components'?" in result.stderr


def test_no_kit_found(tmp_path: Path) -> None:
    result = Cli(tmp_path)("list", "components")
    assert result.exit_code == 2
    assert "no kit found" in result.stderr
