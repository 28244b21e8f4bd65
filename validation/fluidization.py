"""Analytic / ODE reference values for fluidized beds (issue 13).

Companion of ``driftflux.py`` (same conventions, same drag law [6]); every
number the fluidized-bed tutorials compare the solver against is computed
here from the physics of Andrews & O'Rourke (1996) ([n] = the paper's
equations), the solids stress [7] of Harris & Crighton (1994) and the
parameters of doc/scheme.md section 8.  Pure functions; the ``__main__`` block
prints a table and, with ``--plots DIR``, writes example figures.
Run with ``/usr/bin/python3`` (numpy, scipy; matplotlib for the plots).

Conventions (as driftflux.py)
-----------------------------
* ``x`` points up, the distributor (inlet face) is at ``x = 0``, the outlet at
  ``x = column_length``; ``g`` is the magnitude of gravity.
* ``U`` is the superficial gas (liquid) velocity, upward > 0; the interstitial
  gas velocity in a bed at rest is ``u_G = U/eps``; the slip of [6] is
  ``|u_G - v| = U/eps`` there.
* ``inventory`` is the particle volume per unit cross-section [m3/m2]
  (mass per area / rho_s); the buoyant bed weight per area is
  ``W = rho_s g b inventory``, ``b = 1 - rho_G/rho_s`` (= M g (1 - rho_G/rho_s)/A).
* Velocities of fronts are SIGNED (x up).

Physics
-------
Uniform zone (drift flux, particles at rest).  The slip w of driftflux.py
solves ``D(eps, w) w = eps g b``; at rest ``w = u_G = U/eps``, hence

    U = eps w(eps)                                            (uniform_velocity)

Without the Re^(2/3) term ``w = eps^(1+n1) g b/D_s`` ([53]) and
``U = v_inf eps^(2+n1)``: Richardson-Zaki with ``n = 2 + n1 = 4.65``.  One
power of eps is the gas's interstitial velocity in the drag (u_G = U/eps), one
the pressure-gradient (buoyancy) force carried by the gas volume fraction
(the gas momentum balance has eps dp/dx), and n1 = 2.65 is the voidage
exponent of C_d in [6], which the paper chose so that "the eps-dependence of
C_d corresponds with that found in the experiments of Richardson & Zaki
(1954)" (its problem 10 remark: a measured n of 5 "corresponds to a value of
-3 in the drag function", i.e. n = 2 + n1).  With the Re term the same
relation gives an effective exponent d ln U/d ln eps falling from 4.65 towards
1 + 3 (1 + n2)/5 = 2.668 as Re grows (D w ~ w^(5/3) eps^-n2 = eps g b), to be
set beside Richardson & Zaki's 4.65 ... 2.39.

Steady bed at rest under upflow (``steady_bed``).  Particle momentum ([5]
times theta rho_s, v = 0) and gas momentum ([2] with F of [10]), steady:

    d tau/dx = theta (rho_s D u_G - rho_s g - dp/dx)
    d(M u_G)/dx + eps dp/dx = -theta rho_s D u_G - eps rho_G g

with M = eps rho_G u_G constant (gas mass flux), tau [7] and D [6] at the
local eps and slip u_G.  With ``Phi = M u_G`` and ``q = p + Phi`` the sum of the
two is the mixture balance ``d(q + tau)/dx = -(eps rho_G + theta rho_s) g``.
The ODE is integrated downward from the bed's exponential tail (theta =
1e-18, where the profile leaves the clear gas) with the state
(tau, q, V, B1, B2): V the particle volume above, B1 = int rho_G g dx (gas
head), B2 = int theta rho_G g dx; it stops where V = inventory (the
distributor).  In these variables the mixture balance is the LINEAR invariant
q + tau - B1 - rho_s g V + B2 = const, which an explicit Runge-Kutta method
(and its dense output) keeps to round-off, so that the pressure drop across
the bed,

    dp_bed = p(0) - p(L) - int_0^L rho_G g dx = W - tau(0) - [Phi(0) - Phi(L)],

holds to round-off (W exact for an incompressible fluid; for the
compressible gas W becomes g int theta (rho_s - rho_G) dx, ``W_local``).
The gas is incompressible (``gas=None``, rho_G of the Medium) or the
isentropic gas of the solver (``GasState``: [3], p_ref, rho_ref, gamma) with a
given outlet pressure.

Minimum fluidization (issue 13's definition): the U at which theta at the
distributor comes within 1% of the uniform-zone theta of the drift-flux
balance at that U (``minimum_fluidization_velocity``).  In this model the
solids stress is an equation of state (no yield stress): a uniform zone grows
in continuously; below U_mf the bed is held mostly by the stress (packed near
theta_cp), above it mostly by drag, with tau(0) -> tau(theta_uniform) > 0, so
that the pressure-drop plateau is W - tau(theta_uniform), not W.

Kinematic waves (Kynch 1952).  With the fluid's superficial velocity U (total
volume flux, incompressible) the particle velocity is v = U - eps w(eps) and
the solids flux ``f(theta; U) = theta (U - eps w(eps))`` (driftflux's
mono_flux plus theta U).  A step U1 -> U2 of the inlet velocity of a bed at
rest in its uniform state theta1 (f(theta1; U1) = 0) sets the bulk in motion
at v = U2 - U1; the distributor, where particles rest, takes the state theta2
with f(theta2; U2) = 0, which enters the bed as a Riemann wave (theta2 below,
theta1 above) with the shock speed f(theta1;U2)/(theta1 - theta2) or, where
the flux is convex (expansion) or concave (contraction) across the jump,
a fan with speeds f'(theta) or a shock-fan compound wave (``riemann``: exact
Oleinik construction by the convex / concave envelope).  The surface
(theta1 above -> 0) moves with the bulk at U2 - U1 until the two meet; the
bed then rests at H2 = H1 theta1/theta2.

Experimental anchor: Richardson & Zaki (1954), U = v_t eps^n, with n(Re_t) of
Richardson & Zaki (1954), Rowe (1987) or Khan & Richardson (1989), and the
terminal velocity from the standard drag curve of Schiller & Naumann (1933)
(``rz_*``).  These are reported, not asserted.

References
----------
* Richardson, J.F., Zaki, W.N. 1954 Sedimentation and fluidisation: part I.
  Trans. Instn Chem. Engrs 32, 35-53.
* Rowe, P.N. 1987 A convenient empirical equation for estimation of the
  Richardson-Zaki exponent. Chem. Engng Sci. 42, 2795-2796:
  n = (4.7 + 0.41 Re_t^0.75)/(1 + 0.175 Re_t^0.75).
* Khan, A.R., Richardson, J.F. 1989 Fluid-particle interactions and flow
  characteristics of fluidized beds and settling suspensions of spherical
  particles. Chem. Engng Comm. 78, 111-130:
  (4.8 - n)/(n - 2.4) = 0.043 Ar^0.57 (1 - 2.4 (d/D)^0.27).
* Schiller, L., Naumann, A. 1933 VDI Zeits. 77, 318-320:
  C_d = 24/Re (1 + 0.15 Re^0.687), Re < 1000.
* Kynch, G.J. 1952 A theory of sedimentation. Trans. Faraday Soc. 48, 166-176.
"""

from __future__ import annotations

import dataclasses
import math
import os
import sys
from typing import List, Optional, Sequence, Tuple

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import driftflux as df  # noqa: E402  (validation/, beside this module)

Medium = df.Medium
N1, N2 = df.N1, df.N2


# --------------------------------------------------------------------------
# Materials and cases
# --------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class SolidsStress:
    """Harris & Crighton stress [7]: tau = P_s theta/(theta_cp - theta).

    The solver's limitFraction continuation above (1 - 1e-6) theta_cp is never
    reached by a bed at rest below close packing and is left out.
    """

    p_s: float = 5.0
    theta_cp: float = 0.7

    def tau(self, theta):
        return self.p_s * theta / (self.theta_cp - theta)

    def slope(self, theta):
        """G = d tau/d theta = P_s theta_cp/(theta_cp - theta)^2 [26]."""
        return self.p_s * self.theta_cp / (self.theta_cp - theta) ** 2

    def theta(self, tau):
        """Inverse of [7]: theta = theta_cp tau/(P_s + tau)."""
        return self.theta_cp * tau / (self.p_s + tau)

    def slope_of_tau(self, tau):
        """G as a function of tau, (P_s + tau)^2/(P_s theta_cp), free of cancellation."""
        return (self.p_s + tau) ** 2 / (self.p_s * self.theta_cp)


@dataclasses.dataclass(frozen=True)
class GasState:
    """Isentropic gas [3] of ``adiabaticPerfectGas``: p = p_ref (rho/rho_ref)^gamma."""

    p_ref: float = 1.0e5
    rho_ref: float = 1.0
    gamma: float = 1.4

    def rho(self, p):
        return self.rho_ref * (p / self.p_ref) ** (1.0 / self.gamma)

    def sound_speed_sq(self, p):
        return self.gamma * p / self.rho(p)


#: Table-1 stress where the paper switches it on (P_s 5 Pa, theta_cp 0.7).
TABLE1_STRESS = SolidsStress(5.0, 0.7)
#: fluidizationCurve: table-1 particles (r 1 mm, 1000 kg/m3) and gas of problem 8
#: (1 kg/m3, 2e-2 Pa s, g 9, no Re term), inventory of problem 8 (0.1 m3/m2).
CURVE_MEDIUM = df.PROBLEMS_5_9
CURVE_RADIUS = df.R_SMALL_5_9
CURVE_INVENTORY = 0.1
CURVE_GAS = GasState(1.0e5, 1.0, 1.4)
#: liquidFluidizedBed: 1 mm (diameter) glass beads, 2500 kg/m3, in water
#: (1000 kg/m3, 1e-3 Pa s), g 9.81, Re^(2/3) term on.  Stress and inventory
#: are choices: P_s 5 Pa as table 1, theta_cp 0.6 (the voidage of a packed
#: bed of glass beads, about 0.4), 0.06 m3/m2 (a 0.1 m packed bed).
WATER_GLASS = Medium(rho_s=2500.0, rho_g=1000.0, mu=1.0e-3, g=9.81, re_term=True)
LIQUID_RADIUS = 0.5e-3
LIQUID_STRESS = SolidsStress(5.0, 0.6)
#: tutorials/liquidFluidizedBed: the same bed with P_s 50 Pa.  With 5 Pa the
#: solver's uniform zone breaks up into grid-scale voidage waves (theta 0 to
#: 0.46 between neighbouring cells at 0.4 v_t), at 20 Pa it still ripples by
#: 1-2%; 50 Pa holds it uniform up to 0.4 v_t.
LIQUID_BED_STRESS = SolidsStress(50.0, 0.6)
LIQUID_INVENTORY = 0.06
#: What the isentropic gas state needs to stand for water: gamma p_ref >> the
#: hydrostatic rho g L (density uniform to Delta p/(gamma p_ref)).  Tait's
#: equation p + B = (p0 + B)(rho/rho0)^7.15, B = 3.05e8 Pa, IS this model with
#: p_ref = p0 + B and gamma = 7.15 (the pressure shifted by B): sound speed
#: 1480 m/s.  A softer p_ref 1e8 Pa, gamma 1.4 (c = 374 m/s) keeps the density
#: uniform to 7e-5 over a 1 m column.
WATER_TAIT = GasState(p_ref=1.01325e5 + 3.05e8, rho_ref=1000.0, gamma=7.15)
WATER_SOFT = GasState(p_ref=1.0e8, rho_ref=1000.0, gamma=1.4)


# --------------------------------------------------------------------------
# Drag [6] as the ORourke model codes it
# --------------------------------------------------------------------------
def stored_radius(r: float) -> float:
    """The radius as the solver holds it (single precision)."""
    return float(np.float32(r))


def orourke_drag(r: float, eps: float, slip: float, rho_g: float, medium: Medium) -> float:
    """D [1/s] exactly as dragModels/ORourke codes it.

    c = 4.5 mu/rho_s; f1 = eps^-n1 and f2 = eps^-n2/6 (both 1 at eps == 1,
    f2 = 0 with ReynoldsTerm false); Re = (2/mu) rho_G slip r;
    D = c/(r r) (f1 + cbrt(Re Re) f2).  Equals driftflux.drag_function.
    """
    c = 4.5 * medium.mu / medium.rho_s
    clear = eps == 1.0
    f1 = 1.0 if clear else eps ** (-medium.n1)
    if not medium.re_term:
        return c / (r * r) * f1
    f2 = (1.0 if clear else eps ** (-medium.n2)) / 6.0
    re = (2.0 / medium.mu) * rho_g * slip * r
    return c / (r * r) * (f1 + np.cbrt(re * re) * f2)


def terminal_velocity(r: float, medium: Medium) -> float:
    """Single-particle terminal velocity of [6] (eps = 1), positive [m/s]."""
    return df.terminal_velocity(r, medium)


def terminal_reynolds(r: float, medium: Medium) -> float:
    """Re_t = rho_G v_t d/mu (d = 2 r, the Re of [6])."""
    return df.reynolds(r, terminal_velocity(r, medium), medium)


# --------------------------------------------------------------------------
# Uniform zone (drift flux, particles at rest)
# --------------------------------------------------------------------------
def uniform_velocity(theta: float, r: float, medium: Medium) -> float:
    """Superficial velocity U [m/s] that holds a uniform bed at theta at rest:
    U = eps w(eps) (w the drift-flux slip, D(eps, U/eps) U/eps = eps g b)."""
    eps = 1.0 - theta
    return eps * df.slip_velocity(r, eps, medium)


def uniform_theta(U: float, r: float, medium: Medium) -> float:
    """theta of the uniform zone at superficial velocity U (0 < U < v_t)."""
    vt = terminal_velocity(r, medium)
    if not 0.0 < U < vt:
        raise ValueError(f"U = {U} outside (0, v_t = {vt}): no uniform bed")
    return brentq(lambda th: uniform_velocity(th, r, medium) - U, 0.0, 1.0 - 1e-15,
                  xtol=1e-16, rtol=4 * np.finfo(float).eps, maxiter=300)


def model_rz_exponent(medium: Medium) -> float:
    """Richardson-Zaki exponent of [6] without the Re term: n = 2 + n1 (4.65)."""
    return 2.0 + medium.n1


def effective_exponent(theta: float, r: float, medium: Medium) -> float:
    """Local n = d ln U / d ln eps of the uniform-zone relation (4.65 without Re)."""
    eps = 1.0 - theta
    w = df.slip_velocity(r, eps, medium)
    return 1.0 + eps * df.slip_derivative(r, eps, medium) / w


# --------------------------------------------------------------------------
# Richardson-Zaki correlations (experimental anchor, reported only)
# --------------------------------------------------------------------------
def rz_exponent_richardson_zaki(re_t: float, d_over_D: float = 0.0) -> float:
    """Richardson & Zaki (1954) piecewise n(Re_t, d/D)."""
    if re_t < 0.2:
        return 4.65 + 19.5 * d_over_D
    if re_t < 1.0:
        return (4.35 + 17.5 * d_over_D) * re_t ** -0.03
    if re_t < 200.0:
        return (4.45 + 18.0 * d_over_D) * re_t ** -0.1
    if re_t < 500.0:
        return 4.45 * re_t ** -0.1
    return 2.39


def rz_exponent_rowe(re_t: float) -> float:
    """Rowe (1987): n = (4.7 + 0.41 Re_t^0.75)/(1 + 0.175 Re_t^0.75)."""
    z = re_t ** 0.75
    return (4.7 + 0.41 * z) / (1.0 + 0.175 * z)


def archimedes(r: float, medium: Medium) -> float:
    """Ar = d^3 rho_G (rho_s - rho_G) g/mu^2."""
    d = 2.0 * r
    return d ** 3 * medium.rho_g * (medium.rho_s - medium.rho_g) * medium.g / medium.mu ** 2


def rz_exponent_khan_richardson(ar: float, d_over_D: float = 0.0) -> float:
    """Khan & Richardson (1989): (4.8 - n)/(n - 2.4) = 0.043 Ar^0.57 (1 - 2.4 (d/D)^0.27)."""
    k = 0.043 * ar ** 0.57 * (1.0 - 2.4 * d_over_D ** 0.27)
    return (4.8 + 2.4 * k) / (1.0 + k)


def schiller_naumann_terminal(r: float, medium: Medium) -> float:
    """Terminal velocity [m/s] with C_d = 24/Re (1 + 0.15 Re^0.687) (Re < 1000)."""
    d = 2.0 * r
    b = medium.g * (medium.rho_s - medium.rho_g)

    def h(v):
        re = medium.rho_g * v * d / medium.mu
        cd = 24.0 / re * (1.0 + 0.15 * re ** 0.687)
        return 0.75 * cd * medium.rho_g * v * v / d - b

    v_stokes = b * d * d / (18.0 * medium.mu)
    return brentq(h, 1e-12 * v_stokes, v_stokes, xtol=1e-15, rtol=1e-14)


def rz_theta(U: float, v_t: float, n: float) -> float:
    """theta of U = v_t eps^n."""
    return 1.0 - (U / v_t) ** (1.0 / n)


# --------------------------------------------------------------------------
# Steady bed profile under upflow
# --------------------------------------------------------------------------
@dataclasses.dataclass
class SteadyBed:
    """Steady bed at rest (``steady_bed``).  x = 0 at the distributor.

    theta0, tau0, p0: at the distributor; p_out at x = column_length;
    dp_bed = p0 - p_out - gas head; W = rho_s g b inventory (b of the Medium's
    rho_G); W_local = g int theta (rho_s - rho_G) dx; dphi = Phi(0) - Phi(L);
    mixture_residual = dp_bed - (W_local - tau0 - dphi) (round-off);
    theta_uniform: the drift-flux theta at the distributor's superficial
    velocity; top: x of the integration start (theta = 1e-18).
    """

    U: float
    mass_flux: float
    inventory: float
    column_length: float
    theta0: float
    tau0: float
    p0: float
    p_out: float
    gas_head: float
    dp_bed: float
    W: float
    W_local: float
    dphi: float
    mixture_residual: float
    theta_uniform: float
    top: float
    stress: SolidsStress
    _sol: object = dataclasses.field(repr=False, default=None)

    def _state(self, x):
        xs = np.clip(np.atleast_1d(np.asarray(x, float)), 0.0, self.top)
        return self._sol(self.top - xs)

    def theta(self, x):
        """theta(x) (0 above the integration start)."""
        xs = np.atleast_1d(np.asarray(x, float))
        th = self.stress.theta(self._state(xs)[0])
        th = np.where(xs > self.top, 0.0, th)
        return th if np.ndim(x) else float(th[0])

    def tau(self, x):
        t = self._state(x)[0]
        return t if np.ndim(x) else float(t[0])

    def pressure(self, x):
        """p(x) inside the integrated range (q - Phi); above it, the gas column."""
        st = self._state(x)
        p = st[5]
        return p if np.ndim(x) else float(p[0])

    def level(self, theta_level: Optional[float] = None) -> float:
        """Height where theta = theta_level (default theta0/2: the surface level)."""
        tl = 0.5 * self.theta0 if theta_level is None else theta_level
        if not 0.0 < tl < self.theta0:
            raise ValueError("theta_level must lie in (0, theta0)")
        return brentq(lambda x: self.theta(x) - tl, 0.0, self.top, xtol=1e-14, rtol=1e-14)

    @property
    def surface_level(self) -> float:
        return self.level()

    @property
    def equivalent_height(self) -> float:
        """inventory/theta_uniform: the height of a bed uniform at theta_uniform."""
        return self.inventory / self.theta_uniform

    def hat_average(self, faces: Sequence[float], n_gauss: int = 64) -> np.ndarray:
        """Cell values theta_i = (1/dx_i) int S_i theta dx with the solver's hat
        weights (S linear between centres, folded into the end cells in the
        half cells, doc/scheme.md 2.2/4.1): what an exact bed would write."""
        xf = np.asarray(faces, float)
        xc = 0.5 * (xf[1:] + xf[:-1])
        n = len(xc)
        out = np.zeros(n)
        gx, gw = np.polynomial.legendre.leggauss(n_gauss)

        def integ(a, b, wfun, sub=16):
            tot = 0.0
            edges = np.linspace(a, b, sub + 1)
            for lo, hi in zip(edges[:-1], edges[1:]):
                xs = 0.5 * (hi - lo) * gx + 0.5 * (hi + lo)
                tot += 0.5 * (hi - lo) * np.sum(gw * wfun(xs) * self.theta(xs))
            return tot

        out[0] += integ(xf[0], xc[0], lambda s: np.ones_like(s))
        out[-1] += integ(xc[-1], xf[-1], lambda s: np.ones_like(s))
        for k in range(1, n):
            a, b = xc[k - 1], xc[k]
            out[k - 1] += integ(a, b, lambda s, a=a, b=b: (b - s) / (b - a))
            out[k] += integ(a, b, lambda s, a=a, b=b: (s - a) / (b - a))
        return out / np.diff(xf)


def _bed_rhs(r, medium, stress, gas, mass_flux, inertia):
    """RHS d/dxi (xi = depth, downward) of (tau, q, V, B1, B2) and the pressure."""
    g, rho_s, M = medium.g, medium.rho_s, mass_flux

    def pressure_of(q, eps):
        if not inertia or M == 0.0:
            return q
        if gas is None:
            return q - M * M / (eps * medium.rho_g)
        p = q - M * M / (eps * gas.rho(q))
        for _ in range(4):  # fixed point: dPhi/dp = -Phi/(gamma p), tiny
            p = q - M * M / (eps * gas.rho(p))
        return p

    def rhs(_xi, y):
        tau, q = y[0], y[1]
        theta = stress.theta(tau)
        eps = 1.0 - theta
        G = stress.slope_of_tau(tau)
        p = pressure_of(q, eps)
        rho = medium.rho_g if gas is None else gas.rho(p)
        u = M / (eps * rho)
        phi = M * u if inertia else 0.0
        c2inv = 0.0 if gas is None else 1.0 / gas.sound_speed_sq(p)
        d = orourke_drag(r, eps, u, rho, medium)
        # [tau', p'] (x-derivatives) from the particle and gas balances
        a11, a12, r1 = 1.0, theta, theta * rho_s * (d * u - g)
        a21, a22 = phi / (eps * G), eps - phi * c2inv / rho
        r2 = -theta * rho_s * d * u - eps * rho * g
        det = a11 * a22 - a12 * a21
        dtau = (r1 * a22 - a12 * r2) / det
        dp = (a11 * r2 - a21 * r1) / det
        dphi = phi * (dtau / (G * eps) - dp * c2inv / rho)
        return np.array([-dtau, -(dp + dphi), theta, rho * g, theta * rho * g])

    return rhs, pressure_of


def steady_bed(U: float, inventory: float, r: float, medium: Medium,
               stress: SolidsStress = TABLE1_STRESS, gas: Optional[GasState] = None,
               column_length: float = 1.0, p_out: Optional[float] = None,
               rho_in: Optional[float] = None, inertia: bool = True,
               rtol: float = 1e-12, theta_top: float = 1e-18) -> SteadyBed:
    """Steady profile of a bed at rest with inventory [m3/m2] under the
    superficial velocity U at the distributor (0 <= U < v_t).

    gas None: incompressible fluid of density medium.rho_g, mass flux
    rho_g U.  gas GasState: isentropic gas, outlet pressure p_out (default
    p_ref), mass flux rho_in U with rho_in (default rho_ref) the density the
    inlet's superficial velocity refers to.  inertia: keep d(M u_G)/dx.
    """
    vt = terminal_velocity(r, medium)
    if not 0.0 <= U < vt:
        raise ValueError(f"U = {U}: a bed at rest needs 0 <= U < v_t = {vt}")
    if inventory <= 0.0:
        raise ValueError("inventory must be positive")
    if gas is None:
        rho_ref = medium.rho_g
        p_out = 0.0 if p_out is None else p_out
    else:
        rho_ref = gas.rho_ref
        p_out = gas.p_ref if p_out is None else p_out
    M = (rho_ref if rho_in is None else rho_in) * U
    rhs, pressure_of = _bed_rhs(r, medium, stress, gas, M, inertia)
    g = medium.g
    phi_out = M * M / (gas.rho(p_out) if gas else rho_ref) if inertia else 0.0
    q_out = p_out + phi_out

    def gas_column(x_top):
        """(q, B1) at x_top from the outlet down through clear gas (exact ODE, theta = 0)."""
        if gas is None:
            return q_out + rho_ref * g * (column_length - x_top), rho_ref * g * (column_length - x_top)
        if column_length - x_top <= 0.0:
            return q_out, 0.0
        s = solve_ivp(rhs, (0.0, column_length - x_top), [0.0, q_out, 0.0, 0.0, 0.0],
                      method="DOP853", rtol=1e-13, atol=1e-12)
        return s.y[1, -1], s.y[3, -1]

    tau_top = stress.tau(theta_top)
    # tail above the start: theta ~ theta_top exp(-lam (x - x_top))
    d0 = orourke_drag(r, 1.0, U, rho_ref, medium)
    lam = stress.theta_cp * ((medium.rho_s - rho_ref) * g - medium.rho_s * d0 * U) / stress.p_s
    v_top = theta_top / lam

    def event(_xi, y):
        return y[2] - inventory
    event.terminal = True
    event.direction = 1

    x_top = 0.5 * column_length
    for _ in range(8 if gas is not None else 1):
        q_top, b1_top = gas_column(x_top)
        y0 = [tau_top, q_top, v_top, b1_top, rho_ref * g * v_top]
        sol = solve_ivp(rhs, (0.0, 1.0e4), y0, method="DOP853", rtol=rtol,
                        atol=[1e-30, 1e-30, 1e-30, 1e-30, 1e-30],
                        events=event, dense_output=True)
        if sol.status != 1:
            raise RuntimeError(f"steady bed: inventory not reached ({sol.message})")
        depth = float(sol.t_events[0][0])
        if abs(depth - x_top) < 1e-13 * max(1.0, depth):
            x_top = depth
            break
        x_top = depth
    if x_top > column_length:
        raise ValueError(f"the bed ({x_top:.4g} m to its tail) does not fit the column")
    yb = sol.y_events[0][0]
    tau0, q0, v0, b1, b2 = yb
    theta0 = stress.theta(tau0)
    p0 = pressure_of(q0, 1.0 - theta0)
    rho0 = rho_ref if gas is None else gas.rho(p0)
    phi0 = M * M / ((1.0 - theta0) * rho0) if inertia else 0.0
    W = medium.rho_s * g * medium.buoyancy * inventory
    W_local = medium.rho_s * g * v0 - b2
    dp_bed = p0 - p_out - b1
    resid = dp_bed - (W_local - tau0 - (phi0 - phi_out))
    th_u = uniform_theta(M / rho0, r, medium) if U > 0.0 else float("nan")

    def dense(xi):
        st = sol.sol(xi)
        th = stress.theta(st[0])
        p = np.array([pressure_of(qq, 1.0 - tt) for qq, tt in
                      zip(np.atleast_1d(st[1]), np.atleast_1d(th))])
        return np.vstack([st, p])

    return SteadyBed(U=U, mass_flux=M, inventory=inventory, column_length=column_length,
                     theta0=theta0, tau0=tau0, p0=p0, p_out=p_out, gas_head=b1,
                     dp_bed=dp_bed, W=W, W_local=W_local, dphi=phi0 - phi_out,
                     mixture_residual=resid, theta_uniform=th_u, top=x_top,
                     stress=stress, _sol=dense)


def distributor_ratio(U: float, inventory: float, r: float, medium: Medium,
                      stress: SolidsStress = TABLE1_STRESS, **kw) -> float:
    """theta(distributor)/theta_uniform(U) of the steady bed (< 1)."""
    b = steady_bed(U, inventory, r, medium, stress, **kw)
    return b.theta0 / b.theta_uniform


def minimum_fluidization_velocity(inventory: float, r: float, medium: Medium,
                                  stress: SolidsStress = TABLE1_STRESS,
                                  within: float = 0.01, **kw) -> float:
    """U_mf of issue 13: theta(distributor) = (1 - within) theta_uniform(U),
    by bracketed root finding on the steady ODE."""
    vt = terminal_velocity(r, medium)
    target = 1.0 - within

    def h(U):
        return distributor_ratio(U, inventory, r, medium, stress, **kw) - target

    # bracket: scan up from the U that holds theta_cp uniformly
    u_cp = uniform_velocity(stress.theta_cp, r, medium)
    lo = 0.05 * u_cp
    if h(lo) >= 0.0:
        raise RuntimeError("ratio already within the band at the lowest U scanned")
    hi = lo
    while True:
        hi *= 1.5
        if hi >= vt:
            raise RuntimeError("no U_mf below the terminal velocity")
        if h(hi) > 0.0:
            break
        lo = hi
    return brentq(h, lo, hi, xtol=1e-14, rtol=1e-11)


def fluidization_curve(Us: Sequence[float], inventory: float, r: float, medium: Medium,
                       stress: SolidsStress = TABLE1_STRESS, **kw) -> List[SteadyBed]:
    """Steady beds for a sequence of superficial velocities (dp_bed against U)."""
    return [steady_bed(U, inventory, r, medium, stress, **kw) for U in Us]


# --------------------------------------------------------------------------
# Linear stability of the uniform zone
# --------------------------------------------------------------------------
def uniform_zone_modes(U: float, k: float, r: float, medium: Medium,
                       stress: SolidsStress, h: float = 1e-7) -> np.ndarray:
    """The two rates s [1/s] of a perturbation theta' exp(ikx + st)
    of the uniform zone at superficial velocity U, in the model the solver
    discretises: particle and fluid continuity, [5] and [2] with the drag
    F = theta rho_s D(eps, w) w of [6] (slip w = u_G - v), the stress [7],
    the fluid incompressible (total volume flux theta v + eps u_G = U).
    Eliminating the pressure between the two momentum equations,

        rho_s theta Dv/Dt = theta rho_G Du_G/Dt + F/eps - d tau/dx
                            - theta (rho_s - rho_G) g;

    linearised about v = 0, u_G = U/eps (F/eps = theta (rho_s - rho_G) g),
    with v' = -s theta'/(ik theta) and u_G' = (U/eps theta' - theta v')/eps,
    this is a quadratic in s. Re(s) < 0 for both: the uniform zone is
    stable at that wavelength (Wallis: the stress's dynamic waves outrun
    the kinematic ones); without a stress (G = 0) it is unstable at every
    k. The slow root travels at the kinematic speed f'(theta) as k -> 0."""
    th0 = uniform_theta(U, r, medium)
    eps0 = 1.0 - th0
    rs, rf, g = medium.rho_s, medium.rho_g, medium.g
    u0 = U / eps0

    def f(th, w):
        e = 1.0 - th
        return th * rs * orourke_drag(r, e, w, rf, medium) * w / e

    f_th = (f(th0 + h, u0) - f(th0 - h, u0)) / (2 * h)
    f_w = (f(th0, u0 * (1 + h)) - f(th0, u0 * (1 - h))) / (2 * h * u0)
    ik = 1j * k
    a1 = -1.0 / (ik * th0)             # v' = a1 s theta'
    b0, b1 = u0 / eps0, -th0 * a1 / eps0   # u_G' = (b0 + b1 s) theta'
    c2 = -rs * th0 * a1 + th0 * rf * b1
    c1 = th0 * rf * (b0 + ik * u0 * b1) + f_w * (b1 - a1)
    c0 = (th0 * rf * ik * u0 * b0 + f_w * b0 + f_th - ik * stress.slope(th0)
          - (rs - rf) * g)
    return np.roots([c2, c1, c0])


def uniform_zone_growth_rate(U: float, k: float, r: float, medium: Medium,
                             stress: SolidsStress) -> float:
    """Largest growth rate max Re(s) [1/s] of uniform_zone_modes."""
    return float(max(uniform_zone_modes(U, k, r, medium, stress).real))


# --------------------------------------------------------------------------
# Kinematic waves for a step in the inlet velocity
# --------------------------------------------------------------------------
def bed_flux(theta, U: float, r: float, medium: Medium):
    """Solids volume flux f(theta; U) = theta (U - eps w(eps)) [m/s] (signed)."""
    th = np.atleast_1d(np.asarray(theta, float))
    f = np.array([t * U + df.mono_flux(t, r, medium) for t in th])
    return f if np.ndim(theta) else float(f[0])


def bed_flux_derivative(theta: float, U: float, r: float, medium: Medium) -> float:
    """Characteristic (fan) speed f'(theta; U) = U + d(mono_flux)/d theta."""
    return U + df.mono_char_speed(theta, r, medium)


def shock_speed(theta_a: float, theta_b: float, U: float, r: float, medium: Medium) -> float:
    """Rankine-Hugoniot speed [f]/[theta] between two states."""
    return ((bed_flux(theta_a, U, r, medium) - bed_flux(theta_b, U, r, medium))
            / (theta_a - theta_b))


@dataclasses.dataclass(frozen=True)
class Wave:
    """One wave of a Riemann solution, left (below) to right (above).

    kind 'shock' (speed_lo == speed_hi) or 'fan'; theta_lo/theta_hi: the
    states on its lower/upper side; speeds signed.
    """

    kind: str
    theta_lo: float
    theta_hi: float
    speed_lo: float
    speed_hi: float


def riemann(theta_left: float, theta_right: float, U: float, r: float, medium: Medium,
            n_grid: int = 4001) -> List[Wave]:
    """Entropy solution of theta_t + f(theta; U)_x = 0 with theta_left below,
    theta_right above: the convex hull of f on [left, right] if left < right,
    the concave hull if left > right (Oleinik).  Hull on a grid of n_grid
    states, then every shock end that touches f inside the interval is
    refined by solving the tangency f'(c) = [f]/[theta] exactly."""
    a, b = float(theta_left), float(theta_right)
    if a == b:
        return []
    sgn = 1.0 if a < b else -1.0  # convex hull of sgn*f, traversed a -> b
    xs = np.linspace(min(a, b), max(a, b), n_grid)
    ys = sgn * bed_flux(xs, U, r, medium)
    hull = []  # lower convex hull (monotone chain), indices into xs
    for i in range(len(xs)):
        while len(hull) >= 2:
            i0, i1 = hull[-2], hull[-1]
            cross = (xs[i1] - xs[i0]) * (ys[i] - ys[i0]) - (ys[i1] - ys[i0]) * (xs[i] - xs[i0])
            if cross <= 0.0:
                hull.pop()
            else:
                break
        hull.append(i)
    pts = xs[hull]  # hull vertices, ascending theta
    if a > b:
        pts = pts[::-1]  # traversal a -> b
    # classify consecutive hull vertices: adjacent grid states -> fan, else shock
    step = abs(b - a) / (n_grid - 1)
    pieces = []
    for p, q in zip(pts[:-1], pts[1:]):
        kind = "fan" if abs(q - p) < 1.5 * step else "shock"
        if pieces and pieces[-1][0] == kind == "fan":
            pieces[-1][2] = q
        else:
            pieces.append([kind, p, q])
    waves: List[Wave] = []
    for k, (kind, p, q) in enumerate(pieces):
        if kind == "shock":
            # refine tangent ends (interior ends touching a fan)
            if k > 0 and pieces[k - 1][0] == "fan":
                other = q

                def tang(c, other=other):
                    return bed_flux_derivative(c, U, r, medium) - shock_speed(c, other, U, r, medium)
                lo, hi = sorted((p - 2 * step, p + 2 * step))
                lo, hi = max(lo, min(a, b)), min(hi, max(a, b))
                if tang(lo) * tang(hi) < 0.0:
                    p = brentq(tang, lo, hi, xtol=1e-15, rtol=1e-14)
                    pieces[k - 1][2] = p
            if k + 1 < len(pieces) and pieces[k + 1][0] == "fan":
                other = p

                def tang2(c, other=other):
                    return bed_flux_derivative(c, U, r, medium) - shock_speed(c, other, U, r, medium)
                lo, hi = sorted((q - 2 * step, q + 2 * step))
                lo, hi = max(lo, min(a, b)), min(hi, max(a, b))
                if tang2(lo) * tang2(hi) < 0.0:
                    q = brentq(tang2, lo, hi, xtol=1e-15, rtol=1e-14)
                    pieces[k + 1][1] = q
            pieces[k][1], pieces[k][2] = p, q
    for kind, p, q in pieces:
        if kind == "shock":
            s = shock_speed(p, q, U, r, medium)
            waves.append(Wave("shock", p, q, s, s))
        else:
            waves.append(Wave("fan", p, q, bed_flux_derivative(p, U, r, medium),
                              bed_flux_derivative(q, U, r, medium)))
    return waves


@dataclasses.dataclass(frozen=True)
class InletStep:
    """Kinematic response of a uniform bed (theta1 at U1, at rest) to U1 -> U2.

    surface_velocity: U2 - U1 (the bulk and the surface move with it);
    bottom: waves from the distributor state theta2 (below) to theta1 (one
    shock when both states lie on the concave side of f, theta > 2/(n+1) =
    0.354 without the Re term; one fan when both lie on the convex side;
    otherwise a fan-shock compound wave, the shock tangent to the fan);
    top: the waves at the surface (theta1 below, clear fluid above);
    t_meet: first contact of the surface with the fastest bottom edge (after
    it, with a single bottom shock, the bed rests at H2);
    H1, H2: uniform heights before and after.
    """

    U1: float
    U2: float
    theta1: float
    theta2: float
    surface_velocity: float
    bottom: Tuple[Wave, ...]
    top: Tuple[Wave, ...]
    H1: float
    H2: float
    t_meet: float


def inlet_step(U1: float, U2: float, inventory: float, r: float, medium: Medium) -> InletStep:
    """Kinematic (drift-flux) fronts after a step U1 -> U2 of the inlet velocity."""
    th1 = uniform_theta(U1, r, medium)
    th2 = uniform_theta(U2, r, medium)
    bottom = tuple(riemann(th2, th1, U2, r, medium))
    top = tuple(riemann(th1, 0.0, U2, r, medium))
    h1, h2 = inventory / th1, inventory / th2
    vs = U2 - U1
    # first contact of the surface (moving with the bulk while the top wave is
    # one shock) with the fastest edge of the bottom waves
    lead = max(w.speed_hi for w in bottom)
    v_top = top[0].speed_lo if len(top) == 1 and top[0].kind == "shock" else math.nan
    t_meet = h1 / (lead - v_top) if lead > v_top else math.nan
    return InletStep(U1=U1, U2=U2, theta1=th1, theta2=th2, surface_velocity=vs,
                     bottom=bottom, top=top, H1=h1, H2=h2, t_meet=t_meet)


# --------------------------------------------------------------------------
# Table and figures
# --------------------------------------------------------------------------
def reference_table() -> List[Tuple[str, str, float, str]]:
    """(case, quantity, value, note) rows."""
    rows: List[Tuple[str, str, float, str]] = []
    add = rows.append
    m, r, V, st = CURVE_MEDIUM, CURVE_RADIUS, CURVE_INVENTORY, TABLE1_STRESS
    vt = terminal_velocity(r, m)
    add(("curve", "terminal velocity v_t [m/s]", vt, "0.0999 (ratio kept)"))
    add(("curve", "model RZ exponent 2 + n1", model_rz_exponent(m), "4.65"))
    add(("curve", "W = rho_s g b V [Pa]", m.rho_s * m.g * m.buoyancy * V, "V 0.1 m3/m2"))
    add(("curve", "U holding theta_cp uniformly [m/s]", uniform_velocity(st.theta_cp, r, m), ""))
    umf = minimum_fluidization_velocity(V, r, m, st)
    add(("curve", "U_mf (incompressible) [m/s]", umf, "theta0 = 0.99 theta_u"))
    umf_c = minimum_fluidization_velocity(V, r, m, st, gas=CURVE_GAS)
    add(("curve", "U_mf (gas pRef 1e5, M = rho_ref U) [m/s]", umf_c, ""))
    b = steady_bed(umf, V, r, m, st)
    add(("curve", "theta_u at U_mf", b.theta_uniform, ""))
    add(("curve", "theta0 at U_mf", b.theta0, ""))
    add(("curve", "dp_bed at U_mf [Pa]", b.dp_bed, f"W - tau0 = {b.W - b.tau0:.6g}"))
    add(("curve", "surface (theta0/2) at U_mf [m]", b.surface_level, ""))
    for U in (0.25 * umf, 0.5 * umf, 2 * umf, 5 * umf, 0.005, 0.01, 0.02, 0.03):
        b = steady_bed(U, V, r, m, st)
        tag = f"U={U:.4g}"
        add(("curve", f"{tag} theta_u", b.theta_uniform, ""))
        add(("curve", f"{tag} theta0", b.theta0, ""))
        add(("curve", f"{tag} tau0 [Pa]", b.tau0, ""))
        add(("curve", f"{tag} dp_bed [Pa]", b.dp_bed, f"mix resid {b.mixture_residual:.1e}"))
        add(("curve", f"{tag} surface level [m]", b.surface_level,
             f"V/theta_u {b.equivalent_height:.5g}"))
    U = 0.02
    bg = steady_bed(U, V, r, m, st, gas=CURVE_GAS)
    bi = steady_bed(U, V, r, m, st)
    add(("curve", "U=0.02 theta0 gas pRef 1e5 (M = rho_ref U)", bg.theta0, f"incompr. {bi.theta0:.6g}"))
    add(("curve", "U=0.02 surface gas pRef 1e5 [m]", bg.surface_level, f"incompr. {bi.surface_level:.6g}"))
    # liquid bed
    lm, lr, lV, ls = WATER_GLASS, LIQUID_RADIUS, LIQUID_INVENTORY, LIQUID_STRESS
    lvt = terminal_velocity(lr, lm)
    ret = terminal_reynolds(lr, lm)
    vt_sn = schiller_naumann_terminal(lr, lm)
    add(("liquid", "terminal velocity [6] [m/s]", lvt, f"Re_t {ret:.4g}"))
    add(("liquid", "terminal velocity Schiller-Naumann [m/s]", vt_sn, ""))
    add(("liquid", "Ar", archimedes(lr, lm), ""))
    n_rz = rz_exponent_richardson_zaki(ret)
    n_rowe = rz_exponent_rowe(ret)
    n_kr = rz_exponent_khan_richardson(archimedes(lr, lm))
    add(("liquid", "n Richardson-Zaki 1954", n_rz, ""))
    add(("liquid", "n Rowe 1987", n_rowe, ""))
    add(("liquid", "n Khan-Richardson 1989", n_kr, ""))
    lumf = minimum_fluidization_velocity(lV, lr, lm, ls)
    add(("liquid", "U_mf [m/s]", lumf, f"theta_cp {ls.theta_cp}"))
    for frac in (0.2, 0.4, 0.6, 0.8):
        U = frac * lvt
        b = steady_bed(U, lV, lr, lm, ls)
        tag = f"U={frac:.1f}v_t={U:.4g}"
        add(("liquid", f"{tag} theta_u model", b.theta_uniform,
             f"n_eff {effective_exponent(b.theta_uniform, lr, lm):.3f}"))
        add(("liquid", f"{tag} theta RZ-Rowe (v_t S-N)", rz_theta(U, vt_sn, n_rowe), ""))
        add(("liquid", f"{tag} theta0", b.theta0, ""))
        add(("liquid", f"{tag} surface level [m]", b.surface_level,
             f"V/theta_u {b.equivalent_height:.5g}"))
        add(("liquid", f"{tag} dp_bed [Pa]", b.dp_bed,
             f"W-tau0-dphi {b.W - b.tau0 - b.dphi:.6g}"))
    # inlet step (table-1 bed)
    for U1, U2 in ((0.01, 0.02), (0.02, 0.01), (0.005, 0.01)):
        s = inlet_step(U1, U2, V, r, m)
        tag = f"step {U1}->{U2}"
        add(("step", f"{tag} theta1 -> theta2", s.theta1, f"{s.theta2:.6g}"))
        add(("step", f"{tag} surface velocity", s.surface_velocity, ""))
        for w in s.bottom:
            add(("step", f"{tag} bottom {w.kind} speed", w.speed_lo,
                 "" if w.kind == "shock" else f"to {w.speed_hi:.6g}"))
        add(("step", f"{tag} H1 -> H2 [m]", s.H1, f"{s.H2:.6g}"))
        add(("step", f"{tag} t_meet [s]", s.t_meet, ""))
    for U1, U2 in ((0.2 * lvt, 0.4 * lvt), (0.4 * lvt, 0.2 * lvt)):
        s = inlet_step(U1, U2, lV, lr, lm)
        tag = f"liquid step {U1:.4g}->{U2:.4g}"
        add(("step", f"{tag} theta1 -> theta2", s.theta1, f"{s.theta2:.6g}"))
        for w in s.bottom:
            add(("step", f"{tag} bottom {w.kind} speed", w.speed_lo,
                 "" if w.kind == "shock" else f"to {w.speed_hi:.6g}"))
        add(("step", f"{tag} surface velocity", s.surface_velocity, ""))
        add(("step", f"{tag} H1 -> H2 [m]", s.H1, f"{s.H2:.6g}"))
    return rows


def plots(outdir: str) -> List[str]:
    """Example figures for the three proposed tutorials; returns the files."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(outdir, exist_ok=True)
    files = []
    # fluidizationCurve
    m, r, V, st = CURVE_MEDIUM, CURVE_RADIUS, CURVE_INVENTORY, TABLE1_STRESS
    umf = minimum_fluidization_velocity(V, r, m, st)
    Us = np.concatenate([np.linspace(0, 3 * umf, 25)[1:], np.linspace(3.2 * umf, 0.03, 20)])
    beds = fluidization_curve(Us, V, r, m, st)
    W = beds[0].W
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    ax[0].plot(np.r_[0, Us], np.r_[0, [b.dp_bed for b in beds]], "k-", label="steady ODE: dp_bed")
    ax[0].axhline(W, color="r", ls="--", label=f"W = {W:.1f} Pa")
    ax[0].axvline(umf, color="b", ls=":", label=f"U_mf = {umf:.4g} m/s")
    ax[0].set_xlim(0, 0.03)
    ax[0].set_xscale("symlog", linthresh=umf, linscale=2)
    ax[0].set_xlabel("U [m/s]")
    ax[0].set_ylabel("pressure drop across the bed [Pa]")
    ax[0].legend(loc="lower right")
    ax[0].set_title("fluidizationCurve: table-1 particles, V = 0.1 m3/m2")
    for U in (0.5 * umf, umf, 0.005, 0.02):
        b = steady_bed(U, V, r, m, st)
        x = np.linspace(0, min(1.0, b.top), 600)
        ax[1].plot(b.theta(x), x, label=f"U = {U:.3g}")
    ax[1].set_xlabel("theta")
    ax[1].set_ylabel("x [m]")
    ax[1].legend()
    ax[1].set_title("steady bed profiles")
    fig.tight_layout()
    f = os.path.join(outdir, "fluidizationCurve.png")
    fig.savefig(f, dpi=110)
    plt.close(fig)
    files.append(f)
    # liquidFluidizedBed
    lm, lr, lV, ls = WATER_GLASS, LIQUID_RADIUS, LIQUID_INVENTORY, LIQUID_STRESS
    lvt = terminal_velocity(lr, lm)
    vt_sn = schiller_naumann_terminal(lr, lm)
    ret = terminal_reynolds(lr, lm)
    Us = np.linspace(0.02, 0.9, 40) * lvt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    ax[0].plot(Us, [uniform_theta(U, lr, lm) for U in Us], "k-", label="model [6] with Re term")
    ax[0].plot(Us, [uniform_theta(U, lr, lm.with_(re_term=False)) for U in Us], "k:",
               label="model without Re term")
    for n, lab in ((rz_exponent_rowe(ret), "Rowe"), (rz_exponent_khan_richardson(archimedes(lr, lm)), "Khan-Richardson"),
                   (rz_exponent_richardson_zaki(ret), "R-Z 1954")):
        ax[0].plot(Us, [rz_theta(U, vt_sn, n) for U in Us], "--", label=f"RZ n={n:.2f} ({lab})")
    ax[0].set_xlabel("U [m/s]")
    ax[0].set_ylabel("theta (uniform zone)")
    ax[0].set_ylim(0, ls.theta_cp)
    ax[0].legend(fontsize=8)
    ax[0].set_title("liquidFluidizedBed: 1 mm glass in water")
    for frac in (0.2, 0.4, 0.6, 0.8):
        b = steady_bed(frac * lvt, lV, lr, lm, ls)
        x = np.linspace(0, min(1.0, b.top), 800)
        ax[1].plot(b.theta(x), x, label=f"U = {frac:.1f} v_t")
    ax[1].set_xlabel("theta")
    ax[1].set_ylabel("x [m]")
    ax[1].legend()
    fig.tight_layout()
    f = os.path.join(outdir, "liquidFluidizedBed.png")
    fig.savefig(f, dpi=110)
    plt.close(fig)
    files.append(f)
    # inlet step: x-t diagram
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for k, (U1, U2) in enumerate(((0.01, 0.02), (0.02, 0.01))):
        s = inlet_step(U1, U2, V, r, m)
        t_end = 2.0 * (s.t_meet if math.isfinite(s.t_meet) else 10.0)
        t = np.linspace(0, t_end, 200)
        surf = np.where(t < s.t_meet, s.H1 + s.surface_velocity * t, s.H2)
        ax[k].plot(t, surf, "k-", label="surface")
        for w in s.bottom:
            for sp in {w.speed_lo, w.speed_hi}:
                tt = t[t <= (s.t_meet if math.isfinite(s.t_meet) else t_end)]
                ax[k].plot(tt, sp * tt, "r-" if w.kind == "shock" else "b--",
                           label=f"bottom {w.kind} {sp:.4g} m/s")
        ax[k].set_xlabel("t [s]")
        ax[k].set_ylabel("x [m]")
        ax[k].set_title(f"inlet step U {U1} -> {U2} m/s (theta {s.theta1:.3f} -> {s.theta2:.3f})")
        ax[k].legend(fontsize=8)
    fig.tight_layout()
    f = os.path.join(outdir, "inletStep.png")
    fig.savefig(f, dpi=110)
    plt.close(fig)
    files.append(f)
    return files


if __name__ == "__main__":
    print(f"{'case':<7}{'quantity':<52}{'value':>14}   note")
    for case, name, value, note in reference_table():
        print(f"{case:<7}{name:<52}{value:>14.6g}   {note}")
    if "--plots" in sys.argv:
        out = sys.argv[sys.argv.index("--plots") + 1]
        for f in plots(out):
            print("wrote", f)
