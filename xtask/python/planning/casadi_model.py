"""The force–velocity model of tests/python/reference_model.py in CasADi symbols (issue 17, item 2).

The independent reference of the movement planner needs the plant's right-hand side as a
symbolic expression, with exact derivatives, so that IPOPT can be given the NLP without the
project's Rust Jacobians. ``reference_model`` is plain floats with if-branches; this module
writes the same equations again with ``casadi.if_else`` for the branches, taking only the
numbers (parameters, polynomial coefficients, tendon and passive-force constants) from it.

The state is reference_model's, x = [θ, θ̇, Ft_1..Ft_M, l̇m_1..l̇m_M, a_1..a_M], for any
``reference_model.Model`` (the forearm's two groups, or a muscle set of
muscle_set_reference.py). The slack guard enters as a rate σ_i ≥ 0 added to the tendon force
rate, dFt_i/dt = Kt(Ft_i)·(dltm_i/dθ·θ̇ − l̇m_i) + σ_i (the contract's complementarity form;
σ = 0 gives reference_model.Model.rhs with every tendon taut).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import casadi as ca

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "tests" / "python"))
import reference_model as rm  # noqa: E402


def polynomial(p: rm.Polynomial, theta):
    """p(φ(θ)) by Horner's rule in φ = 180 (π/2 − θ)/π degrees, as reference_model evaluates it."""
    phi = 180.0 * (math.pi / 2.0 - theta) / math.pi
    result = 0.0
    for c in reversed(p.coefficients):
        result = result * phi + c
    return result


def polynomial_slope(p: rm.Polynomial, theta):
    """dp/dθ = dp/dφ · dφ/dθ."""
    phi = 180.0 * (math.pi / 2.0 - theta) / math.pi
    result = 0.0
    for k in range(len(p.coefficients) - 1, 0, -1):
        result = result * phi + k * p.coefficients[k]
    return result * rm.DPHI_DTHETA


def tendon_length(muscle: rm.Muscle, ft):
    """lt(Ft): the logarithm below the critical force, the line above it (3.22)."""
    fo, lts = muscle.max_force, muscle.tendon_slack_length
    return ca.if_else(
        ft < muscle.critical_force,
        lts * (1.0 + ca.log1p(ft / (rm.TENDON_A * fo)) / rm.TENDON_B),
        lts * (1.0 + (ft / fo + rm.TENDON_OFFSET) / rm.TENDON_SLOPE),
    )


def tendon_stiffness(muscle: rm.Muscle, ft):
    """Kt(Ft) = dFt/dlt of the same two branches."""
    fo, lts = muscle.max_force, muscle.tendon_slack_length
    return ca.if_else(
        ft < muscle.critical_force,
        rm.TENDON_B * (ft + rm.TENDON_A * fo) / lts,
        rm.TENDON_SLOPE * fo / lts,
    )


def force_length(l_norm):
    """fl(l̃) = 1 − 4 (l̃ − 1)² on (0.5, 1.5), zero outside (A.1)."""
    inside = ca.logic_and(l_norm > 0.5, l_norm < 1.5)
    return ca.if_else(inside, 1.0 - 4.0 * (l_norm - 1.0) ** 2, 0.0)


def force_velocity(v_norm):
    """fv(ṽ) = 1 + arctan(1.5574 ṽ) (A.2)."""
    return 1.0 + ca.atan(rm.FV_SLOPE * v_norm)


def passive_force(l_norm):
    """Fpe(l̃) (3.25) in newtons: zero when not stretched, exponential, then linear from 1.4."""
    return ca.if_else(
        l_norm <= 1.0,
        0.0,
        ca.if_else(
            l_norm < rm.FPE_LINEAR_START,
            rm.FPE_SCALE * ca.expm1(rm.FPE_RATE * (l_norm - 1.0)),
            rm.FPE_LINEAR_SLOPE * l_norm - rm.FPE_LINEAR_OFFSET,
        ),
    )


def passive_moment(theta, theta_dot):
    """Mp(θ, θ̇) (4.15)."""
    return (
        10.0 * ca.exp(-25.0 * (theta + 3.0 * math.pi / 10.0))
        - ca.exp(-25.0 * (math.pi / 2.0 - theta))
        - rm.JOINT_DAMPING * theta_dot
    )


def moment_arm(model: rm.Model, i: int, theta):
    """r_i(θ): the separate fit, or the path's slope (consistent geometry or no fit)."""
    if model.geometry == "consistent" or model.moment_arms[i] is None:
        return polynomial_slope(model.paths[i], theta)
    return polynomial(model.moment_arms[i], theta)


def passive_scale(model: rm.Model, i: int) -> float:
    """The factor of Fpe: 1 N, or Fo for the normalised reading."""
    return model.muscles[i].max_force if model.passive_force_units == "max_isometric_force" else 1.0


def fibre_length(model: rm.Model, i: int, theta, ft):
    """lm = ltm(θ) − lt(Ft)."""
    return polynomial(model.paths[i], theta) - tendon_length(model.muscles[i], ft)


def rhs(model: rm.Model, x, u, sigma=None):
    """dx/dt as a CasADi column, for x (2 + 3M), u (M) and the slack rates σ (M, default 0)."""
    m = model.size
    theta, theta_dot = x[0], x[1]
    limb = model.limb
    gravity_arm = limb.mass * (limb.length - limb.com_from_distal) + limb.hand_mass * limb.length
    torque = limb.gravity * gravity_arm * ca.cos(theta) + passive_moment(theta, theta_dot)
    force_rates, accelerations, activation_rates = [], [], []
    for i, muscle in enumerate(model.muscles):
        ft, lm_dot, a = x[2 + i], x[2 + m + i], x[2 + 2 * m + i]
        torque -= moment_arm(model, i, theta) * ft
        length_rate = polynomial_slope(model.paths[i], theta) * theta_dot - lm_dot
        rate = tendon_stiffness(muscle, ft) * length_rate
        force_rates.append(rate if sigma is None else rate + sigma[i])
        lm = fibre_length(model, i, theta, ft)
        l_norm = lm / muscle.optimal_length
        fibre = (
            passive_force(l_norm) * passive_scale(model, i)
            + muscle.viscosity * lm_dot
            + a * muscle.max_force * force_length(l_norm) * force_velocity(lm_dot / muscle.max_velocity)
        )
        accelerations.append((ft - fibre) / muscle.mass)
        activation_rates.append((-(muscle.beta + (1.0 - muscle.beta) * u[i]) * a + u[i]) / muscle.tau)
    return ca.vertcat(theta_dot, torque / limb.joint_inertia, *force_rates, *accelerations, *activation_rates)


def rhs_function(model: rm.Model) -> ca.Function:
    """The CasADi function f(x, u, σ) -> dx/dt on SX symbols."""
    m = model.size
    x = ca.SX.sym("x", model.state_count)
    u = ca.SX.sym("u", m)
    sigma = ca.SX.sym("sigma", m)
    return ca.Function("f", [x, u, sigma], [rhs(model, x, u, sigma)], ["x", "u", "sigma"], ["dx"])


def fibre_lengths_function(model: rm.Model) -> ca.Function:
    """lm_i(θ, Ft_i) for all muscles, for the plan's fiber_length columns."""
    x = ca.SX.sym("x", model.state_count)
    lengths = [fibre_length(model, i, x[0], x[2 + i]) for i in range(model.size)]
    return ca.Function("lm", [x], [ca.vertcat(*lengths)])
