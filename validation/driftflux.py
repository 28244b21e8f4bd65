"""Analytic / drift-flux reference values for the mppicDenseFoam validation.

Every number the validation scripts and tests compare the solver against is
computed here, from the physics of Andrews & O'Rourke (1996) (equation numbers
[n] are the paper's) and the parameters of doc/scheme.md section 8.
Pure functions only; the ``__main__`` block prints a table of all values.
Run with ``/usr/bin/python3`` (needs numpy and scipy).

Conventions
-----------
* ``x`` points up, ``g`` is the magnitude of gravity (gravity is ``-g``).
* Velocities (``v``, ``u_G``, interface/front ``velocity``, characteristic
  speeds ``lambda``) are SIGNED, x-up: a falling particle has ``v < 0``.
* Names ending in ``speed`` or ``fall_speed`` that refer to a fall are
  POSITIVE downward magnitudes; ``terminal_velocity`` also returns the fall
  speed as a positive number (0.1 m/s for problems 5-9), as doc/scheme.md gives it.
* The slip ``w_k = u_G - v_k`` is positive for a settling particle.
* Species-indexed arrays keep the caller's order; internally the species are
  sorted by decreasing terminal velocity ("fastest first").
* The closed column has zero net volume flux: ``eps u_G + sum_k theta_k v_k = 0``.

Drift-flux equilibrium (no accelerations, no solids stress)
-----------------------------------------------------------
Particle species k:  ``0 = D_k w_k - (1/rho_s) dp/dx - g``
Gas:                 ``0 = -eps dp/dx - sum_k rho_s theta_k D_k w_k - eps rho_G g``
The particle equations give ``D_k w_k = Phi`` for every k (the same for all
species).  Putting ``dp/dx = rho_s (Phi - g)`` into the gas equation:

    Phi = eps g (1 - rho_G/rho_s)                       (exact)

independent of the drag law.  Hence each slip solves a *scalar* equation

    D_k(eps, w_k) w_k = eps g b,     b = 1 - rho_G/rho_s  (or b = 1 if
                                          ``keep_density_ratio`` is False)

with the drag function [6]
``D = 9 mu/(2 rho_s r^2) (eps^-n1 + Re^(2/3)/6 eps^-n2)``,
``Re = 2 rho_G w r / mu``, n1 = 2.65, n2 = 1.78.  Without the Re term
``w_k = eps^(1+n1) g b / D_s,k`` ([53], n = 1+n1 = 3.65); with it the slip
depends on its own Re, which is solved exactly per species by a bracketed root
search (no coupled nonlinear system is needed: the coupling between species
is only through ``eps`` and ``u_G``).  The volume balance then gives

    u_G = sum_j theta_j w_j,     v_k = u_G - w_k.

For one species ``v = -eps w`` and the flux is ``f(theta) = theta v``;
``f'(theta) = du_m ((2+n) theta - 1)`` without the Re term ([54]).

Kinematic waves (Kynch 1952, multi-species generalisation)
----------------------------------------------------------
Species continuity ``d theta_k/dt + d F_k/dx = 0`` with ``F_k = theta_k v_k``.
Across a discontinuity moving at ``s``: ``[theta_k (v_k - s)] = 0`` for each k
(Rankine-Hugoniot).  Characteristic speeds are the eigenvalues ``lambda_1 <
... < lambda_K`` of ``dF/dtheta``.

Top of the suspension (clear fluid above a homogeneous mixture), the
Lockett-Bassoon / Masliyah construction (``top_zones``): zone 0 = the initial
mixture; zone j (j = 1..K-1) = the mixture with the j fastest species
removed; zone K = clear fluid.  The interface between zone j-1 (below) and
zone j (above) is where species j (j-th fastest) ends, so its jump condition
with theta_j = 0 above gives

    s_j = v_j(zone j-1)      (it moves with the fastest species of the zone below)

and the compositions of zone j follow from the other species' jump conditions
``theta_i^j (v_i^j - s_j) = theta_i^(j-1) (v_i^(j-1) - s_j)``.  Each
interface is checked against the Lax entropy conditions for family j.
For a ternary (large/mid/small) mixture the interfaces are, from the bottom:
``s_1`` mid/large ("large top edge", fastest, lowest), ``s_2`` small/mid,
``s_3`` clear/small (slowest, highest) - the three Davies (1968) boundaries.

Bottom of the suspension (clear fluid below, ``bottom_waves``): the Riemann
problem from clear fluid (left, below) to the mixture (right, above) is a
sequence of K rarefaction fans; fan j adds species j on top of a zone holding
the j-1 fastest species.  Fan 1 starts at the free-fall foot of the fastest
species (``-terminal_velocity``).  Fan j follows the integral curve of the
largest eigenvalue of the j-species Jacobian; its lower end moves with the
tracer velocity of species j in zone j-1, its upper end with ``lambda_max``
of zone j.  Monotonicity of lambda along each curve (rarefaction admissible)
and the ordering of the fans are checked and reported.

doc/scheme.md section 8 numbers: reproduced or not
--------------------------------------------------
Reproduced (to the printed digits): terminal velocity 0.1 m/s; problem 5
c_m 29.58 / 29.52 m/s, period 0.06775 s, discrete periods 0.0695 s and
0.0682 s, damping 0.422 per period, limit 0.0678 s; problem 6 c_c 0.1183 m/s;
problem 7 0.09966 m/s and 0.0989 m/s; problem 8 du_m 0.0443 / 0.04424, A
0.929 / 0.823, B 0.512 / 0.529, C 0.300 / 0.0, static bed theta 0.696 at the
wall and its 0.35 level at 0.146 m; problem 9 large foot 0.40, clear/small
0.052, large top edge 0.155, small-only theta 0.130.

Notes and numbers that are NOT reproduced as stated:

* Problem 7: 0.09966 m/s is the slug velocity WITH the ``rho_G/rho_s``
  buoyancy kept (``eps^4.65 g (1-rho_G/rho_s)/D_s``); dropping it gives
  0.09976 m/s.  With the Re^(2/3) term (and the ratio kept) 0.09891 m/s.
* Problem 8: C reaches the wall at t = x0/v_inf = 5.005 s (5.000 s without
  the density ratio), i.e. not strictly "before 5 s"; at 5 s C is at 0.0005 m
  (ratio kept), which is 0.0 at the precision of doc/scheme.md 8.5.
* Problem 9, "small/mixture interface 0.022 m/s": no interface of the
  drift-flux solution moves at 0.022 m/s.  0.0221 m/s is the fall speed of
  the SMALL particles inside the initial mixture (|v_small(mixture)|,
  0.02212 with the ratio kept, 0.02214 without).  At the top the
  small-only/mixture interface moves with the LARGE particles of the mixture
  (0.155 m/s, the "large top edge"), because species flux continuity for the
  large species, absent above, forces s = v_large(mixture).  At the bottom the
  small particles' lower boundary is not a shock but a rarefaction fan (the
  characteristic speed increases upward): its mixture end rises at
  +0.0173 m/s (the analogue of corner B of problem 8) and its foot (small
  fraction -> 0) falls at 0.0689 m/s into a large-only zone of theta 0.0456,
  itself bounded below by the large-particle fan from 0.3996 m/s (foot) to
  0.2503 m/s.  (This fan structure was checked against a fine second-order
  finite-volume solution of the two-species conservation law: L1 difference
  6e-4 of the L1 norm at t = 1 s.)  ``small_in_mixture_fall_speed`` returns the 0.0221 value.
* Problem 10: the top-zone construction (Re^(2/3) term on) was checked for
  case A against a second-order finite-volume solution of the three-species
  conservation law (zones and interface positions agree at t = 10 s).  With
  the Re term the slips still decouple (D_k w_k = eps g b for each k), so the
  per-species scalar root solve is exact; fsolve is needed only for the zone
  compositions behind each interface.
* The paper's own statements that doc/scheme.md 8.6 flags (0.080 m/s, peak
  0.35 in problem 9) are not targets here.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Dict, List, Sequence, Tuple

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, fsolve

N1 = 2.65  # voidage exponent of the viscous drag term [6]
N2 = 1.78  # voidage exponent of the Re^(2/3) drag term [6]


# --------------------------------------------------------------------------
# Material parameters
# --------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class Medium:
    """Fluid/particle material and drag-law switches.

    rho_s: particle density [kg/m3]; rho_g: gas (liquid) density [kg/m3];
    mu: fluid viscosity [Pa s]; g: gravity magnitude [m/s2];
    re_term: include the Re^(2/3)/6 eps^-n2 term of [6];
    keep_density_ratio: keep the exact (1 - rho_G/rho_s) buoyancy factor
    (False drops rho_G/rho_s, as the paper's [53] does, "rho_s >> rho_G").
    """

    rho_s: float
    rho_g: float
    mu: float
    g: float
    re_term: bool = False
    keep_density_ratio: bool = True
    n1: float = N1
    n2: float = N2

    @property
    def buoyancy(self) -> float:
        """b = 1 - rho_G/rho_s (or 1 when the ratio is dropped)."""
        return 1.0 - self.rho_g / self.rho_s if self.keep_density_ratio else 1.0

    def with_(self, **changes) -> "Medium":
        """Copy with fields changed, e.g. ``PROBLEMS_5_9.with_(re_term=True)``."""
        return dataclasses.replace(self, **changes)


#: Problems 5-9 (table 1): gas 1 kg/m3, mu 2e-2, particles 1000 kg/m3, g 9.
PROBLEMS_5_9 = Medium(rho_s=1000.0, rho_g=1.0, mu=2.0e-2, g=9.0)
#: Problem 10 (Davies 1968): kerosene 800 kg/m3, mu 1.9e-3, glass 2930, g 9.81,
#: Re^(2/3) drag term on.
PROBLEM_10 = Medium(rho_s=2930.0, rho_g=800.0, mu=1.9e-3, g=9.81, re_term=True)

R_SMALL_5_9 = 1.0e-3  # particle radius of problems 5-9 [m]
R_LARGE_9 = 2.0e-3  # large radius of problem 9 [m]
#: Problem 10 radii [m] (smallest size of each grade: d_min 110, 220, 420 um),
#: order small, mid, large.
RADII_10 = (55.0e-6, 110.0e-6, 210.0e-6)
#: Table 7: volume fractions (small, mid, large) per Davies case.
DAVIES_CASES: Dict[str, Tuple[float, float, float]] = {
    "A": (0.06, 0.09, 0.10),
    "B": (0.06, 0.09, 0.20),
    "C": (0.12, 0.09, 0.20),
    "D": (0.12, 0.17, 0.20),
}


# --------------------------------------------------------------------------
# Drag and slip
# --------------------------------------------------------------------------
def stokes_rate(r: float, medium: Medium) -> float:
    """Stokes drag rate D_s = 9 mu/(2 rho_s r^2) [1/s] (1/D_s = Stokes time)."""
    return 9.0 * medium.mu / (2.0 * medium.rho_s * r * r)


def reynolds(r: float, slip: float, medium: Medium) -> float:
    """Particle Reynolds number Re = 2 rho_G |u_G - v| r / mu of [6]."""
    return 2.0 * medium.rho_g * abs(slip) * r / medium.mu


def drag_function(r: float, eps: float, slip: float, medium: Medium) -> float:
    """Drag function D of [6] [1/s]: D_s (eps^-n1 + [Re^(2/3)/6] eps^-n2)."""
    d = eps ** (-medium.n1)
    if medium.re_term:
        d += reynolds(r, slip, medium) ** (2.0 / 3.0) / 6.0 * eps ** (-medium.n2)
    return stokes_rate(r, medium) * d


def _re_coef(r: float, medium: Medium) -> float:
    """c with Re^(2/3)/6 = c w^(2/3)."""
    return (2.0 * medium.rho_g * r / medium.mu) ** (2.0 / 3.0) / 6.0


def slip_velocity(r: float, eps: float, medium: Medium) -> float:
    """Equilibrium slip w = u_G - v > 0 of a particle of radius r at voidage eps.

    Solves D(eps, w) w = eps g b exactly (see module docstring).  Without the
    Re term this is eps^(1+n1) g b / D_s.
    """
    if not 0.0 < eps <= 1.0:
        raise ValueError("eps must be in (0, 1]")
    ds = stokes_rate(r, medium)
    rhs = eps * medium.g * medium.buoyancy
    w0 = rhs / (ds * eps ** (-medium.n1))  # Stokes-regime slip (upper bound)
    if not medium.re_term:
        return w0
    c = _re_coef(r, medium)

    def h(w):
        return ds * w * (eps ** (-medium.n1) + c * w ** (2.0 / 3.0) * eps ** (-medium.n2)) - rhs

    return brentq(h, 0.0, w0, xtol=1e-300, rtol=4.0 * np.finfo(float).eps, maxiter=200)


def slip_derivative(r: float, eps: float, medium: Medium) -> float:
    """dw/deps of the equilibrium slip (implicit differentiation of the slip equation)."""
    w = slip_velocity(r, eps, medium)
    if not medium.re_term:
        return (1.0 + medium.n1) * w / eps
    ds = stokes_rate(r, medium)
    c = _re_coef(r, medium)
    w23 = w ** (2.0 / 3.0)
    h_w = ds * (eps ** (-medium.n1) + (5.0 / 3.0) * c * w23 * eps ** (-medium.n2))
    h_e = ds * w * (-medium.n1 * eps ** (-medium.n1 - 1.0)
                    - medium.n2 * c * w23 * eps ** (-medium.n2 - 1.0)) - medium.g * medium.buoyancy
    return -h_e / h_w


def terminal_velocity(r: float = R_SMALL_5_9, medium: Medium = PROBLEMS_5_9) -> float:
    """Free-fall (single particle, eps = 1) fall speed, POSITIVE [m/s].

    Problems 5-9: 0.1 m/s with the density ratio dropped, 0.0999 kept.
    """
    return slip_velocity(r, 1.0, medium)


# --------------------------------------------------------------------------
# Multi-species equilibrium velocities, fluxes, Jacobian
# --------------------------------------------------------------------------
def _arr(theta) -> np.ndarray:
    t = np.atleast_1d(np.asarray(theta, dtype=float))
    if t.ndim != 1:
        raise ValueError("theta must be 1-D (one entry per species)")
    return t


def species_state(theta: Sequence[float], radii: Sequence[float],
                  medium: Medium) -> Tuple[np.ndarray, float, np.ndarray]:
    """(v, u_G, w): signed particle velocities v_k, gas velocity u_G and slips w_k.

    Zero net volume flux: u_G = sum theta_j w_j, v_k = u_G - w_k.  Valid also
    for theta_k = 0 (then v_k is the velocity of a tracer of species k).
    """
    th = _arr(theta)
    eps = 1.0 - th.sum()
    w = np.array([slip_velocity(rk, eps, medium) for rk in radii])
    u_g = float(np.dot(th, w))
    return u_g - w, u_g, w


def species_velocities(theta, radii, medium: Medium) -> np.ndarray:
    """Signed particle velocities v_k [m/s] at composition theta (x up)."""
    return species_state(theta, radii, medium)[0]


def gas_velocity(theta, radii, medium: Medium) -> float:
    """Signed gas velocity u_G [m/s] (upward, > 0, in a settling suspension)."""
    return species_state(theta, radii, medium)[1]


def species_fluxes(theta, radii, medium: Medium) -> np.ndarray:
    """Volume fluxes F_k = theta_k v_k [m/s] (signed)."""
    return _arr(theta) * species_velocities(theta, radii, medium)


def flux_jacobian(theta, radii, medium: Medium) -> np.ndarray:
    """Exact Jacobian dF_k/dtheta_m of the species fluxes.

    dF_k/dtheta_m = delta_km v_k + theta_k (w_m - sum_j theta_j w'_j + w'_k),
    w' = dw/deps.
    """
    th = _arr(theta)
    eps = 1.0 - th.sum()
    v, _, w = species_state(th, radii, medium)
    wp = np.array([slip_derivative(rk, eps, medium) for rk in radii])
    s = np.dot(th, wp)
    jac = th[:, None] * (w[None, :] - s + wp[:, None])
    jac[np.diag_indices_from(jac)] += v
    return jac


def characteristic_speeds(theta, radii, medium: Medium) -> np.ndarray:
    """Characteristic speeds lambda_1 < ... < lambda_K (eigenvalues of dF/dtheta).

    Raises if the system is not hyperbolic (complex eigenvalues) there.
    """
    lam = np.linalg.eigvals(flux_jacobian(theta, radii, medium))
    if np.max(np.abs(lam.imag)) > 1e-12 * max(1.0, np.max(np.abs(lam.real))):
        raise ValueError("complex characteristic speeds: not hyperbolic")
    return np.sort(lam.real)


# --------------------------------------------------------------------------
# Single species (problems 7, 8)
# --------------------------------------------------------------------------
def mono_velocity(theta: float, r: float = R_SMALL_5_9, medium: Medium = PROBLEMS_5_9) -> float:
    """Signed particle velocity v(theta) = -eps w(eps) of a monodisperse suspension."""
    eps = 1.0 - theta
    return -eps * slip_velocity(r, eps, medium)


def mono_flux(theta: float, r: float = R_SMALL_5_9, medium: Medium = PROBLEMS_5_9) -> float:
    """Kynch flux f(theta) = theta v(theta) [m/s] (negative: downward)."""
    return theta * mono_velocity(theta, r, medium)


def mono_char_speed(theta: float, r: float = R_SMALL_5_9, medium: Medium = PROBLEMS_5_9) -> float:
    """Exact characteristic speed f'(theta) = -(eps - theta) w + theta eps w'.

    Without the Re term this is du_m ((2+n) theta - 1), n = 1+n1 ([54]).
    """
    eps = 1.0 - theta
    return (-(eps - theta) * slip_velocity(r, eps, medium)
            + theta * eps * slip_derivative(r, eps, medium))


def mixture_slip(theta: float, r: float = R_SMALL_5_9, medium: Medium = PROBLEMS_5_9) -> float:
    """Mixture separation velocity du_m = u_G - u_s = w(eps) of [53] (positive).

    Problem 8 (theta 0.2): 0.04429 with the density ratio dropped, 0.04424 kept.
    """
    return slip_velocity(r, 1.0 - theta, medium)


def slug_fall_speed(theta0: float = 5.22e-4, r: float = R_SMALL_5_9,
                    medium: Medium = PROBLEMS_5_9) -> float:
    """Fall speed (positive) of a uniform slug's top edge = -v(theta0).

    The top edge is a shock between theta = 0 above and theta0 below; its
    speed f(theta0)/theta0 is the particle velocity in the slug.
    Problem 7: 0.09966 (no Re term, ratio kept), 0.09891 with the Re term.
    """
    return -mono_velocity(theta0, r, medium)


def _mono_fan_theta(xi: float, theta0: float, r: float, medium: Medium) -> float:
    """Inverse of f' on [0, theta0]: theta with f'(theta) = xi (xi in the fan)."""
    lo, hi = mono_char_speed(0.0, r, medium), mono_char_speed(theta0, r, medium)
    if xi <= lo:
        return 0.0
    if xi >= hi:
        return theta0
    return brentq(lambda th: mono_char_speed(th, r, medium) - xi, 0.0, theta0,
                  xtol=1e-15, rtol=1e-14)


@dataclasses.dataclass(frozen=True)
class SedimentationFronts:
    """Problem 8 front positions/velocities at one time (signed velocities, x up).

    A: top edge (shock theta0 | 0); B: theta0 end of the lower fan; C: foot of
    the lower fan (theta -> 0), clamped at the bottom wall.
    """

    t: float
    x_a: float
    x_b: float
    x_c: float
    velocity_a: float
    velocity_b: float
    velocity_c: float
    t_c_wall: float  # time C reaches the bottom wall
    t_a_meets_b: float  # time the top shock meets the fan corner B
    valid: bool  # t <= min(t_c_wall, t_a_meets_b): profile formula valid


def sedimentation_fronts(t: float, theta0: float = 0.2, x_lo: float = 0.5, x_hi: float = 1.0,
                         r: float = R_SMALL_5_9, medium: Medium = PROBLEMS_5_9,
                         x_wall: float = 0.0) -> SedimentationFronts:
    """Kynch/characteristics solution [54] for a slug theta0 on [x_lo, x_hi].

    A(t) = x_hi + v(theta0) t (shock speed f(theta0)/theta0 = v(theta0));
    B(t) = x_lo + f'(theta0) t; C(t) = max(x_wall, x_lo + f'(0) t), f'(0) = -v_inf.
    A and B are the formula positions (meaningful while ``valid``).
    Problem 8: A 0.929/0.823, B 0.512/0.529, C 0.300/0.0 at 2/5 s.
    """
    va = mono_velocity(theta0, r, medium)
    vb = mono_char_speed(theta0, r, medium)
    vc = mono_char_speed(0.0, r, medium)
    t_c = (x_lo - x_wall) / (-vc)
    t_ab = (x_hi - x_lo) / (vb - va) if vb > va else math.inf
    return SedimentationFronts(
        t=t, x_a=x_hi + va * t, x_b=x_lo + vb * t, x_c=max(x_wall, x_lo + vc * t),
        velocity_a=va, velocity_b=vb, velocity_c=vc, t_c_wall=t_c, t_a_meets_b=t_ab,
        valid=t <= min(t_c, t_ab) * (1.0 + 1e-12))


def sedimentation_profile(x, t: float, theta0: float = 0.2, x_lo: float = 0.5,
                          x_hi: float = 1.0, r: float = R_SMALL_5_9,
                          medium: Medium = PROBLEMS_5_9, check: bool = True) -> np.ndarray:
    """theta(x, t) of problem 8 (drift flux, no solids stress).

    0 below C, the rarefaction fan theta = (f')^-1((x - x_lo)/t) between C and
    B (exact f', not the linearised [52]), theta0 between B and A, 0 above A.
    Valid while C has not reached the wall and A has not met B (raises
    ValueError otherwise unless ``check`` is False).
    """
    fr = sedimentation_fronts(t, theta0, x_lo, x_hi, r, medium)
    if check and not fr.valid:
        raise ValueError(f"t = {t} beyond validity ({min(fr.t_c_wall, fr.t_a_meets_b):.4g} s)")
    xs = np.atleast_1d(np.asarray(x, dtype=float))
    out = np.zeros_like(xs)
    for i, xi in enumerate(xs):
        if xi > fr.x_a:
            out[i] = 0.0
        elif xi >= fr.x_b:
            out[i] = theta0
        elif t > 0.0:
            out[i] = _mono_fan_theta((xi - x_lo) / t, theta0, r, medium)
    return out if np.ndim(x) else float(out[0])


def bed_height(total_volume: float = 0.1, theta_bed: float = 0.7) -> float:
    """Mass-balance bed height H = V/theta_bed [m] (V per unit area, m3/m2).

    Problem 8: V = 0.2 * 0.5 = 0.1 m3/m2; 0.1429 m at theta_cp = 0.7.
    """
    return total_volume / theta_bed


# Static bed under the solids stress [7] (final state of problem 8) ---------
def static_bed_wall_theta(total_volume: float = 0.1, p_s: float = 5.0, theta_cp: float = 0.7,
                          medium: Medium = PROBLEMS_5_9) -> float:
    """Volume fraction at the bottom wall of a bed at rest.

    At rest dp/dx = -rho_G g and d tau/dx = -theta (rho_s - rho_G) g (rho_G
    dropped if keep_density_ratio is False), so tau at the wall carries the
    bed's buoyant weight: tau_w = rho_s b g V, tau = P_s theta/(theta_cp - theta).
    Problem 8: 0.6961.
    """
    tau_w = medium.rho_s * medium.buoyancy * medium.g * total_volume
    q = tau_w / p_s
    return theta_cp * q / (1.0 + q)


def _bed_primitive(theta: float, theta_cp: float) -> float:
    a = theta_cp
    return math.log(theta / (a - theta)) / (a * a) + 1.0 / (a * (a - theta))


def static_bed_level_height(theta_level: float = 0.35, total_volume: float = 0.1,
                            p_s: float = 5.0, theta_cp: float = 0.7,
                            medium: Medium = PROBLEMS_5_9) -> float:
    """Height [m] where a bed at rest has volume fraction theta_level.

    Solves d theta/dx = -k theta (theta_cp - theta)^2, k = rho_s b g/(P_s theta_cp),
    exactly (partial fractions) from the wall value.  The tail above the bed
    decays like exp(-k theta_cp^2 x); the column height does not matter.
    Problem 8: 0.146 m for the 0.35 level.
    """
    k = medium.rho_s * medium.buoyancy * medium.g / (p_s * theta_cp)
    tw = static_bed_wall_theta(total_volume, p_s, theta_cp, medium)
    if not 0.0 < theta_level < tw:
        raise ValueError("theta_level must be in (0, wall theta)")
    return (_bed_primitive(tw, theta_cp) - _bed_primitive(theta_level, theta_cp)) / k


def static_bed_profile(x, total_volume: float = 0.1, p_s: float = 5.0, theta_cp: float = 0.7,
                       medium: Medium = PROBLEMS_5_9) -> np.ndarray:
    """theta(x) of a bed at rest on the wall x = 0 (inverse of static_bed_level_height)."""
    k = medium.rho_s * medium.buoyancy * medium.g / (p_s * theta_cp)
    tw = static_bed_wall_theta(total_volume, p_s, theta_cp, medium)
    fw = _bed_primitive(tw, theta_cp)
    xs = np.atleast_1d(np.asarray(x, dtype=float))
    out = np.empty_like(xs)
    for i, xi in enumerate(xs):
        target = fw - k * max(xi, 0.0)
        # F is increasing in theta, F -> -inf as theta -> 0
        lo = tw
        while _bed_primitive(lo, theta_cp) > target:
            lo *= 0.5
            if lo < 1e-300:
                break
        out[i] = 0.0 if lo < 1e-300 else brentq(
            lambda th: _bed_primitive(th, theta_cp) - target, lo, tw, xtol=1e-16, rtol=1e-14)
    return out if np.ndim(x) else float(out[0])


# --------------------------------------------------------------------------
# Multi-species zones at the top of the suspension (problems 9, 10)
# --------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class Interface:
    """A kinematic shock at the top of the suspension.

    removed: caller's index of the species that ends at this interface
    (present below, absent above); below/above: zone indices;
    velocity: signed speed s (x up); fall_speed = -s;
    lax: Lax entropy conditions hold; rh_residual: max |[theta_k (v_k - s)]|.
    """

    removed: int
    below: int
    above: int
    velocity: float
    fall_speed: float
    lax: bool
    rh_residual: float


@dataclasses.dataclass(frozen=True)
class TopZones:
    """Result of ``top_zones``.

    zones[j]: composition (caller's species order) of zone j, j = 0..K
    (zone 0 = initial mixture, zone K = clear fluid); velocities[j]: species
    velocities in zone j (tracer values for absent species);
    interfaces[j-1]: interface between zone j-1 and zone j (j = 1..K),
    lowest (fastest) first; order: caller's species indices, fastest first.
    """

    zones: Tuple[np.ndarray, ...]
    velocities: Tuple[np.ndarray, ...]
    interfaces: Tuple[Interface, ...]
    order: Tuple[int, ...]

    @property
    def ordered(self) -> bool:
        """Interfaces ordered s_1 < s_2 < ... < s_K (zones do not overlap)."""
        s = [i.velocity for i in self.interfaces]
        return all(a < b for a, b in zip(s, s[1:]))


def _order_fastest_first(radii, medium) -> List[int]:
    vt = [terminal_velocity(rk, medium) for rk in radii]
    return sorted(range(len(radii)), key=lambda k: -vt[k])


def _lax_ok(family: int, s: float, left, right, radii, medium) -> bool:
    """Lax conditions for a family-``family`` (1-based) shock, left = below."""
    lam_l = characteristic_speeds(left, radii, medium)
    lam_r = characteristic_speeds(right, radii, medium)
    j = family - 1
    tol = 1e-12
    ok = lam_r[j] < s + tol and s < lam_l[j] + tol
    if j > 0:
        ok = ok and lam_l[j - 1] < s + tol
    if j + 1 < len(lam_r):
        ok = ok and s < lam_r[j + 1] + tol
    return bool(ok)


def top_zones(theta0: Sequence[float], radii: Sequence[float],
              medium: Medium = PROBLEMS_5_9) -> TopZones:
    """Zones and interfaces at the top of an initially homogeneous suspension.

    See the module docstring: interface j (between zone j-1 below and zone j
    above) removes the j-th fastest species and moves at
    s_j = v_j(zone j-1); zone j's composition solves the jump conditions
    theta_i^j (v_i^j - s_j) = theta_i^(j-1) (v_i^(j-1) - s_j) for the
    remaining species (fsolve started from zone j-1).
    Problem 9: s = -0.155, -0.052 m/s, small-only zone theta 0.130.
    """
    th0 = _arr(theta0)
    if len(th0) != len(radii):
        raise ValueError("theta0 and radii differ in length")
    order = _order_fastest_first(radii, medium)
    zones = [th0.copy()]
    vels = [species_velocities(th0, radii, medium)]
    ifaces = []
    for j, k in enumerate(order, start=1):
        prev, vprev = zones[-1], vels[-1]
        s = float(vprev[k])
        remaining = order[j:]
        new = np.zeros_like(prev)
        if remaining:
            flux_prev = prev[remaining] * (vprev[remaining] - s)

            def resid(y):
                z = np.zeros_like(prev)
                z[remaining] = y
                vz = species_velocities(z, radii, medium)
                return z[remaining] * (vz[remaining] - s) - flux_prev

            y, info, ier, msg = fsolve(resid, prev[remaining], xtol=1e-13, full_output=True)
            if (np.max(np.abs(resid(y))) > 1e-13 * max(1e-3, np.max(np.abs(flux_prev)))
                    or np.any(y < 0.0) or y.sum() >= 1.0):
                raise RuntimeError(f"zone {j}: jump conditions not solved ({msg})")
            new[remaining] = y
        vnew = species_velocities(new, radii, medium)
        rh = np.max(np.abs(new * (vnew - s) - prev * (vprev - s)))
        ifaces.append(Interface(removed=k, below=j - 1, above=j, velocity=s, fall_speed=-s,
                                lax=_lax_ok(j, s, prev, new, radii, medium),
                                rh_residual=float(rh)))
        zones.append(new)
        vels.append(vnew)
    return TopZones(zones=tuple(zones), velocities=tuple(vels), interfaces=tuple(ifaces),
                    order=tuple(order))


# --------------------------------------------------------------------------
# Multi-species fans at the bottom of the suspension (clear fluid below)
# --------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class Fan:
    """Rarefaction fan ``family`` (1-based) adding species ``added`` (caller index).

    lam / states: tabulated integral curve, lam increasing from the lower
    (left) end to the upper end; states[i] = composition at speed lam[i].
    monotone: lam strictly increasing along the curve (fan admissible).
    """

    family: int
    added: int
    lam: np.ndarray
    states: np.ndarray

    @property
    def velocity_lower(self) -> float:
        return float(self.lam[0])

    @property
    def velocity_upper(self) -> float:
        return float(self.lam[-1])

    @property
    def monotone(self) -> bool:
        return bool(np.all(np.diff(self.lam) > 0.0))


@dataclasses.dataclass(frozen=True)
class BottomWaves:
    """Result of ``bottom_waves``: fans[0] is the fastest (lowest) one.

    zones[j] (j = 0..K): constant state between fan j and fan j+1; zones[0]
    clear fluid, zones[K] the mixture.  foot_velocity = fans[0].velocity_lower
    = -terminal_velocity(fastest).  admissible: every fan monotone and the fans
    ordered without overlap.
    """

    fans: Tuple[Fan, ...]
    zones: Tuple[np.ndarray, ...]
    order: Tuple[int, ...]

    @property
    def foot_velocity(self) -> float:
        return self.fans[0].velocity_lower

    @property
    def admissible(self) -> bool:
        ok = all(f.monotone for f in self.fans)
        for a, b in zip(self.fans, self.fans[1:]):
            ok = ok and a.velocity_upper <= b.velocity_lower + 1e-12
        return bool(ok)


def _largest_eigvec(theta, radii, medium, sub):
    jac = flux_jacobian(theta, radii, medium)[np.ix_(sub, sub)]
    lam, vec = np.linalg.eig(jac)
    i = int(np.argmax(lam.real))
    return float(lam[i].real), np.real(vec[:, i])


def bottom_waves(theta0: Sequence[float], radii: Sequence[float],
                 medium: Medium = PROBLEMS_5_9, n_table: int = 401) -> BottomWaves:
    """Riemann problem clear fluid (below) | mixture theta0 (above), as K fans.

    Built downward from the mixture: fan K follows the integral curve of the
    largest eigenvalue of the Jacobian restricted to all K species until the
    slowest species vanishes; fan K-1 continues in the K-1 species subspace,
    and so on; fan 1 is the single-species fan of the fastest species from
    theta = 0 (foot, -v_inf) to its zone value.  Check ``admissible``.
    Problem 9: large fan -0.3996 .. -0.2503, large-only zone theta 0.0456,
    small fan -0.0689 .. +0.0173 m/s.
    """
    th0 = _arr(theta0)
    order = _order_fastest_first(radii, medium)
    kk = len(order)
    fans: List[Fan] = []
    zones = [th0.copy()]
    state = th0.copy()
    for j in range(kk, 0, -1):  # fan j adds species order[j-1]
        sub = order[:j]
        k = order[j - 1]
        top = state[k]
        ys = np.linspace(top, 0.0, n_table)

        def rhs(y, z, sub=sub, k=k):
            full = np.zeros(kk)
            full[sub] = z
            full[k] = max(y, 0.0)
            _, vec = _largest_eigvec(full, radii, medium, sub)
            return vec / vec[sub.index(k)]

        sol = solve_ivp(rhs, (top, 0.0), state[sub], t_eval=ys, rtol=1e-11, atol=1e-14,
                        method="DOP853")
        if not sol.success:
            raise RuntimeError(f"fan {j}: integral curve failed ({sol.message})")
        states = np.zeros((n_table, kk))
        states[:, sub] = sol.y.T
        states[:, k] = np.maximum(ys, 0.0)
        lam = np.array([_largest_eigvec(st, radii, medium, sub)[0] for st in states])
        fans.append(Fan(family=j, added=k, lam=lam[::-1].copy(), states=states[::-1].copy()))
        state = states[-1].copy()
        state[k] = 0.0
        zones.append(state.copy())
    return BottomWaves(fans=tuple(fans[::-1]), zones=tuple(zones[::-1]), order=tuple(order))


def bottom_profile(x, t: float, theta0, radii, x0: float = 0.5,
                   medium: Medium = PROBLEMS_5_9, waves: BottomWaves | None = None) -> np.ndarray:
    """Species volume fractions theta_k(x, t), shape (len(x), K), below the
    mixture's lower edge x0 (clear fluid below x0 at t = 0).

    Self-similar in (x - x0)/t; valid while the foot has not reached a wall
    and the top interfaces have not reached the fans (see
    ``multispecies_validity``).  Above the last fan it returns the mixture.
    """
    w = waves if waves is not None else bottom_waves(theta0, radii, medium)
    xs = np.atleast_1d(np.asarray(x, dtype=float))
    out = np.zeros((len(xs), len(radii)))
    for i, xi in enumerate(xs):
        if t <= 0.0:
            out[i] = w.zones[-1] if xi >= x0 else w.zones[0]
            continue
        xi_s = (xi - x0) / t
        res = w.zones[-1]
        for j, fan in enumerate(w.fans):
            if xi_s < fan.velocity_lower:
                res = w.zones[j]
                break
            if xi_s <= fan.velocity_upper:
                res = np.array([np.interp(xi_s, fan.lam, fan.states[:, m])
                                for m in range(len(radii))])
                break
        out[i] = res
    return out


def multispecies_validity(theta0, radii, x_lo: float = 0.5, x_hi: float = 1.0,
                          x_wall: float = 0.0, medium: Medium = PROBLEMS_5_9) -> float:
    """Time [s] until which ``multispecies_profile`` is exact: the foot reaches
    the bottom wall, or the lowest top interface meets the top of the fans."""
    top = top_zones(theta0, radii, medium)
    bot = bottom_waves(theta0, radii, medium)
    t_foot = (x_lo - x_wall) / (-bot.foot_velocity)
    closing = bot.fans[-1].velocity_upper - top.interfaces[0].velocity
    t_meet = (x_hi - x_lo) / closing if closing > 0 else math.inf
    return min(t_foot, t_meet)


def multispecies_profile(x, t: float, theta0, radii, x_lo: float = 0.5, x_hi: float = 1.0,
                         medium: Medium = PROBLEMS_5_9, check: bool = True) -> np.ndarray:
    """theta_k(x, t) (shape (len(x), K)) for a homogeneous mixture on [x_lo, x_hi]:
    bottom fans from x_lo, the mixture, then the top zones from x_hi.
    Problem 9 valid until 1.251 s (large foot reaches the wall)."""
    if check and t > multispecies_validity(theta0, radii, x_lo, x_hi, 0.0, medium) * (1 + 1e-12):
        raise ValueError("t beyond validity of the drift-flux profile")
    top = top_zones(theta0, radii, medium)
    out = bottom_profile(x, t, theta0, radii, x_lo, medium)
    xs = np.atleast_1d(np.asarray(x, dtype=float))
    for i, xi in enumerate(xs):
        for j, itf in enumerate(top.interfaces):
            if xi > x_hi + itf.velocity * t:
                out[i] = top.zones[j + 1]
    return out


# --------------------------------------------------------------------------
# Named problem references
# --------------------------------------------------------------------------
def small_in_mixture_fall_speed(theta0=(0.1, 0.1), radii=(R_SMALL_5_9, R_LARGE_9),
                                medium: Medium = PROBLEMS_5_9) -> float:
    """|v_small| in the initial binary mixture (doc/scheme.md 8.6, "small/mixture 0.022";
    not an interface speed, see module docstring)."""
    k = int(np.argmin([terminal_velocity(rk, medium) for rk in radii]))
    return -float(species_velocities(theta0, radii, medium)[k])


def binary_separation_reference(medium: Medium = PROBLEMS_5_9, theta_small: float = 0.1,
                                theta_large: float = 0.1, r_small: float = R_SMALL_5_9,
                                r_large: float = R_LARGE_9) -> Dict[str, float]:
    """Problem 9 reference values (speeds positive downward unless 'velocity')."""
    th, radii = (theta_small, theta_large), (r_small, r_large)
    top = top_zones(th, radii, medium)
    bot = bottom_waves(th, radii, medium)
    big, small = top.interfaces
    return {
        "large_foot_speed": -bot.foot_velocity,
        "large_top_edge_speed": big.fall_speed,  # small-only / mixture interface
        "clear_small_speed": small.fall_speed,
        "small_zone_theta": float(top.zones[1][0]),
        "small_in_mixture_speed": small_in_mixture_fall_speed(th, radii, medium),
        "large_in_mixture_speed": -float(top.velocities[0][1]),
        "gas_velocity_mixture": gas_velocity(th, radii, medium),
        "large_only_zone_theta": float(bot.zones[1][1]),
        "large_fan_upper_velocity": bot.fans[0].velocity_upper,
        "small_foot_velocity": bot.fans[1].velocity_lower,
        "mixture_corner_velocity": bot.fans[1].velocity_upper,
    }


def davies_interfaces(case: str, medium: Medium = PROBLEM_10,
                      radii: Sequence[float] = RADII_10) -> Dict[str, float]:
    """Problem 10: fall speeds [m/s] of the three top interfaces of Davies case
    A-D, with zone compositions.  Keys: clear_small, small_mid, mid_large
    (mid_large is the lowest, fastest one), plus the zone values."""
    th = DAVIES_CASES[case]
    top = top_zones(th, radii, medium)
    i_large, i_mid, i_small = top.interfaces
    return {
        "clear_small": i_small.fall_speed,
        "small_mid": i_mid.fall_speed,
        "mid_large": i_large.fall_speed,
        "zone1_small": float(top.zones[1][0]), "zone1_mid": float(top.zones[1][1]),
        "zone2_small": float(top.zones[2][0]),
        "lax": float(all(i.lax for i in top.interfaces) and top.ordered),
        "max_re": max(reynolds(rk, wk, medium) for rk, wk in
                      zip(radii, species_state(th, radii, medium)[2])),
    }


# --------------------------------------------------------------------------
# Problem 5: sound speed; problem 6: stress wave
# --------------------------------------------------------------------------
def gas_sound_speed(p_ref: float = 1.0e5, rho_g: float = 1.0, gamma: float = 1.4) -> float:
    """c_G = sqrt(gamma p / rho_G) [m/s] (374.2 m/s)."""
    return math.sqrt(gamma * p_ref / rho_g)


def mixture_sound_speed(theta: float = 0.2, p_ref: float = 1.0e5, rho_g: float = 1.0,
                        rho_s: float = 1000.0, gamma: float = 1.4,
                        gas_inertia: bool = False) -> float:
    """Equilibrium mixture sound speed [m/s].

    gas_inertia False: [43] c_G sqrt(rho_G/(eps theta rho_s)) (29.58 m/s);
    True: Wallis with incompressible solids, c_G sqrt(rho_G/(eps rho_m)),
    rho_m = eps rho_G + theta rho_s (29.52 m/s).
    """
    eps = 1.0 - theta
    rho = eps * rho_g + theta * rho_s if gas_inertia else theta * rho_s
    return gas_sound_speed(p_ref, rho_g, gamma) * math.sqrt(rho_g / (eps * rho))


def sound_period(c: float, wavelength: float = 2.0) -> float:
    """Continuous period lambda/c [s] (0.06775 s at 29.52 m/s, lambda = 2L = 2 m)."""
    return wavelength / c


def _courant_sin(c, dt, dx, wavelength):
    psi = 2.0 * math.pi * dx / wavelength
    return 2.0 * (c * dt / dx) * math.sin(psi / 2.0)


def backward_euler_period(c: float, dt: float, dx: float, wavelength: float = 2.0) -> float:
    """Discrete period 2 pi dt / atan(2 C sin(psi/2)), C = c dt/dx, psi = 2 pi dx/lambda.

    0.0695 s (40 cells, dt 3e-3), 0.0682 s (dt 1.5e-3) at c = 29.52 m/s;
    dt -> 0 limit pi dx/(c sin(psi/2)) = 0.0678 s.
    """
    a = _courant_sin(c, dt, dx, wavelength)
    if dt == 0.0:
        return math.pi * dx / (c * math.sin(math.pi * dx / wavelength))
    return 2.0 * math.pi * dt / math.atan(a)


def amplification_per_step(c: float, dt: float, dx: float, wavelength: float = 2.0) -> float:
    """[44]: A = 1/sqrt(1 + 4 C^2 sin^2(psi/2)) per time step."""
    a = _courant_sin(c, dt, dx, wavelength)
    return 1.0 / math.sqrt(1.0 + a * a)


def damping_per_period(c: float, dt: float, dx: float, wavelength: float = 2.0,
                       steps: float | None = None) -> float:
    """A^(steps), steps = discrete period/dt by default (0.422 at 40 cells, dt 3e-3).

    ``steps=22.5`` with c = 29.58 reproduces the paper's 0.4314.
    """
    n = backward_euler_period(c, dt, dx, wavelength) / dt if steps is None else steps
    return amplification_per_step(c, dt, dx, wavelength) ** n


def stress_modulus(theta0: float = 0.2, p_s: float = 5.0, theta_cp: float = 0.7) -> float:
    """G(theta0) = d tau/d theta = P_s theta_cp/(theta_cp - theta0)^2 [Pa] ([45]), 14 Pa."""
    return p_s * theta_cp / (theta_cp - theta0) ** 2


def stress_wave_speed(theta0: float = 0.2, p_s: float = 5.0, theta_cp: float = 0.7,
                      rho_s: float = 1000.0) -> float:
    """c_c = sqrt(G(theta0)/rho_s) [m/s] ([46]), 0.1183 m/s."""
    return math.sqrt(stress_modulus(theta0, p_s, theta_cp) / rho_s)


# --------------------------------------------------------------------------
# Table
# --------------------------------------------------------------------------
def reference_table() -> List[Tuple[str, str, float, str]]:
    """(problem, quantity, value, doc/scheme.md value or note) rows of all references."""
    rows: List[Tuple[str, str, float, str]] = []
    add = rows.append
    p, pd = PROBLEMS_5_9, PROBLEMS_5_9.with_(keep_density_ratio=False)
    add(("1", "terminal velocity r=1mm (ratio dropped)", terminal_velocity(1e-3, pd), "0.1"))
    add(("1", "terminal velocity r=1mm (ratio kept)", terminal_velocity(1e-3, p), ""))
    add(("1", "Stokes time 1/D_s [s]", 1.0 / stokes_rate(1e-3, p), "1/90"))
    add(("1", "Re at free fall", reynolds(1e-3, terminal_velocity(1e-3, p), p), "~1e-2"))
    c = mixture_sound_speed()
    ci = mixture_sound_speed(gas_inertia=True)
    add(("5", "gas sound speed c_G", gas_sound_speed(), "374.2"))
    add(("5", "c_m [43]", c, "29.58"))
    add(("5", "c_m with gas inertia", ci, "29.52"))
    add(("5", "period lambda/c (gas inertia)", sound_period(ci), "0.06775"))
    add(("5", "discrete period 40 cells dt 3e-3", backward_euler_period(ci, 3e-3, 1 / 40), "0.0695"))
    add(("5", "discrete period 40 cells dt 1.5e-3", backward_euler_period(ci, 1.5e-3, 1 / 40), "0.0682"))
    add(("5", "discrete period 40 cells dt -> 0", backward_euler_period(ci, 0.0, 1 / 40), "0.0678"))
    add(("5", "discrete period 80 cells dt 3e-3", backward_euler_period(ci, 3e-3, 1 / 80), ""))
    add(("5", "discrete period 80 cells dt 1.5e-3", backward_euler_period(ci, 1.5e-3, 1 / 80), ""))
    add(("5", "Courant 40 cells dt 3e-3 (c [43])", c * 3e-3 * 40, "3.55"))
    add(("5", "A per step 40 cells dt 3e-3", amplification_per_step(ci, 3e-3, 1 / 40), ""))
    add(("5", "damping per discrete period", damping_per_period(ci, 3e-3, 1 / 40), "0.422"))
    add(("5", "paper: A^22.5 at c [43]", damping_per_period(c, 3e-3, 1 / 40, steps=22.5), "0.4314 (paper)"))
    add(("5", "damping per period dt 1.5e-3", damping_per_period(ci, 1.5e-3, 1 / 40), ""))
    add(("6", "G(theta0) [Pa]", stress_modulus(), ""))
    add(("6", "stress wave speed c_c", stress_wave_speed(), "0.1183"))
    add(("7", "slug fall speed (no Re, ratio kept)", slug_fall_speed(5.22e-4, 1e-3, p), "0.09966"))
    add(("7", "slug fall speed (no Re, ratio dropped)", slug_fall_speed(5.22e-4, 1e-3, pd), ""))
    add(("7", "slug fall speed (Re term, ratio kept)", slug_fall_speed(5.22e-4, 1e-3, p.with_(re_term=True)), "0.0989"))
    add(("7", "[49] eps^2 form (no eps^-2.65)", (1 - 5.22e-4) ** 2 * terminal_velocity(1e-3, p), "0.0998"))
    add(("8", "du_m theta 0.2 (ratio dropped)", mixture_slip(0.2, 1e-3, pd), "0.0443"))
    add(("8", "du_m theta 0.2 (ratio kept)", mixture_slip(0.2, 1e-3, p), "0.04424"))
    add(("8", "slug velocity v(0.2) (A speed)", mono_velocity(0.2, 1e-3, p), ""))
    add(("8", "f'(0.2) (B speed)", mono_char_speed(0.2, 1e-3, p), "5.76e-3"))
    add(("8", "f'(0.2)/du_m", mono_char_speed(0.2, 1e-3, p) / mixture_slip(0.2, 1e-3, p), "0.13"))
    for t, da, db, dc in ((2.0, "0.929", "0.512", "0.300"), (5.0, "0.823", "0.529", "0.0")):
        fr = sedimentation_fronts(t, medium=p)
        add(("8", f"A at {t:g} s", fr.x_a, da))
        add(("8", f"B at {t:g} s", fr.x_b, db))
        add(("8", f"C at {t:g} s", fr.x_c, dc))
    fr = sedimentation_fronts(0.0, medium=p)
    add(("8", "C reaches the wall at t [s]", fr.t_c_wall, "~5"))
    add(("8", "A meets B at t [s]", fr.t_a_meets_b, ""))
    add(("8", "bed height V=0.1 at theta 0.7", bed_height(0.1, 0.7), ""))
    add(("8", "static bed wall theta", static_bed_wall_theta(medium=p), "0.696"))
    add(("8", "static bed theta=0.35 level [m]", static_bed_level_height(0.35, medium=p), "0.146"))
    ref9 = binary_separation_reference(p)
    notes9 = {"large_foot_speed": "0.40", "large_top_edge_speed": "0.155",
              "clear_small_speed": "0.052", "small_zone_theta": "0.130",
              "small_in_mixture_speed": "0.022 ('small/mixture'; not an interface)"}
    for k, v in ref9.items():
        add(("9", k, v, notes9.get(k, "")))
    add(("9", "profile valid until [s]", multispecies_validity((0.1, 0.1), (1e-3, 2e-3), medium=p), ""))
    for case in "ABCD":
        d = davies_interfaces(case)
        for key in ("clear_small", "small_mid", "mid_large"):
            add(("10", f"case {case} {key} fall speed", d[key], "figure 13"))
        add(("10", f"case {case} zone1 (small, mid)", d["zone1_small"], f"mid {d['zone1_mid']:.4f}"))
        add(("10", f"case {case} zone2 small", d["zone2_small"], ""))
        add(("10", f"case {case} max Re in mixture", d["max_re"], "~5 (paper)"))
        add(("10", f"case {case} Lax+ordered", d["lax"], ""))
    add(("10", "terminal velocity r=210um", terminal_velocity(210e-6, PROBLEM_10), ""))
    return rows


if __name__ == "__main__":
    print(f"{'prob':<5}{'quantity':<48}{'value':>14}   scheme.md / note")
    for prob, name, value, note in reference_table():
        print(f"{prob:<5}{name:<48}{value:>14.6g}   {note}")
