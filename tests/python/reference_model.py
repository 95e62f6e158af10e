"""Independent reference implementation of the forearm musculoskeletal model.

Written from ``shared/spec/model.md`` (and the Matlab ``asys.m`` of the thesis,
Appendix B) without looking at the Rust sources, so that it can check them.

Only the tendon force–muscle velocity formulation is implemented, with the state

    x = [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2]

(group 1 = biceps, group 2 = triceps; SI units, angles in rad). The fibre length
is algebraic, lm = ltm(θ) − lt(Ft).

Slack tendons (the ``asys.m`` guard) are treated as a hybrid system. Each tendon
is either *taut*, dFt/dt = Kt(Ft)·(dltm/dθ·θ̇ − l̇m), or *slack*, dFt/dt = 0 (the
force is held and lm follows the path). A taut tendon turns slack when
lt(Ft) < lts, i.e. Ft < 0 (below −1e-13 Fo, ``SLACK_FORCE``), while it shortens; a slack tendon turns taut as soon
as its length rate dltm/dθ·θ̇ − l̇m reaches zero from below. The switches are
located with ``solve_ivp`` terminal events and the integration restarts in the
new mode.

Geometry (``Model.geometry``): "thesis" takes the moment arms from their own fits
(4.2), (4.3), as the thesis does; "consistent" takes them from the path fits,
r = dltm/dθ = −(180/π)·dltm/dφ, so that the tendon does on the joint exactly the
work its path takes (model.md, "Geometry"). Everything else is the same.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

#: Degrees of elbow flexion per radian of θ: φ = 180 (π/2 − θ)/π, dφ/dθ = −180/π.
DPHI_DTHETA = -180.0 / math.pi

#: Tendon law constants (3.14), (3.22): Ft = Fo·a·(exp(b ε) − 1) below the
#: critical strain, Fo·(37.5 ε − offset) above it.
TENDON_A = 0.405671
TENDON_B = 40.8421
TENDON_SLOPE = 37.5
TENDON_CRITICAL_STRAIN = 0.02
#: Ftc/Fo, the force at which lt(Ft) and Kt(Ft) switch branches: the exponential's value at
#: the critical strain (data.m rounds it to 0.5125: 999.375 N, 1127.5 N).
TENDON_CRITICAL_FORCE_RATIO = TENDON_A * math.expm1(TENDON_B * TENDON_CRITICAL_STRAIN)
#: The offset that joins the branches exactly. The printed 0.2375 leaves a step of
#: 7.7e-7 Fo at ε = 0.02, which makes lt(Ft) no inverse of Ft(lt); the project's
#: documented deviation (README, src/tendon.rs) is this value, 3.2e-6 below it.
TENDON_OFFSET = TENDON_SLOPE * TENDON_CRITICAL_STRAIN - TENDON_CRITICAL_FORCE_RATIO

#: fv(ṽ) = 1 + arctan(FV_SLOPE ṽ); FV_SLOPE = tan 1 so that fv(−1) = 0.
FV_SLOPE = 1.5574

#: Passive force–length curve (in newtons, as asys.m adds it).
FPE_SCALE = 0.00291621
FPE_RATE = 13.1123
FPE_LINEAR_SLOPE = 7.25
FPE_LINEAR_OFFSET = 9.6
FPE_LINEAR_START = 1.4

class Polynomial:
    """Polynomial in φ (degrees) with its first two derivatives with respect to θ."""

    def __init__(self, coefficients: tuple[float, ...]):
        """``coefficients[k]`` multiplies φ**k."""
        self.coefficients = tuple(coefficients)
        self._d1 = tuple(k * c for k, c in enumerate(self.coefficients))[1:]
        self._d2 = tuple(k * c for k, c in enumerate(self._d1))[1:]

    @staticmethod
    def _horner(coefficients: tuple[float, ...], x: float) -> float:
        result = 0.0
        for c in reversed(coefficients):
            result = result * x + c
        return result

    def __eq__(self, other) -> bool:
        return isinstance(other, Polynomial) and self.coefficients == other.coefficients

    def __hash__(self) -> int:
        return hash(self.coefficients)

    def __call__(self, theta: float) -> float:
        return self._horner(self.coefficients, flexion_degrees(theta))

    def d_theta(self, theta: float) -> float:
        """First derivative with respect to θ (chain rule through φ)."""
        return self._horner(self._d1, flexion_degrees(theta)) * DPHI_DTHETA

    def d2_theta(self, theta: float) -> float:
        """Second derivative with respect to θ."""
        return self._horner(self._d2, flexion_degrees(theta)) * DPHI_DTHETA**2


def path_from_moment_arm(moment_arm: Polynomial, length: Polynomial, anchor_degrees: float) -> Polynomial:
    """The path whose slope is the moment-arm fit: ltm(φ) = ltm_fit(φa) − (π/180) ∫ r dφ from
    the anchor φa (degrees), where it meets the length fit. (The other consistent geometry:
    the moment-arm fit kept instead of the length fit.)"""
    integral = np.polynomial.polynomial.polyint(-math.pi / 180.0 * np.array(moment_arm.coefficients))
    anchor_theta = math.pi / 2.0 - anchor_degrees * math.pi / 180.0
    integral[0] += length(anchor_theta) - np.polynomial.polynomial.polyval(anchor_degrees, integral)
    return Polynomial(tuple(float(c) for c in integral))


#: Joint range of model.md: θmin = −3π/10 (φ = 144°), θmax = π/2 (full extension).
THETA_MIN = -3.0 * math.pi / 10.0
THETA_MAX = math.pi / 2.0


def flexion_degrees(theta: float) -> float:
    """Elbow flexion φ in degrees for the forearm angle θ in rad."""
    return 180.0 * (math.pi / 2.0 - theta) / math.pi


# Pigeon et al. (1996) fits, metres, φ in degrees: (4.2), (4.3), (A.3), (A.4).
MOMENT_ARM = (
    Polynomial((0.014660, 4.5322e-4, 1.8047e-6, -2.9883e-8)),
    Polynomial((-0.023287, -3.0284e-4, 1.2886e-5, -1.9092e-7, 1.3277e-9, -3.5171e-12)),
)
PATH_LENGTH = (
    Polynomial((0.378, -2.5587e-5, -7.9101e-6, -3.1498e-8, 5.2156e-10)),
    Polynomial((0.260, 4.0644e-4, 5.2856e-6, -2.2492e-7, 3.3321e-9, -2.3174e-11, 6.1385e-14)),
)


@dataclass(frozen=True)
class Muscle:
    """Parameters of one lumped musculotendon group (Table 5.1)."""

    mass: float  # Mm, kg
    optimal_length: float  # lo, m
    tendon_slack_length: float  # lts, m
    max_velocity: float  # vmax, m/s
    viscosity: float  # Bm, kg/s
    max_force: float  # Fo, N
    tau: float  # activation time constant, s
    beta: float  # activation/deactivation ratio

    @property
    def critical_force(self) -> float:
        return TENDON_CRITICAL_FORCE_RATIO * self.max_force

    def tendon_length(self, ft: float) -> float:
        """lt(Ft), the inverse of the tendon law.

        NaN below −a·Fo, where the law has no inverse: only a rejected trial
        step of the integrator gets there, and the NaN makes it rejected.
        """
        fo, lts = self.max_force, self.tendon_slack_length
        if ft <= -TENDON_A * fo:
            return math.nan
        if ft < self.critical_force:
            return lts * (1.0 + math.log1p(ft / (TENDON_A * fo)) / TENDON_B)
        return lts * (1.0 + (ft / fo + TENDON_OFFSET) / TENDON_SLOPE)

    def tendon_stiffness(self, ft: float) -> float:
        """Kt(Ft) = dFt/dlt."""
        fo, lts = self.max_force, self.tendon_slack_length
        if ft < self.critical_force:
            return TENDON_B * (ft + TENDON_A * fo) / lts
        return TENDON_SLOPE * fo / lts

    def tendon_force(self, strain: float) -> float:
        """Ft(ε), the tendon law itself."""
        if strain < TENDON_CRITICAL_STRAIN:
            return self.max_force * TENDON_A * math.expm1(TENDON_B * strain)
        return self.max_force * (TENDON_SLOPE * strain - TENDON_OFFSET)

    def tendon_strain(self, ft: float) -> float:
        return (self.tendon_length(ft) - self.tendon_slack_length) / self.tendon_slack_length

    def tendon_energy(self, ft: float) -> float:
        """Elastic energy of the tendon at the force Ft, ∫ Ft dlt from the slack length, in J."""
        fo, lts = self.max_force, self.tendon_slack_length
        strain = self.tendon_strain(ft)
        critical = TENDON_CRITICAL_STRAIN
        if strain < critical:
            return fo * lts * TENDON_A * (math.expm1(TENDON_B * strain) / TENDON_B - strain)
        below = fo * lts * TENDON_A * (math.expm1(TENDON_B * critical) / TENDON_B - critical)
        return below + fo * lts * (
            TENDON_SLOPE / 2.0 * (strain**2 - critical**2) - TENDON_OFFSET * (strain - critical)
        )

    def passive_energy(self, lm: float) -> float:
        """Energy stored in the parallel elastic element, ∫ Fpe dlm from lo, in J."""
        return self.optimal_length * passive_energy_normalised(lm / self.optimal_length)

    def active_force(self, lm: float, lm_dot: float, a: float) -> float:
        """The contractile element's force a Fo fl(l̃) fv(ṽ)."""
        l_norm = lm / self.optimal_length
        return a * self.max_force * force_length(l_norm) * force_velocity(lm_dot / self.max_velocity)

    def fibre_force(self, lm: float, lm_dot: float, a: float, passive_scale: float = 1.0) -> float:
        """Fm = Fpe(l̃)·passive_scale + Bm l̇m + a Fo fl(l̃) fv(ṽ) (Fpe in newtons by default)."""
        l_norm = lm / self.optimal_length
        v_norm = lm_dot / self.max_velocity
        return (
            passive_force(l_norm) * passive_scale
            + self.viscosity * lm_dot
            + a * self.max_force * force_length(l_norm) * force_velocity(v_norm)
        )

    def activation_rate(self, a: float, u: float) -> float:
        return (-(self.beta + (1.0 - self.beta) * u) * a + u) / self.tau

    def equilibrium_excitation(self, a: float) -> float:
        """u that holds the activation a constant."""
        return self.beta * a / (1.0 - (1.0 - self.beta) * a)


def force_length(l_norm: float) -> float:
    """fl(l̃) = 1 − 4 (l̃ − 1)² on (0.5, 1.5), zero outside (A.1)."""
    if 0.5 < l_norm < 1.5:
        return 1.0 - 4.0 * (l_norm - 1.0) ** 2
    return 0.0


def force_velocity(v_norm: float) -> float:
    """fv(ṽ) = 1 + arctan(1.5574 ṽ) (A.2)."""
    return 1.0 + math.atan(FV_SLOPE * v_norm)


def passive_force(l_norm: float) -> float:
    """Fpe(l̃) (3.25), returned in newtons as asys.m uses it."""
    if l_norm <= 1.0:
        return 0.0
    if l_norm < FPE_LINEAR_START:
        return FPE_SCALE * math.expm1(FPE_RATE * (l_norm - 1.0))
    return FPE_LINEAR_SLOPE * l_norm - FPE_LINEAR_OFFSET


def passive_energy_normalised(l_norm: float) -> float:
    """∫ Fpe dl̃ from 1 to l̃ (Fpe in newtons), so that the energy is lo times this."""
    if l_norm <= 1.0:
        return 0.0
    if l_norm < FPE_LINEAR_START:
        x = l_norm - 1.0
        return FPE_SCALE * (math.expm1(FPE_RATE * x) / FPE_RATE - x)
    x = FPE_LINEAR_START - 1.0
    below = FPE_SCALE * (math.expm1(FPE_RATE * x) / FPE_RATE - x)
    return below + FPE_LINEAR_SLOPE / 2.0 * (l_norm**2 - FPE_LINEAR_START**2) - FPE_LINEAR_OFFSET * (
        l_norm - FPE_LINEAR_START
    )


#: Joint damping of Mp (4.15), N m s/rad.
JOINT_DAMPING = 0.7


def _exp(x: float) -> float:
    """exp(x), inf where it overflows: a wild trial step of the integrator then gets a
    non-finite derivative, which makes it rejected, instead of an OverflowError."""
    return math.exp(x) if x < 709.0 else math.inf


def passive_moment(theta: float, theta_dot: float) -> float:
    """Ligamentous joint moment Mp(θ, θ̇) (4.15)."""
    return (
        10.0 * _exp(-25.0 * (theta + 3.0 * math.pi / 10.0))
        - _exp(-25.0 * (math.pi / 2.0 - theta))
        - JOINT_DAMPING * theta_dot
    )


def ligament_energy(theta: float) -> float:
    """Potential of the elastic part of Mp: −d/dθ of it is Mp(θ, 0), in J."""
    return 0.4 * math.exp(-25.0 * (theta + 3.0 * math.pi / 10.0)) + 0.04 * math.exp(
        -25.0 * (math.pi / 2.0 - theta)
    )


@dataclass(frozen=True)
class Limb:
    mass: float = 1.43  # m, kg
    length: float = 0.333  # l, m
    com_from_distal: float = 0.165  # c, m
    inertia: float = 0.0575  # I, kg m²
    gravity: float = 9.81  # g, m/s²
    hand_mass: float = 0.0  # Mw, kg (adds gravity torque, no inertia, as in asys.m)

    @property
    def joint_inertia(self) -> float:
        """J = m (l − c)² + I."""
        return self.mass * (self.length - self.com_from_distal) ** 2 + self.inertia

    def gravity_moment(self, theta: float) -> float:
        return self.gravity * self._gravity_arm * math.cos(theta)

    def gravity_energy(self, theta: float) -> float:
        """Potential of the gravity moment (zero at horizontal), in J."""
        return -self.gravity * self._gravity_arm * math.sin(theta)

    @property
    def _gravity_arm(self) -> float:
        return self.mass * (self.length - self.com_from_distal) + self.hand_mass * self.length


BICEPS = Muscle(0.432, 0.15, 0.198, 1.05, 150.0, 1950.0, 0.01, 0.2)
TRICEPS = Muscle(0.357, 0.102, 0.1793, 0.714, 150.0, 2200.0, 0.01, 0.2)

#: Values of ``Model.geometry``.
GEOMETRIES = ("thesis", "consistent")
#: Values of ``Model.passive_force_units``: Fpe in N (asys.m, the default) or in units of Fo.
PASSIVE_FORCE_UNITS = ("newtons", "max_isometric_force")

#: Proprioceptor gains of model.md's C (simulation.m): angle 1/π per rad, velocity 1/10 per
#: rad/s, tendon organ 1/6000 per N, spindle stiffness taken at 6000 N.
SENSOR_ANGLE_GAIN = 1.0 / math.pi
SENSOR_VELOCITY_GAIN = 1.0 / 10.0
SENSOR_FORCE = 6000.0


@dataclass(frozen=True)
class Model:
    """The forearm with any M ≥ 1 musculotendon actuators (the thesis's two by default).

    Muscle i has the parameters ``muscles[i]``, the path ``paths[i]`` (ltm(φ)) and, where the
    thesis fitted one, the separate moment arm ``moment_arms[i]`` (None: the path's slope).
    The state of the force–velocity formulation is [θ, θ̇, Ft_1..Ft_M, l̇m_1..l̇m_M, a_1..a_M]
    (for M = 2 that of model.md).
    """

    limb: Limb = Limb()
    muscles: tuple[Muscle, ...] = (BICEPS, TRICEPS)
    geometry: str = "thesis"
    paths: tuple[Polynomial, ...] = PATH_LENGTH
    moment_arms: tuple[Polynomial | None, ...] = MOMENT_ARM
    passive_force_units: str = "newtons"

    def __post_init__(self):
        if self.geometry not in GEOMETRIES:
            raise ValueError(f"geometry = {self.geometry!r}: expected one of {GEOMETRIES}")
        if self.passive_force_units not in PASSIVE_FORCE_UNITS:
            raise ValueError(
                f"passive_force_units = {self.passive_force_units!r}: expected one of {PASSIVE_FORCE_UNITS}"
            )
        m = len(self.muscles)
        if m < 1 or len(self.paths) != m or len(self.moment_arms) != m:
            raise ValueError(
                f"{m} muscles, {len(self.paths)} paths, {len(self.moment_arms)} moment arms: "
                "expected one of each per muscle, at least one muscle"
            )

    @property
    def size(self) -> int:
        """Number of muscles M."""
        return len(self.muscles)

    @property
    def state_count(self) -> int:
        return 2 + 3 * self.size

    def force_index(self, i: int) -> int:
        return 2 + i

    def velocity_index(self, i: int) -> int:
        return 2 + self.size + i

    def activation_index(self, i: int) -> int:
        return 2 + 2 * self.size + i

    def with_hand_mass(self, hand_mass: float) -> "Model":
        return replace(self, limb=replace(self.limb, hand_mass=hand_mass))

    def with_geometry(self, geometry: str) -> "Model":
        return replace(self, geometry=geometry)

    def moment_arm(self, i: int, theta: float) -> float:
        """r_i(θ) in m: the separate fit ((4.2)/(4.3) for the thesis's groups), or with
        ``geometry = "consistent"`` or no separate fit the path's slope dltm_i/dθ."""
        if self.geometry == "consistent" or self.moment_arms[i] is None:
            return self.paths[i].d_theta(theta)
        return self.moment_arms[i](theta)

    def passive_scale(self, i: int) -> float:
        """Factor of Fpe(l̃): 1 N (asys.m) or Fo (the text's normalised reading)."""
        return self.muscles[i].max_force if self.passive_force_units == "max_isometric_force" else 1.0

    def sensor_matrix(self) -> np.ndarray:
        """C of model.md's table, generalised per muscle ((2 + 3M) × (2 + 3M)), y = C x: angle,
        velocity, then the M tendon organs, the M spindles and the M Renshaw cells.

        The spindle rows take the moment arm at θ = 0 of this model's geometry: with
        ``geometry = "consistent"`` that is the consistent r(0) = dltm/dθ(0), not (4.2)/(4.3).
        """
        n, m = self.state_count, self.size
        c = np.zeros((n, n))
        c[0, 0] = SENSOR_ANGLE_GAIN
        c[1, 1] = SENSOR_VELOCITY_GAIN
        for i, muscle in enumerate(self.muscles):
            force, velocity, activation = self.force_index(i), self.velocity_index(i), self.activation_index(i)
            c[2 + i, force] = 1.0 / SENSOR_FORCE
            c[2 + m + i, 0] = self.moment_arm(i, 0.0) / math.pi
            c[2 + m + i, force] = -1.0 / muscle.tendon_stiffness(SENSOR_FORCE)
            c[2 + m + i, velocity] = SENSOR_VELOCITY_GAIN
            c[2 + 2 * m + i, activation] = 1.0
        return c

    def fibre_length(self, i: int, theta: float, ft: float) -> float:
        """lm = ltm(θ) − lt(Ft)."""
        return self.paths[i](theta) - self.muscles[i].tendon_length(ft)

    def tendon_length_rate(self, i: int, x) -> float:
        """dlt/dt = dltm/dθ·θ̇ − l̇m, the quantity the slack guard looks at."""
        return self.paths[i].d_theta(x[0]) * x[1] - x[self.velocity_index(i)]

    def fibre_force(self, i: int, lm: float, lm_dot: float, a: float) -> float:
        return self.muscles[i].fibre_force(lm, lm_dot, a, self.passive_scale(i))

    def rhs(self, x, u, slack=None) -> np.ndarray:
        """dx/dt for the state x, excitations u (one per muscle) and tendon modes (True =
        slack; default all taut)."""
        theta, theta_dot = x[0], x[1]
        dx = np.empty(self.state_count)
        torque = self.limb.gravity_moment(theta) + passive_moment(theta, theta_dot)
        for i, muscle in enumerate(self.muscles):
            force, velocity, activation = self.force_index(i), self.velocity_index(i), self.activation_index(i)
            ft, lm_dot, a = x[force], x[velocity], x[activation]
            torque -= self.moment_arm(i, theta) * ft
            if slack is not None and slack[i]:
                dx[force] = 0.0
            else:
                dx[force] = muscle.tendon_stiffness(ft) * self.tendon_length_rate(i, x)
            lm = self.fibre_length(i, theta, ft)
            dx[velocity] = (ft - self.fibre_force(i, lm, lm_dot, a)) / muscle.mass
            dx[activation] = muscle.activation_rate(a, u[i])
        dx[0] = theta_dot
        dx[1] = torque / self.limb.joint_inertia
        return dx

    def energy(self, x) -> float:
        """Mechanical energy in J: the arm's kinetic energy, the potentials of gravity and of the
        ligaments' elastic moment, and per muscle the fibre mass's kinetic energy and the energies
        stored in the tendon and the parallel elastic element."""
        theta, theta_dot = x[0], x[1]
        total = (
            0.5 * self.limb.joint_inertia * theta_dot**2
            + self.limb.gravity_energy(theta)
            + ligament_energy(theta)
        )
        for i, muscle in enumerate(self.muscles):
            ft, lm_dot = x[self.force_index(i)], x[self.velocity_index(i)]
            total += (
                0.5 * muscle.mass * lm_dot**2
                + muscle.tendon_energy(ft)
                + self.passive_scale(i) * muscle.passive_energy(self.fibre_length(i, theta, ft))
            )
        return total

    def power_terms(self, x, u, slack=None) -> dict[str, float]:
        """The terms of dE/dt (``energy``), in W; they sum to it exactly.

        - joint_damping, fibre_damping: −0.7 θ̇², −Σ Bm l̇m² (never positive);
        - active: −Σ Fact l̇m, the contractile elements' work;
        - geometry: Σ Ft (dltm/dθ − r) θ̇, the work a moment arm that is not its path's slope
          creates from nothing (zero with ``geometry = "consistent"``);
        - slack: Σ over slack tendons of (Fpe − Ft)·(dltm/dθ θ̇ − l̇m): a slack tendon holds Ft
          while the fibre length follows the path, not the fibre velocity state.
        """
        theta, theta_dot = x[0], x[1]
        terms = dict.fromkeys(("joint_damping", "fibre_damping", "active", "geometry", "slack"), 0.0)
        terms["joint_damping"] = -JOINT_DAMPING * theta_dot**2
        for i, muscle in enumerate(self.muscles):
            ft, lm_dot, a = x[self.force_index(i)], x[self.velocity_index(i)], x[self.activation_index(i)]
            lm = self.fibre_length(i, theta, ft)
            terms["fibre_damping"] -= muscle.viscosity * lm_dot**2
            terms["active"] -= muscle.active_force(lm, lm_dot, a) * lm_dot
            mismatch = self.paths[i].d_theta(theta) - self.moment_arm(i, theta)
            terms["geometry"] += ft * mismatch * theta_dot
            if slack is not None and slack[i]:
                passive = self.passive_scale(i) * passive_force(lm / muscle.optimal_length)
                terms["slack"] += (passive - ft) * self.tendon_length_rate(i, x)
        return terms

    def state_scale(self) -> np.ndarray:
        """Size of each state: 1 rad, 1 rad/s, Fo, vmax, 1 (activation)."""
        fo = [m.max_force for m in self.muscles]
        vmax = [m.max_velocity for m in self.muscles]
        return np.array([1.0, 1.0, *fo, *vmax, *([1.0] * self.size)])

    def jacobian(self, x, u, step: float = 1e-6) -> np.ndarray:
        """∂f/∂x at (x, u), tendons taut, by central differences of ``rhs``.

        The step of state j is ``step`` times its size (``state_scale``): truncation error of
        order step² and rounding of order eps/step, relative to the entries, ~1e-10 at 1e-6.
        """
        x = np.asarray(x, dtype=float)
        n = x.size
        a = np.empty((n, n))
        for j, h in enumerate(step * self.state_scale()):
            e = np.zeros(n)
            e[j] = h
            a[:, j] = (self.rhs(x + e, u) - self.rhs(x - e, u)) / (2.0 * h)
        return a

    def rest_state(self, theta: float, forces, activations) -> np.ndarray:
        """The state at rest (θ̇ = l̇m = 0) with the given tendon forces and activations."""
        return np.array([theta, 0.0, *forces, *([0.0] * self.size), *activations])

    def held_force(self, i: int, theta: float, a: float) -> float:
        """The tendon force Ft at which fibre i is in force balance at rest, Ft = Fm(lm, 0, a)
        with lm = ltm(θ) − lt(Ft). Ft − Fm grows with Ft (a stiffer tendon lengthens, the fibre
        shortens), so it has one root, between 0 and Fpe(l̃ at Ft = 0) + a Fo."""
        muscle = self.muscles[i]

        def balance(ft):
            return ft - self.fibre_force(i, self.fibre_length(i, theta, ft), 0.0, a)

        if balance(0.0) >= 0.0:
            return 0.0
        upper = -balance(0.0) + a * muscle.max_force
        return brentq(balance, 0.0, upper, xtol=1e-13, rtol=1e-15)

    def held_torque(self, theta: float, forces) -> float:
        """Net moment on the arm at rest at θ with the given tendon forces."""
        total = self.limb.gravity_moment(theta) + passive_moment(theta, 0.0)
        for i, ft in enumerate(forces):
            total -= self.moment_arm(i, theta) * ft
        return total

    def static_equilibria(self, activation, margin: float = 0.3, points: int = 3001) -> list[np.ndarray]:
        """Every state at rest (θ̇ = l̇m = 0) with the given activations in which the arm is
        held: roots of the torque balance with each fibre in force balance (``held_force``),
        bracketed on ``points`` angles, refined by brentq.

        The search covers the joint range widened by ``margin`` on both sides: the ligaments
        (Mp) hold the arm beyond θmin against a strong flexor; 0.3 rad past either end they
        push with over 18 000 N m.
        """

        def forces(theta):
            return [self.held_force(i, theta, a) for i, a in enumerate(activation)]

        def torque(theta):
            return self.held_torque(theta, forces(theta))

        grid = np.linspace(THETA_MIN - margin, THETA_MAX + margin, points)
        values = [torque(theta) for theta in grid]
        roots = []
        for k in range(points - 1):
            if values[k] == 0.0:
                roots.append(grid[k])
            elif values[k] * values[k + 1] < 0.0:
                roots.append(brentq(torque, grid[k], grid[k + 1], xtol=1e-14, rtol=1e-15))
        return [self.rest_state(theta, forces(theta), activation) for theta in roots]

    def tendon_length_acceleration(self, i: int, x, u) -> float:
        """d/dt (dltm/dθ·θ̇ − l̇m), independent of the tendon modes."""
        dx = self.rhs(x, u)
        path = self.paths[i]
        return path.d2_theta(x[0]) * x[1] ** 2 + path.d_theta(x[0]) * dx[1] - dx[self.velocity_index(i)]

    def initial_slack(self, i: int, x, u) -> bool:
        """Mode of tendon i at the start of an integration.

        Slack if it is already stretched less than its slack length while
        shortening. On the boundary (Ft = 0 and not moving) the sign of the
        length acceleration decides, so that a tendon about to shorten starts
        slack instead of going into compression.
        """
        ft = x[self.force_index(i)]
        if ft > 0.0:
            return False
        rate = self.tendon_length_rate(i, x)
        if rate != 0.0:
            return bool(rate < 0.0)
        return bool(ft < 0.0 or self.tendon_length_acceleration(i, x, u) < 0.0)

    def operating_point(self) -> tuple[np.ndarray, np.ndarray]:
        """Nominal point (6.29)–(6.31) at θ = 0: returns (xn, un).

        θ̇ = l̇m = 0, a2 = u2 = 0. The triceps force balance Ft2 = Fpe(l̃2) is a
        scalar equation in Ft2; the torque balance then gives Ft1, the biceps force
        balance a1 and the activation equilibrium u1. (The thesis's two groups only;
        muscle_set_reference.py has the rule for any set.)
        """
        if self.size != 2:
            raise ValueError(f"the thesis's operating point needs its two groups, not {self.size} muscles")
        biceps, triceps = self.muscles

        def triceps_balance(ft2):
            lm2 = self.fibre_length(1, 0.0, ft2)
            return ft2 - passive_force(lm2 / triceps.optimal_length) * self.passive_scale(1)

        ft2 = brentq(triceps_balance, 0.0, triceps.critical_force, xtol=1e-15, rtol=1e-15)
        moment = self.limb.gravity_moment(0.0) + passive_moment(0.0, 0.0)
        ft1 = (moment - self.moment_arm(1, 0.0) * ft2) / self.moment_arm(0, 0.0)
        l1 = self.fibre_length(0, 0.0, ft1) / biceps.optimal_length
        a1 = (ft1 - passive_force(l1) * self.passive_scale(0)) / (biceps.max_force * force_length(l1))
        u1 = biceps.equilibrium_excitation(a1)
        return np.array([0.0, 0.0, ft1, ft2, 0.0, 0.0, a1, 0.0]), np.array([u1, 0.0])


#: A taut tendon turns slack when Ft falls below −SLACK_FORCE·Fo (``_mode_events``): far below
#: the integration's own error in Ft (atol 1e-8 N at rtol 1e-10), 2e-10 N for the thesis's groups.
SLACK_FORCE = 1e-13


@dataclass(frozen=True)
class Piece:
    """One smooth stretch of a trajectory, between two mode or input switches."""

    t0: float
    t1: float
    solution: object  # scipy OdeSolution
    slack: tuple[bool, ...]  # per muscle, True = slack
    excitation: tuple[float, ...] | Callable[[float], tuple[float, ...]]  # per muscle, or u(t)

    def excitation_at(self, t: float) -> tuple[float, ...]:
        """The excitations at the time t inside the piece."""
        return _excitation_function(self.excitation)(t)


class Trajectory:
    """Piecewise dense solution of the hybrid system."""

    def __init__(self, model: Model, pieces: list[Piece]):
        self.model = model
        self.pieces = pieces

    @property
    def switches(self) -> list[tuple[float, tuple[bool, ...]]]:
        """(time, new modes) at each piece start."""
        return [(p.t0, p.slack) for p in self.pieces]

    def _piece_index(self, t: np.ndarray) -> np.ndarray:
        starts = np.array([p.t0 for p in self.pieces])
        return np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(self.pieces) - 1)

    def states(self, t) -> np.ndarray:
        """States at the times t, shape (len(t), 2 + 3M)."""
        t = np.asarray(t, dtype=float)
        index = self._piece_index(t)
        out = np.empty((t.size, self.model.state_count))
        for k, piece in enumerate(self.pieces):
            mask = index == k
            if np.any(mask):
                out[mask] = piece.solution(t[mask]).T
        return out

    def integrate(self, integrand, t0: float, t1: float, max_step: float = 2e-4) -> float:
        """∫ integrand(x, u, slack) dt from t0 to t1.

        Gauss–Legendre, 8 nodes on each stretch of at most ``max_step`` inside a piece (the
        integrand is smooth there; the pieces' ends are where it may kink): error of order
        (max_step·ω)^16 for the fastest motion ω, 900 rad/s for a stiff tendon, so negligible
        beside the dense output's own error.
        """
        nodes, weights = np.polynomial.legendre.leggauss(8)
        total = 0.0
        for piece in self.pieces:
            start, stop = max(piece.t0, t0), min(piece.t1, t1)
            if stop <= start:
                continue
            n = max(1, math.ceil((stop - start) / max_step))
            edges = np.linspace(start, stop, n + 1)
            half = 0.5 * np.diff(edges)
            times = (0.5 * (edges[:-1] + edges[1:])[:, None] + half[:, None] * nodes).ravel()
            states = piece.solution(times).T
            values = np.array(
                [integrand(x, piece.excitation_at(s), piece.slack) for s, x in zip(times, states)]
            )
            total += float(np.sum(values.reshape(n, 8) * weights * half[:, None]))
        return total

    def slack(self, t) -> np.ndarray:
        """Tendon modes at the times t, shape (len(t), M), True = slack."""
        index = self._piece_index(np.asarray(t, dtype=float))
        return np.array([self.pieces[k].slack for k in index], dtype=bool)

    def fibre_lengths(self, t) -> np.ndarray:
        x, model = self.states(t), self.model
        return np.array(
            [[model.fibre_length(i, s[0], s[model.force_index(i)]) for i in range(model.size)] for s in x]
        )

    def tendon_strains(self, t) -> np.ndarray:
        x, model = self.states(t), self.model
        return np.array(
            [[m.tendon_strain(s[model.force_index(i)]) for i, m in enumerate(model.muscles)] for s in x]
        )


def _mode_events(model: Model, slack: tuple[bool, ...]):
    """Terminal events that end the current tendon modes.

    Taut tendon: Ft crossing zero downward (same sign as lt(Ft) − lts, and
    better conditioned; while taut, a falling Ft means a shortening tendon).
    Slack tendon: dltm/dθ·θ̇ − l̇m crossing zero upward.

    A tendon at rest exactly at its slack length (Ft = 0 with no passive force, as a set's
    idle extensor is at its operating point) is on both boundaries at once, and rounding
    noise would switch it back and forth without time advancing. So a taut tendon turns
    slack only below −SLACK_FORCE·Fo (a pull it cannot give; from there its restoring
    dynamics keep it taut), and a function value of exactly zero counts as not yet crossed
    (solve_ivp fires an event whose function stays at zero).
    """
    events = []
    for i in range(model.size):
        if slack[i]:
            def event(t, x, i=i):
                return model.tendon_length_rate(i, x) or -math.ulp(0.0)
            event.direction = 1.0
        else:
            def event(t, x, i=i):
                return (x[model.force_index(i)] + SLACK_FORCE * model.muscles[i].max_force) or math.ulp(0.0)
            event.direction = -1.0
        event.terminal = True
        events.append(event)
    return events


def _event_distance(model: Model, i: int, x, slack: bool) -> float:
    """How far muscle i's mode event is from firing, in units of its scale (Fo, vmax)."""
    muscle = model.muscles[i]
    if slack:
        return abs(model.tendon_length_rate(i, x)) / muscle.max_velocity
    return abs(x[model.force_index(i)] / muscle.max_force + SLACK_FORCE)


def _fired_events(model: Model, x, u, slack: tuple[bool, ...], t_events) -> set[int]:
    """The muscles whose mode ends at the state x where a terminal event stopped the solver.

    solve_ivp reports only the first of several events with the same root, as the two
    identical halves of a split muscle have: every other event as close to firing as a
    reported one (scaled by ``_event_distance``) and heading across fires with it.
    """
    fired = {i for i in range(model.size) if t_events[i].size}
    reach = max(_event_distance(model, i, x, slack[i]) for i in fired)
    for j in set(range(model.size)) - fired:
        if _event_distance(model, j, x, slack[j]) > reach:
            continue
        if slack[j]:
            heading = model.tendon_length_acceleration(j, x, u) > 0.0
        else:
            heading = model.tendon_length_rate(j, x) < 0.0
        if heading:
            fired.add(j)
    return fired


def _excitation_function(u) -> Callable[[float], tuple[float, ...]]:
    """A segment's excitations as a function of time: u itself if it is one, else constant."""
    return u if callable(u) else lambda t: u


def simulate(
    model: Model,
    x0,
    segments: list[tuple[float, tuple[float, ...]]],
    t_end: float,
    rtol: float = 1e-10,
    atol=None,
    method: str = "DOP853",
) -> Trajectory:
    """Integrate the hybrid system.

    ``segments`` lists (start time, (u1, ..., uM)) of piecewise-constant excitations,
    the first starting at the initial time; a segment's excitations may instead be a function
    u(t) -> (u1, ..., uM), smooth inside the segment (a planned movement's piecewise-linear
    excitations: one segment per piece). Each excitation switch and each
    tendon mode switch starts a new ``solve_ivp`` call. The default atol is rtol
    times 1 rad, 10 rad/s, 100 N, 1 m/s and 1 (activation).
    """
    m = model.size
    if atol is None:
        atol = rtol * np.array([1.0, 10.0, *([100.0] * m), *([1.0] * m), *([1.0] * m)])
    x = np.asarray(x0, dtype=float)
    t = segments[0][0]
    u0 = _excitation_function(segments[0][1])(t)
    slack = tuple(model.initial_slack(i, x, u0) for i in range(m))
    pieces: list[Piece] = []
    bounds = [s[0] for s in segments[1:]] + [t_end]
    for (_, u), t_stop in zip(segments, bounds):
        excitation = _excitation_function(u)
        while t < t_stop:
            result = solve_ivp(
                lambda s, y: model.rhs(y, excitation(s), slack),
                (t, t_stop),
                x,
                method=method,
                rtol=rtol,
                atol=atol,
                dense_output=True,
                events=_mode_events(model, slack),
            )
            if result.status < 0:
                raise RuntimeError(result.message)
            pieces.append(Piece(t, result.t[-1], result.sol, slack, u))
            t, x = result.t[-1], result.y[:, -1].copy()
            if result.status == 1:
                fired = _fired_events(model, x, excitation(t), slack, result.t_events)
                slack = tuple(not s if i in fired else s for i, s in enumerate(slack))
    return Trajectory(model, pieces)


SCENARIOS = {
    # name: (hand mass kg, θ0, [(start time, (u1, u2)), ...])
    "passive": (0.0, 0.0, [(0.0, (0.0, 0.0))]),
    "passive_5kg": (5.0, 0.0, [(0.0, (0.0, 0.0))]),
    "active": (0.0, math.pi / 2.0, [(0.0, (1.0, 0.0)), (0.1, (0.0, 0.0))]),
    "active_5kg": (5.0, math.pi / 2.0, [(0.0, (1.0, 0.0)), (0.1, (0.0, 0.0))]),
}
SCENARIO_DURATION = 3.0


def simulate_scenario(name: str, rtol: float = 1e-10, method: str = "DOP853") -> Trajectory:
    """One of the Chapter V scenarios: at rest, Ft = l̇m = a = 0, for 3 s."""
    hand_mass, theta0, segments = SCENARIOS[name]
    model = Model().with_hand_mass(hand_mass)
    x0 = np.zeros(8)
    x0[0] = theta0
    return simulate(model, x0, segments, SCENARIO_DURATION, rtol=rtol, method=method)
