"""Electromagnetic (EM) torsional stiffness of a motor by the FRF method of seed 004.

Seed 004 (section "Electromagnetic stiffness methodology", after Holopainen et al.): (i) a steady
run at the operating speed and torque, (ii) the same run with an impulse on the rotor speed,
(iii) the differences dT of the air-gap torque and dtheta of the rotor angle between the two runs,
(iv) their Fourier transforms, (v) the FRF dT(f) / dtheta(f). Here the impulse is a short torque
pulse on the rotor: an excitation of family `torque` with waveform `table` in the loadcase; the
steady run is the same system without it.

Sign convention: T is the air-gap torque on the rotor and theta the rotor angle relative to the
stator, both about the motor axis (the traction motor's `sense`); a restoring spring gives
dT = -k dtheta, so

    k_EM(f) = -Re(dT(f) / dtheta(f))   (N m/rad, > 0 for a restoring coupling)
    c_EM(f) = -Im(dT(f) / dtheta(f)) / (2 pi f)   (N m s/rad)

which is seed 004's "real part of the FRF" with the torque taken as the reaction that holds the
rotor back. The transforms are those of the records from the impulse to the end of the run, so
the differences must have decayed by then (checked) and the frequency resolution is
1 / (t_end - t_impulse).

Speed scaling at constant flux (seed 004, eq. 15 = Holopainen et al., eq. 4): the FRF of a
reference operating point is stretched or compressed along the frequency axis by the ratio of
the electrical supply frequencies, k_EM(f; n) = k_EM(f n_ref / n; n_ref), its values unchanged
(for a PMSM f1 = p n, so the ratio is n / n_ref). It holds below the corner speed, where the flux is
constant; seed 004 finds the EM stiffness at equal torque nearly the same at all speeds up to it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from modelkit.kit.errors import KitError, Where
from modelkit.mbs.assembly import assemble
from modelkit.mbs.elements import traction_motor
from modelkit.mbs.families import FAMILIES
from modelkit.mbs.system import System
from modelkit.solve.time_integration import integrator

DECAY_LIMIT = 0.02  # |d theta| at the end of the window relative to its peak (a record that has not decayed leaks)
_VALUES = [name for name, _, _ in FAMILIES["traction_motor"].values]
TORQUE, SPEED = _VALUES.index("airgap_torque"), _VALUES.index("speed")


@dataclass(frozen=True)
class EmStiffness:
    """The EM torsional stiffness and damping of a motor over frequency at one operating speed."""

    motor: str  # element path of the traction motor
    speed: float  # rad/s, mean rotor speed relative to the stator in the steady run
    frequency: np.ndarray  # Hz, from the first bin above 0
    frf: np.ndarray  # complex dT / dtheta, N m/rad

    @property
    def stiffness(self) -> np.ndarray:
        """k_EM(f) = -Re(dT / dtheta), N m/rad."""
        return -self.frf.real

    @property
    def damping(self) -> np.ndarray:
        """c_EM(f) = -Im(dT / dtheta) / (2 pi f), N m s/rad."""
        return -self.frf.imag / (2.0 * np.pi * self.frequency)

    def stiffness_at(self, frequency_hz: float | np.ndarray) -> np.ndarray:
        """k_EM at the given frequencies (Hz), linear interpolation between the bins."""
        f = np.asarray(frequency_hz, dtype=float)
        if np.any(f < self.frequency[0]) or np.any(f > self.frequency[-1]):
            raise KitError(f"EM stiffness of '{self.motor}' is known from {self.frequency[0]:g} to "
                           f"{self.frequency[-1]:g} Hz, not at {np.atleast_1d(f).tolist()} Hz")
        return np.interp(f, self.frequency, self.stiffness)

    def scaled_to(self, speed: float) -> EmStiffness:
        """The FRF at another rotor speed (rad/s) at constant flux: frequencies times speed / self.speed
        (seed 004, eq. 15), values unchanged."""
        if speed <= 0.0 or self.speed <= 0.0:
            raise KitError(f"EM stiffness scaling needs positive speeds, not {self.speed:g} -> {speed:g} rad/s")
        return replace(self, speed=float(speed), frequency=self.frequency * (speed / self.speed))


@dataclass(frozen=True)
class _Record:
    time: np.ndarray  # s
    torque: np.ndarray  # N m, air-gap torque on the rotor
    angle: np.ndarray  # rad, rotor angle relative to the stator
    speed: np.ndarray  # rad/s


def _motor_row(system: System, motor: str, where: Where | None) -> int:
    rows = [i for i, e in enumerate(system.elements) if e.path == motor]
    if not rows:
        motors = [e.path for e in system.elements if e.family == "traction_motor"]
        raise KitError(f"no element '{motor}' in scenario '{system.scenario}' "
                       f"(traction motors: {', '.join(motors) or 'none'})", where)
    if system.elements[rows[0]].family != "traction_motor":
        raise KitError(f"element '{motor}' is a {system.elements[rows[0]].family}, not a traction_motor", where)
    return rows[0]


def impulse_start(system: System, impulse: str, where: Where | None = None) -> float:
    """Time (s) where the impulse excitation `impulse` (family torque, waveform table) leaves zero."""
    found = [x for x in system.excitations if x.path == impulse]
    if not found:
        tables = [x.path for x in system.excitations if x.properties.get("waveform") == "table"]
        raise KitError(f"no impulse excitation '{impulse}' in scenario '{system.scenario}' (table excitations: "
                       f"{', '.join(tables) or 'none'}; add a torque pulse on the rotor to the loadcase)", where)
    x = found[0]
    if x.family != "torque" or x.properties.get("waveform") != "table":
        raise KitError(f"impulse '{impulse}' must be a torque excitation with waveform table, not "
                       f"{x.family} with waveform {x.properties.get('waveform')}", where)
    rows = np.asarray(x.properties["table"], dtype=float)
    nonzero = np.flatnonzero(rows[:, 1] != 0.0)
    if nonzero.size == 0:
        raise KitError(f"impulse '{impulse}' is zero at all times: its table needs a pulse", where)
    first = nonzero[0]
    return float(rows[first - 1, 0]) if first > 0 else float(rows[0, 0])


def _run(system: System, row: int) -> _Record:
    assembly = assemble(system)
    integ = integrator(assembly, system.solver)
    chunks = list(integ.chunks(system.solver.t_end))
    state = assembly.state_elements.index(row) + traction_motor.ANGLE
    return _Record(np.concatenate([c.time for c in chunks]),
                   np.concatenate([c.values[:, row, TORQUE] for c in chunks]),
                   np.concatenate([c.z[:, state] for c in chunks]),
                   np.concatenate([c.values[:, row, SPEED] for c in chunks]))


def em_stiffness_by_frf(system: System, motor: str, impulse: str, resolution: float = 5.0,
                        where: Where | None = None, where_t_end: Where | None = None) -> EmStiffness:
    """k_EM(f) of the traction motor `motor` (element path) from the scenario `system`, which holds the
    operating point (speed, torque) and the impulse excitation `impulse`; `resolution` (Hz) is the
    coarsest frequency step accepted. Two time runs of system.solver.t_end each. Errors name `where`
    (the scenario), a run too short for the resolution `where_t_end` (its solver t_end) if given."""
    if not resolution > 0.0:
        raise KitError(f"the frequency resolution (--resolution) must be greater than 0 Hz, not {resolution:g} Hz")
    row = _motor_row(system, motor, where)
    t0 = impulse_start(system, impulse, where)
    window = system.solver.t_end - t0
    if window <= 0.0 or 1.0 / window > resolution * (1.0 + 1e-9):
        need = t0 + 1.0 / resolution
        raise KitError(f"scenario '{system.scenario}': the run ends {window:g} s after the impulse at {t0:g} s, "
                       f"too short for a frequency resolution of {resolution:g} Hz (1 / window); "
                       f"set solver t_end to at least {need:g} s", where_t_end or where)
    steady = replace(system, excitations=tuple(x for x in system.excitations if x.path != impulse))
    base, kicked = _run(steady, row), _run(system, row)
    inside = base.time >= t0 - 1e-12
    d_torque = kicked.torque[inside] - base.torque[inside]
    d_angle = kicked.angle[inside] - base.angle[inside]
    peak = float(np.max(np.abs(d_angle)))
    if peak == 0.0:
        raise KitError(f"impulse '{impulse}' does not move the rotor of '{motor}' (is it on the rotor?)", where)
    if abs(d_angle[-1]) > DECAY_LIMIT * peak:
        raise KitError(f"scenario '{system.scenario}': the rotor-angle difference has not decayed by t_end "
                       f"({abs(d_angle[-1]) / peak:.1%} of its peak is left, at most {DECAY_LIMIT:.0%}): "
                       "lengthen the run or damp the drive train", where)
    step = float(base.time[1] - base.time[0])
    freqs = np.fft.rfftfreq(d_angle.size, step)[1:]
    frf = np.fft.rfft(d_torque)[1:] / np.fft.rfft(d_angle)[1:]
    return EmStiffness(motor, float(np.mean(base.speed[inside])), freqs, frf)
