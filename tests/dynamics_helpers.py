"""Small builders for the physics checks of the time-domain core (tests/test_dynamics.py).

Systems are written directly as `modelkit.mbs.system` data (SI units), assembled and integrated
through the public entry points `assemble` and `integrator`, so the checks exercise the same
path as `modelkit run` without a kit on disk. Element and excitation properties start from the
family defaults of `modelkit.mbs.families` (what resolution fills in), so every key is present.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from modelkit.mbs.assembly import assemble
from modelkit.mbs.families import FAMILIES
from modelkit.mbs.system import Body, Element, Excitation, Marker, SolverSettings, System
from modelkit.solve.time_integration import integrator

IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
ORIGIN = (0.0, 0.0, 0.0)


def rot_x(angle: float) -> tuple:
    """Rotation matrix about the global x axis (body axes as columns)."""
    c, s = math.cos(angle), math.sin(angle)
    return ((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c))


def diag(a: float, b: float, c: float) -> tuple:
    return ((a, 0.0, 0.0), (0.0, b, 0.0), (0.0, 0.0, c))


def _mat(m) -> tuple:
    return tuple(tuple(float(x) for x in r) for r in m)


def body(path: str, mass: float, position=ORIGIN, inertia=None, com=ORIGIN, rotation=IDENTITY,
         velocity=ORIGIN, angular_velocity=ORIGIN) -> Body:
    """A free rigid body; `velocity` (of the COM) and `angular_velocity` are initial values, global."""
    inertia = inertia if inertia is not None else diag(1e-3, 1e-3, 1e-3)
    return Body(path, float(mass), _mat(inertia), tuple(map(float, com)), tuple(map(float, position)), _mat(rotation),
                velocity=tuple(map(float, velocity)), angular_velocity=tuple(map(float, angular_velocity)))


def marker(path: str, on: str, position=ORIGIN, rotation=IDENTITY) -> Marker:
    return Marker(path, on, tuple(map(float, position)), _mat(rotation))


def _properties(family: str, given: dict) -> dict:
    """The family's defaults (optional properties without a default are left out), then `given`."""
    spec = FAMILIES[family]
    props = {name: p.default for name, p in spec.properties.items()
             if not p.required and (p.default is not None or p.kind == "quantity")}
    unknown = set(given) - set(spec.properties)
    assert not unknown, f"{family} has no properties {unknown}"
    props.update(given)
    return props


def _element(path: str, family: str, a: str, b: str, given: dict) -> Element:
    return Element(path, family, a, b, _properties(family, given), internal_states=FAMILIES[family].internal_states)


def spring_damper(path: str, a: str, b: str, k: float, c: float = 0.0, free_length=None, preload: float = 0.0):
    return _element(path, "spring_damper", a, b, {"stiffness": float(k), "damping": float(c),
                                                  "free_length": None if free_length is None else float(free_length),
                                                  "preload": float(preload)})


def bushing(path: str, a: str, b: str, k, c=(0.0,) * 6, preload=(0.0,) * 6, factor: float = 1.0):
    return _element(path, "bushing", a, b, {"stiffness": tuple(map(float, k)), "damping": tuple(map(float, c)),
                                            "preload": tuple(map(float, preload)), "dynamic_factor": float(factor)})


def series_damper(path: str, a: str, b: str, k: float, c: float):
    return _element(path, "series_damper", a, b, {"stiffness": float(k), "damping": float(c)})


def maxwell_oscillator(k: float, c: float, mass: float):
    """A mass (body `m`, marker `m.p` at its centre) hung from the ground by a spring k in series with
    a damper c (element `sd`, a Maxwell element with one state)."""
    return system([body("m", mass, (0, 0, -1))], [marker("g", "ground"), marker("m.p", "m", (0, 0, -1))],
                  [series_damper("sd", "g", "m.p", k, c)])


def viscoelastic(path: str, a: str, b: str, k1: float, k2: float, c: float):
    return _element(path, "viscoelastic", a, b, {"stiffness": float(k1), "parallel_stiffness": float(k2),
                                                 "damping": float(c)})


def _si(given: dict) -> dict:
    """Floats, vectors as tuples of floats, tables (rows [x, y]) as tuples of pairs."""
    def one(v):
        if isinstance(v, str) or v is None:
            return v
        if isinstance(v, (tuple, list, np.ndarray)):
            return tuple(one(x) for x in v)
        return float(v)
    return {k: one(v) for k, v in given.items()}


def load(path: str, at: str, direction, waveform: str = "constant", family: str = "force", reference: str | None = None,
         **given) -> Excitation:
    """A force or torque excitation; other properties (amplitude, frequency, ...) as keywords, SI."""
    props = _properties(family, {"direction": tuple(map(float, direction)), "waveform": waveform, **_si(given)})
    return Excitation(path, family, at, reference, props)


def drive(path: str, at: str, family: str, **given) -> Excitation:
    """A prescribed-motion excitation (prescribed_rotation, prescribed_translation) of the marker's body."""
    return Excitation(path, family, at, None, _properties(family, _si(given)))


def element(path: str, family: str, a: str, b: str, **given) -> Element:
    """Any element family with the given properties (SI) over the family defaults."""
    return _element(path, family, a, b, _si(given))


def settings(method: str = "gen-alpha", t_end: float = 1.0, step: float = 1e-4, output_rate: float = 1000.0,
             rtol: float = 1e-8, atol: float = 1e-10, rho_inf: float = 0.9, initial: str = "rest") -> SolverSettings:
    return SolverSettings(method=method, t_end=t_end, step=step, output_rate=output_rate, rtol=rtol, atol=atol,
                          rho_inf=rho_inf, initial=initial)


def system(bodies, markers, elements, excitations=(), gravity=ORIGIN, solver: SolverSettings | None = None) -> System:
    return System(scenario="test", model="test", loadcase="test", tree=(), bodies=tuple(bodies),
                  markers=tuple(markers), elements=tuple(elements), excitations=tuple(excitations), sensors=(),
                  gravity=tuple(map(float, gravity)), solver=solver or settings(), output_forces=("*",),
                  output_bodies=("*",), parameters=())


@dataclass
class Result:
    t: np.ndarray
    pos: np.ndarray  # (n, nb, 3)
    quat: np.ndarray  # (n, nb, 4)
    u: np.ndarray  # (n, 6 nb)
    w: np.ndarray
    z: np.ndarray
    force: np.ndarray  # (n, ne, 3)
    torque: np.ndarray
    excitation: np.ndarray
    integ: object


def run(sys: System) -> Result:
    assembly = assemble(sys)
    integ = integrator(assembly, sys.solver)
    chunks = list(integ.chunks(sys.solver.t_end))
    cat = {name: np.concatenate([getattr(c, name) for c in chunks])
           for name in ("time", "pos", "quat", "u", "w", "z", "force", "torque", "excitation")}
    return Result(cat["time"], cat["pos"], cat["quat"], cat["u"], cat["w"], cat["z"], cat["force"], cat["torque"],
                  cat["excitation"], integ)


def harmonic_fit(t: np.ndarray, y: np.ndarray, omega: float) -> complex:
    """Complex amplitude Y of y(t) ~ y0 + Re(Y e^{i omega t}) by linear least squares."""
    basis = np.column_stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)])
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    # Re(Y e^{iwt}) = Re(Y) cos(wt) - Im(Y) sin(wt)
    return complex(coef[1], -coef[2])


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrices (n, 3, 3) of quaternions (n, 4) (w, x, y, z), body to global."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    r = np.empty((q.shape[0], 3, 3))
    r[:, 0, 0] = 1 - 2 * (y * y + z * z)
    r[:, 0, 1] = 2 * (x * y - w * z)
    r[:, 0, 2] = 2 * (x * z + w * y)
    r[:, 1, 0] = 2 * (x * y + w * z)
    r[:, 1, 1] = 1 - 2 * (x * x + z * z)
    r[:, 1, 2] = 2 * (y * z - w * x)
    r[:, 2, 0] = 2 * (x * z - w * y)
    r[:, 2, 1] = 2 * (y * z + w * x)
    r[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return r


def gen_alpha_sdof(omega: float, zeta: float, h: float, rho_inf: float) -> tuple[float, float]:
    """Frequency and damping ratio that generalised-alpha (Chung & Hulbert coefficients, the
    form of modelkit.solve.gen_alpha) reproduces for x'' + 2 zeta omega x' + omega^2 x = 0.

    From the eigenvalues lambda of the one-step amplification matrix of (x, v, a, w):
    s = ln(lambda) / h gives the discrete pole, omega_num = |s|, zeta_num = -Re(s) / |s|.
    """
    am = (2 * rho_inf - 1) / (rho_inf + 1)
    af = rho_inf / (rho_inf + 1)
    gamma = 0.5 + af - am
    beta = 0.25 * (gamma + 0.5) ** 2
    # Unknowns at n+1: x, v, a (algorithmic), w (true acceleration); equations:
    #   x1 = x0 + h v0 + h^2 (1/2 - beta) a0 + h^2 beta a1
    #   v1 = v0 + h (1 - gamma) a0 + h gamma a1
    #   (1 - am) a1 + am a0 = (1 - af) w1 + af w0
    #   w1 + 2 zeta omega v1 + omega^2 x1 = 0
    lhs = np.array([[1, 0, -h * h * beta, 0], [0, 1, -h * gamma, 0], [0, 0, 1 - am, -(1 - af)],
                    [omega ** 2, 2 * zeta * omega, 0, 1]], dtype=float)
    rhs = np.array([[1, h, h * h * (0.5 - beta), 0], [0, 1, h * (1 - gamma), 0], [0, 0, -am, af],
                    [0, 0, 0, 0]], dtype=float)
    lam = np.linalg.eigvals(np.linalg.solve(lhs, rhs))
    lam = lam[np.argmax(np.abs(lam.imag))]  # the oscillatory pair
    s = np.log(lam) / h
    return abs(s), -s.real / abs(s)


def chung_hulbert_amplification(omega_h: float, rho_inf: float) -> np.ndarray:
    """One-step amplification matrix of (x, h v, h^2 a) for x'' + omega^2 x = 0 of the
    generalised-alpha method as Chung & Hulbert (1993, J. Appl. Mech. 60, 371) define it, with
    the equation of motion at the intermediate instants:
        x_{n+1} = x_n + h v_n + h^2 ((1/2 - beta) a_n + beta a_{n+1})
        v_{n+1} = v_n + h ((1 - gamma) a_n + gamma a_{n+1})
        (1 - alpha_m) a_{n+1} + alpha_m a_n + omega^2 ((1 - alpha_f) x_{n+1} + alpha_f x_n) = 0
    and their parameters for the spectral radius rho_inf at omega h -> infinity:
    alpha_m = (2 rho_inf - 1) / (rho_inf + 1), alpha_f = rho_inf / (rho_inf + 1),
    gamma = 1/2 - alpha_m + alpha_f, beta = (1 - alpha_m + alpha_f)^2 / 4.
    """
    am = (2 * rho_inf - 1) / (rho_inf + 1)
    af = rho_inf / (rho_inf + 1)
    gamma = 0.5 - am + af
    beta = 0.25 * (1 - am + af) ** 2
    w2 = omega_h ** 2
    lhs = np.array([[1, 0, -beta], [0, 1, -gamma], [w2 * (1 - af), 0, 1 - am]], dtype=float)
    rhs = np.array([[1, 1, 0.5 - beta], [0, 1, 1 - gamma], [-w2 * af, 0, -am]], dtype=float)
    return np.linalg.solve(lhs, rhs)
