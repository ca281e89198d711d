"""A suspension setup: the four suspension scales chosen for comfort under limits.

* :func:`optimise_setup` chooses the front and rear stiffness and damping scales
  (:data:`bajanb.identification.SCALE_NAMES`) for comfort (or road holding) under travel,
  sag (:func:`static_sag`) and road-holding limits (:data:`DEFAULT_LIMITS`), with the Pareto
  front of comfort against road holding, and confirms the chosen point by a time-domain
  run (:func:`seat_aw_time_domain`, :func:`bajanb.simulation.simulate`), as a
  :class:`SetupResult`.

The model is the frequency-domain one of :mod:`bajanb.spectral` (stationary random
vibration of the linear 8-DoF car of Section 2.2 on an ISO 8608 road). The car to start
from is typically the one :mod:`bajanb.identification` found from a log
(:mod:`bajanb.logs`) on the road :mod:`bajanb.roughness` classified.
:mod:`bajanb.measured` re-exports all four.

Public functions import only numpy and scipy.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.optimize

from .comfort import rms, weight, weighting_response
from .design import coilover_margins, scale_suspension, spring_check
from .droptest import _stop_reference, bottom_out_height, drop_test
from .fullcar import (
    BAJA,
    GRAVITY,
    FullCarParameters,
    matrices,
    static_wheel_loads,
    suspension_rows,
    tire_damping,
    tire_stiffness,
)
from .identification import SCALE_NAMES
from .logs import _band, _positive
from .road import ISO_BAND, _array, _real, _whole, roughness_coefficient
from .simulation import simulate
from .spectral import wheel_input_spectrum
from .wheelhop import ConvergenceError

# --------------------------------------------------------------------------- setup


DEFAULT_LIMITS = {
    "travel": (0.254, 0.305),
    "coil_bind": (0.33, 0.40),
    "drop_height": 0.6,
    "tire_load": None,
    "scales": (0.25, 4.0),
}
"""Limits of :func:`~bajanb.setup_optimisation.optimise_setup`, those of a Baja coil-over.

* ``"travel"``: total wheel travel, full droop to full bump, front and rear, m: 10 in and
  12 in. Baja SAE cars carry 10 to 12 in (0.25 to 0.30 m) at the front and 12 to 14 in
  (0.30 to 0.36 m) at the rear; the Baja SAE Design Spec Sheet's sample car (2013) has
  6 in of jounce and 4 in of rebound at the front, 7 in and 5 in at the rear, on Fox
  Podium coil-overs at motion ratios 0.5 and 0.6.
* ``"coil_bind"``: the spring's compression from its free length to coil bind, at the
  wheel, front and rear, m: 1.3 times the travel, so that a spring preloaded by up to 30 %
  of the travel does not bind at full bump (an assumption, not a measured number: a
  team sizes its springs so, and puts its own numbers here).
* ``"drop_height"``: the landing the bump travel must take without bottoming out,
  as an equivalent drop (:func:`bajanb.droptest.bottom_out_height`), m: 0.6 m, notebook
  11's 0.4 m jump as an equivalent drop (not the endurance lap's jump, which is milder).
* ``"tire_load"``: largest dynamic tire-load r.m.s. over static load, or None (default)
  for none: on rough roads a Baja tire leaves the ground now and then, and the Pareto
  front shows the price of keeping it down (1/3: a Gaussian tire load goes negative
  0.13 % of the time, P(Z < -3)).
* ``"scales"``: the range of each scale.
"""

OPTIMUM_FTOL = 1e-7
"""SLSQP's ``ftol`` for the comfort and road-holding optima and the Pareto points, in the
objective's unit (m/s^2 of seat a_w, or tire-load ratio): the optimum is flat, so 1e-7 moves
the printed a_w (3 figures) and scales (2 figures) of notebooks 09 and 13 by nothing, at
about 30 % fewer model evaluations than 1e-10."""

LANDING_DT = 2e-3
"""Time step of the landing's drop tests in :func:`optimise_setup`, s (the peak within
0.15 % of 0.2 ms's, scales 0.25 to 4)."""


def static_sag(params=BAJA, gravity=GRAVITY):
    """Static compression of each suspension under the car's weight, m, shape (4,) FR, FL, RL, RR.

    From K z_s = -g m (as :func:`bajanb.fullcar.static_wheel_loads`), sag = -(body
    corner - wheel) at rest.

    Parameters
    ----------
    params : FullCarParameters, optional
    gravity : float, optional
        m/s^2.

    Returns
    -------
    ndarray, shape (4,)
        Static sag of the suspensions FR, FL, RL, RR in m (compression positive).

    Examples
    --------
    Front: (front tire load - wheel weight) / k2 (about 3.8 cm for Table 2's car):

    >>> sag = static_sag()
    >>> front = (static_wheel_loads()[0] - 9.72 * GRAVITY) / 14420.0
    >>> bool(abs(sag[0] / front - 1) < 1e-9)
    True
    """
    static_wheel_loads(params, gravity)  # checks params and gravity: a car that can stand
    M, _, K = matrices(params)
    weights = np.zeros(8)
    weights[[0, 1, 4, 5, 6, 7]] = -np.diag(M)[[0, 1, 4, 5, 6, 7]] * gravity
    with np.errstate(all="ignore"):
        sag = -(suspension_rows(params) @ np.linalg.solve(K, weights))
    if not np.all(np.isfinite(sag)):
        raise ValueError("params: the static sag is not finite (K is numerically singular)")
    return sag


def _quadratic(T, S):
    """Diagonal of T S T^H per frequency, real, shape (F, P), for T (F, P, 4) and S (F, 4, 4)."""
    return np.real(np.sum((T @ S) * np.conj(T), axis=-1))


def _track_factors(S):
    """gd, root, delay (F,) of S = gd D [[1, root], [root, 1]] D^H (wheel_input_spectrum's form).

    D takes the right and left tracks to the wheels FR, FL, RL, RR: 1 on FR and FL, the
    rear's delay on RR and RL; gd is a track's PSD (m^2/Hz) and root the square root of
    the two tracks' coherence.
    """
    gd = np.real(S[:, 0, 0])
    inside = gd > 0
    safe = np.where(inside, gd, 1.0)
    root = np.where(inside, np.real(S[:, 1, 0]) / safe, 0.0)
    delay = np.where(inside, S[:, 3, 0] / safe, 1.0)
    return gd, root, delay


def _quadratic_on_tracks(T, factors):
    """:func:`_quadratic` (T S T^H's diagonal, (F, P)) for S given by :func:`_track_factors`."""
    gd, root, delay = factors
    right = T[..., 0] + delay[:, None] * T[..., 3]
    left = T[..., 1] + delay[:, None] * T[..., 2]
    both = np.real(right * np.conj(left))
    return gd[:, None] * (
        right.real**2 + right.imag**2 + left.real**2 + left.imag**2 + 2 * root[:, None] * both
    )


def _trapezoid_weights(f):
    """Weights w (F,) with w @ y = np.trapezoid(y, f), in Hz."""
    half = np.diff(f) / 2
    weights = np.zeros(f.size)
    weights[:-1] += half
    weights[1:] += half
    return weights


_ROWS_PER_PRODUCT = 64  # rows of each complex product in _rows_times: OpenBLAS threads
# a complex product of more rows, which is many times slower on a busy machine


def _rows_times(a, b):
    """a @ b for complex a (F, k) and b (k, m), as a stack of small products, shape (F, m)."""
    blocks = -(-a.shape[0] // _ROWS_PER_PRODUCT)
    padded = np.zeros((blocks * _ROWS_PER_PRODUCT, a.shape[1]), dtype=complex)
    padded[: a.shape[0]] = a
    product = padded.reshape(blocks, _ROWS_PER_PRODUCT, -1) @ b
    return product.reshape(-1, b.shape[1])[: a.shape[0]]


def _state_modes(M, C, K):
    """Eigenvalues (16,) and right eigenvectors (16, 16) of x' = A x, x = (z, z').

    A = [[0, I], [-M^-1 K, -M^-1 C]] for the diagonal mass matrix M of
    :func:`bajanb.fullcar.matrices`, in 1/s.
    """
    mass = np.diag(M)
    state = np.zeros((16, 16))
    state[:8, 8:] = np.eye(8)
    state[8:, :8] = -K / mass[:, None]
    state[8:, 8:] = -C / mass[:, None]
    return np.linalg.eig(state)


def _modal_outputs(car):
    """Poles and modal residues of the seat, the suspensions and the wheels per road input.

    The state-space form x' = A x of the 8-DoF car (x = (z, z')) has eigenvalues
    lambda_k and right eigenvectors V, so (s^2 M + s C + K)^-1 = V_z diag(1 / (s -
    lambda_k)) (V^-1)_z' M^-1; with the tire coupling k_t + s c_t on the wheel rows, and
    since sum_k V_z,k (V^-1)_k,z' = 0,

        H(s) = sum_k R_k / (s - lambda_k),   R_k = V_z,k (V^-1)_k,z' M^-1 E (k_t + lambda_k c_t),

    the transmissibility of :func:`bajanb.spectral.road_transmissibility` as a sum over
    the 16 modes (s = i 2 pi f).

    Parameters
    ----------
    car : FullCarParameters

    Returns
    -------
    poles : ndarray of complex, shape (16,)
        lambda_k, 1/s.
    residues : ndarray of complex, shape (16, 36)
        R_k of the 9 outputs (seat z1, the suspensions FR, FL, RL, RR of
        :func:`bajanb.fullcar.suspension_rows`, the wheels z5..z8) per road input FR, FL,
        RL, RR, flattened output-major; m/m per s.
    """
    M, C, K = matrices(car)
    mass = np.diag(M)
    poles, V = _state_modes(M, C, K)
    to_wheels = np.linalg.inv(V)[:, 12:16] / mass[4:8]  # (V^-1)_k,z' M^-1 E, (16, 4)
    inputs = to_wheels * (tire_stiffness(car) + poles[:, None] * tire_damping(car))
    outputs = np.vstack([np.eye(8)[:1], suspension_rows(car), np.eye(8)[4:8]]) @ V[:8]
    return poles, (outputs.T[:, :, None] * inputs[:, None, :]).reshape(16, 36)


def _contact_step(M, C, K, load, dt, u, v, a):
    """One average-acceleration Newmark step of M a + C v + K u = load, (u, v, a) (8,) each."""
    c0, c1 = 4 / dt**2, 2 / dt
    effective = K + c0 * M + c1 * C
    history = M @ (c0 * u + (4 / dt) * v + a) + C @ (c1 * u + v)
    u_next = np.linalg.solve(effective, load + history)
    a_next = c0 * (u_next - u) - (4 / dt) * v - a
    return u_next, v + dt / 2 * (a + a_next)


def _landing_on_four_tires(car, height, duration, dt):
    """Peak compression of :func:`~bajanb.droptest.drop_test`'s landing by its closed form, m.

    The car falls freely (every spring at its free length) until the step whose wheels
    are below the ground; from there, while every tire pushes, the car is the linear
    8-DoF one of :func:`bajanb.fullcar.matrices` under its weight, and average-acceleration
    Newmark is the trapezoidal rule on x = (u, v): x[m] - x* = V diag(mu^m) V^-1 (x[0] -
    x*) with mu = (1 + dt lambda / 2) / (1 - dt lambda / 2) of the poles lambda (x* the
    equilibrium on the tires), the same steps as drop_test's.

    Parameters
    ----------
    car : FullCarParameters
    height, duration, dt : float
        As in drop_test, m, s, s.

    Returns
    -------
    ndarray, shape (4,), or None
        The largest compression from the static ride position over drop_test's steps,
        FR, FL, RL, RR, m; None when a tire leaves the ground (or does not land) within
        `duration`: then only drop_test's unilateral tires give it.
    """
    steps = round(duration / dt)
    fall = height - GRAVITY * (np.arange(steps) * dt) ** 2 / 2  # free fall, m
    if not np.any(fall < 0):
        return None
    j = int(np.argmax(fall < 0)) - 1  # the last step in the air
    M, C, K = matrices(car)
    translations = np.array([0, 1, 4, 5, 6, 7])
    load, u, v, a = np.zeros(8), np.zeros(8), np.zeros(8), np.zeros(8)
    load[translations] = -np.diag(M)[translations] * GRAVITY
    u[translations], v[translations], a[translations] = fall[j], -GRAVITY * j * dt, -GRAVITY
    u, v = _contact_step(M, C, K, load, dt, u, v, a)
    poles, V = _state_modes(M, C, K)
    rest = np.linalg.solve(K, load)
    amplitudes = np.linalg.solve(V, np.concatenate([u - rest, v]))
    mu = (1 + dt * poles / 2) / (1 - dt * poles / 2)
    powers = mu ** np.arange(steps - 1 - j)[:, None] * amplitudes  # (steps - 1 - j, 16)
    rows = suspension_rows(car)
    wheels = np.real(powers @ V[[4, 5, 6, 7, 12, 13, 14, 15]].T)
    wheels[:, :4] += rest[4:8]
    pushing = -tire_stiffness(car) * wheels[:, :4] - tire_damping(car) * wheels[:, 4:]
    if not (np.all(wheels[:, :4] < 0) and np.all(pushing > 0)):
        return None
    stretch = np.real(powers @ (rows @ V[:8]).T) + rows @ rest
    reference = _stop_reference(car, None, None, GRAVITY)
    return np.maximum(reference, (reference - stretch).max(axis=0))


class _RideModel:
    """Seat a_w, travel and tire-load r.m.s. of a car over several speeds (internal, fast).

    The transmissibility is the sum over modes of :func:`_modal_outputs` (the metrics
    within 1e-11 of those from :func:`bajanb.spectral.road_transmissibility`'s solve),
    integrated by the trapezoidal rule; the landing is :func:`_landing_on_four_tires`
    while every tire pushes, :func:`bajanb.droptest.drop_test` otherwise.
    """

    def __init__(self, road, speeds, params, points):
        self.params = params
        self.gd0 = roughness_coefficient(road)
        self.speeds = speeds
        self.grids = []
        for v in speeds:
            f = np.geomspace(ISO_BAND[0] * v, ISO_BAND[1] * v, points)
            S = wheel_input_spectrum(f, v, self.gd0, params.wheelbase)
            wk = np.abs(weighting_response(f, "Wk")) ** 2
            self.grids.append((f, S, wk))
        self.f = np.concatenate([g[0] for g in self.grids])
        self.tracks = _track_factors(np.concatenate([g[1] for g in self.grids]))
        self.weights = np.zeros((len(speeds), self.f.size))  # trapezoid per speed, Hz
        self.seat_weights = np.zeros((len(speeds), self.f.size))  # with (2 pi f)^4 |Wk|^2
        for k, (f, _, wk) in enumerate(self.grids):
            at = slice(k * points, (k + 1) * points)
            self.weights[k, at] = _trapezoid_weights(f)
            self.seat_weights[k, at] = self.weights[k, at] * (2 * np.pi * f) ** 4 * wk
        self.evaluations = 0

    def metrics(self, scales):
        """(seat a_w per speed (S,), travel rms (S, 4), tire load rms / static (S, 4), sag (4,))."""
        car = scale_suspension(self.params, *scales)
        self.evaluations += 1
        s = 2j * np.pi * self.f
        poles, residues = _modal_outputs(car)
        outputs = _rows_times(1.0 / (s[:, None] - poles), residues).reshape(-1, 9, 4)
        tires = tire_stiffness(car) + s[:, None] * tire_damping(car)
        outputs[:, 5:] = tires[:, :, None] * (np.eye(4) - outputs[:, 5:])  # tire loads, N/m
        psd = _quadratic_on_tracks(outputs, self.tracks)  # (F, 9)
        seat = np.sqrt(self.seat_weights @ psd[:, 0])
        travel = np.sqrt(self.weights @ psd[:, 1:5])
        tire = np.sqrt(self.weights @ psd[:, 5:]) / static_wheel_loads(car)
        return seat, travel, tire, static_sag(car)

    def landing(self, scales, height):
        """Peak compression from ride height of each corner landing from `height`, m (4,)."""
        car = scale_suspension(self.params, *scales)
        duration = np.sqrt(2 * height / GRAVITY) + 0.4  # the peak: within 0.3 s of landing
        peak = _landing_on_four_tires(car, height, duration, LANDING_DT)
        if peak is not None:
            return np.maximum(peak, 0.0)
        try:
            run = drop_test(car, height, duration, LANDING_DT)
        except ConvergenceError:  # a hard landing: Newton-Raphson wants shorter steps
            run = drop_test(car, height, duration, LANDING_DT / 4)
        return np.maximum(run.compression.max(axis=0), 0.0)


@dataclass(frozen=True)
class SetupResult:
    """The setup :func:`~bajanb.setup_optimisation.optimise_setup` chose, with its Pareto front.

    Attributes
    ----------
    scales : dict of str to float
        The four suspension scales of :data:`bajanb.identification.SCALE_NAMES`, dimensionless.
    params : FullCarParameters
        The car with them.
    objective : str
    speeds : tuple of float
        m/s.
    seat_aw : float
        Seat Wk r.m.s. over the speeds (root mean square of the per-speed values), m/s^2.
    seat_aw_per_speed : ndarray, shape (S,)
        m/s^2.
    tire_load_ratio : float
        Largest dynamic tire-load r.m.s. over static load, over wheels and speeds.
    travel_3sigma : float
        Largest 3 sigma suspension travel, m.
    sag : float
        Largest sag from full droop to ride height with the preload, m.
    binding : tuple of str
        Limits met with equality (within 0.5 % of the travel) at the optimum: keys of
        :data:`DEFAULT_LIMITS`, or "droop" (the springs too stiff to sag 3 sigma).
    baseline : dict of str to float
        "seat_aw", "tire_load_ratio", "travel_3sigma" and "sag" (its spring's compression
        at rest, no preload) for `params` unscaled.
    pareto_seat_aw, pareto_tire_load : ndarray, shape (P,)
        Pareto front: the best seat a_w (m/s^2) for each bound on the tire-load ratio.
    pareto_scales : ndarray, shape (P, 4)
    time_domain_seat_aw : ndarray, shape (S,) or None
        Seat a_w of :func:`bajanb.simulation.simulate` at each speed, m/s^2.
    time_domain_difference : float or None
        Largest relative difference, time against frequency domain.
    evaluations : int
        Model evaluations used.
    limits : dict
        The limits used.
    preload : ndarray, shape (4,)
        Spring preload at full droop, N, FR, FL, RL, RR: it sets the ride height (the
        sag in the middle of what the limits leave) and leaves the rates alone.
    bump_travel : ndarray, shape (4,)
        Travel from ride height to full bump, m (the droop travel is the sag).
    bottom_out_height : float
        Lowest drop at which a corner uses its bump travel
        (:func:`bajanb.droptest.bottom_out_height`), m; >= ``limits["drop_height"]``.
    ride_frequency : ndarray, shape (4,)
        sqrt(k / m_corner) / (2 pi) of the chosen springs, Hz (:func:`bajanb.design.spring_check`).
    """

    scales: dict
    params: FullCarParameters
    objective: str
    speeds: tuple
    seat_aw: float
    seat_aw_per_speed: np.ndarray
    tire_load_ratio: float
    travel_3sigma: float
    sag: float
    binding: tuple
    baseline: dict
    pareto_seat_aw: np.ndarray
    pareto_tire_load: np.ndarray
    pareto_scales: np.ndarray
    time_domain_seat_aw: np.ndarray | None = None
    time_domain_difference: float | None = None
    evaluations: int = 0
    limits: dict = field(default_factory=dict)
    preload: np.ndarray = field(default_factory=lambda: np.zeros(4))
    bump_travel: np.ndarray = field(default_factory=lambda: np.zeros(4))
    bottom_out_height: float = float("nan")
    ride_frequency: np.ndarray = field(default_factory=lambda: np.zeros(4))


def _pair(name, value):
    """A (front, rear) pair of lengths in m, > 0 and <= 2; a single length for both."""
    value = np.broadcast_to(_array(name, value, low=0.0, above=True), (2,))
    if value.max() > 2.0:
        raise ValueError(f"{name} must be at most 2 m, got {value!r}")
    return (float(value[0]), float(value[1]))


def _check_limits(limits):
    merged = dict(DEFAULT_LIMITS)
    if limits is not None:
        if not isinstance(limits, dict):
            raise TypeError(f"limits must be a dict, got {type(limits).__name__}")
        for key in limits:
            if key not in DEFAULT_LIMITS:
                raise ValueError(f"limits: unknown key {key!r}; known: {', '.join(DEFAULT_LIMITS)}")
        merged.update(limits)
    for key in ("travel", "coil_bind"):
        merged[key] = _pair(f"limits[{key!r}]", merged[key])
    if any(c < t for c, t in zip(merged["coil_bind"], merged["travel"], strict=True)):
        raise ValueError(
            f"limits['coil_bind'] = {merged['coil_bind']} m must be at least limits['travel'] = "
            f"{merged['travel']} m: a spring that binds within the travel"
        )
    merged["drop_height"] = _real("limits['drop_height']", merged["drop_height"], 0.0, 10.0)
    if merged["tire_load"] is not None:
        merged["tire_load"] = _positive("limits['tire_load']", merged["tire_load"])
    low, high = _band("limits['scales']", merged["scales"])
    merged["scales"] = (low, high)
    return merged


def seat_aw_time_domain(params, road, speed, duration=300.0, dt=1e-3, seed=0):
    """Seat Wk r.m.s. of :func:`bajanb.simulation.simulate` after the first 5 s, m/s^2.

    Parameters
    ----------
    params : FullCarParameters
    road : str or float
        Class or Gd(n0) in m^3.
    speed : float
        m/s.
    duration : float, optional
        s of Newmark, the first 5 s (start from rest) left out.
    dt : float, optional
        Time step, s.
    seed : int, SeedSequence, Generator or None, optional
        Road seed (see Seeds in :mod:`bajanb.road`).

    Returns
    -------
    float
        a_w of the seat (ISO 2631-1 Wk, 6.1), m/s^2.
    """
    duration = _real("duration (more than the 5 s left out)", duration, 5.0, above=True, unit="s")
    dt = _positive("dt", dt, unit="s")
    if duration - 5.0 < 16 * dt:
        raise ValueError(f"duration={duration!r} s leaves fewer than 16 steps of dt={dt!r} s")
    run = simulate(road, speed=speed, duration=duration, dt=dt, params=params, seed=seed)
    return rms(weight(run.a[:, 0], 1 / run.dt, "Wk")[run.t >= 5.0])


class _SetupProblem:
    """The margins, objectives and cache of :func:`optimise_setup` on log scales x (4,)."""

    GROUPS = ("travel", "drop_height", "droop", "coil_bind")

    def __init__(self, model, limits):
        self.model, self.limits = model, limits
        self.travel = np.repeat(limits["travel"], 2)
        self.coil_bind = np.repeat(limits["coil_bind"], 2)
        self.cache, self.landings = {}, {}

    def evaluate(self, x):
        """(seat a_w (S,), travel rms (S, 4), tire ratio (S, 4), spring at rest (4,), m)."""
        key = tuple(np.round(x, 14))
        if key not in self.cache:
            self.cache[key] = self.model.metrics(np.exp(x))
        return self.cache[key]

    def landing(self, x):
        """Peak compression from ride height landing from limits["drop_height"], m (4,)."""
        key = tuple(np.round(x, 14))
        if key not in self.landings:
            self.landings[key] = self.model.landing(np.exp(x), self.limits["drop_height"])
        return self.landings[key]

    def coilover(self, x):
        _, travel, _, free = self.evaluate(x)
        return coilover_margins(free, 3 * travel, self.landing(x), self.travel, self.coil_bind)

    def margins(self, x, tire_bound=None):
        """All margins, >= 0 when met, and their names."""
        groups = self.coilover(x)[0]
        values = [groups[name].ravel() for name in self.GROUPS]
        names = [name for name in self.GROUPS for _ in range(groups[name].size)]
        tire_bound = self.limits["tire_load"] if tire_bound is None else tire_bound
        if tire_bound is not None:
            tire = self.evaluate(x)[2].ravel()
            values.append(1 - tire / tire_bound)
            names += ["tire_load"] * tire.size
        return np.concatenate(values), names

    def margin(self, x, tire_bound=None):
        return self.margins(x, tire_bound)[0]

    def comfort(self, x):
        return float(np.sqrt(np.mean(self.evaluate(x)[0] ** 2)))

    def holding(self, x):
        return float(self.evaluate(x)[2].max())

    def solve(self, fun, x0, tire_bound=None):
        return scipy.optimize.minimize(
            fun,
            x0,
            method="SLSQP",
            bounds=self.bounds,
            constraints=[{"type": "ineq", "fun": lambda x: self.margin(x, tire_bound)}],
            options={"maxiter": 200, "ftol": OPTIMUM_FTOL},
        )

    @property
    def bounds(self):
        return [tuple(np.log(self.limits["scales"]))] * 4


def _feasible_point(problem, speeds):
    """Log scales that meet every limit, from the car itself: SLSQP on the smallest margin."""
    start = np.zeros(4)
    feasible = scipy.optimize.minimize(
        lambda y: -y[4],
        np.r_[start, min(problem.margin(start).min(), 0.0)],
        method="SLSQP",
        bounds=problem.bounds + [(None, 1.0)],
        constraints=[{"type": "ineq", "fun": lambda y: problem.margin(y[:4]) - y[4]}],
        options={"maxiter": 200},
    )
    x = feasible.x[:4]
    if problem.margin(x).min() < -1e-6:
        _raise_binding(problem, x)
    return x


def _optima(problem, x_feasible):
    """The comfort optimum and the road-holding optimum (the Pareto front's two ends)."""
    best_holding = scipy.optimize.minimize(
        lambda y: y[4],
        np.r_[x_feasible, problem.holding(x_feasible)],
        method="SLSQP",
        bounds=problem.bounds + [(1e-6, None)],
        constraints=[
            {"type": "ineq", "fun": lambda y: problem.margin(y[:4])},
            {"type": "ineq", "fun": lambda y: y[4] - problem.evaluate(y[:4])[2].ravel()},
        ],
        options={"maxiter": 200, "ftol": OPTIMUM_FTOL},
    )
    best_holding.x = best_holding.x[:4]
    comfort_best = problem.solve(problem.comfort, x_feasible)
    for name, solution in (("comfort", comfort_best), ("road-holding", best_holding)):
        if not solution.success or problem.margin(solution.x).min() < -1e-6:
            raise ConvergenceError(
                f"optimise_setup: the {name} optimum did not converge ({solution.message}); "
                "no setup is returned"
            )
    return comfort_best.x, best_holding.x


def _pareto_front(problem, x_comfort, x_holding, points):
    """Best comfort for tire-load bounds from the comfort optimum's to the least (P,).

    Each point starts from the one before; the last, whose bound is the road-holding
    optimum's own ratio, starts from that optimum (feasible there, and nearly the answer).
    """
    top, bottom = problem.holding(x_comfort), problem.holding(x_holding)
    front_x = [x_comfort]
    x = x_comfort
    bounds = np.linspace(top, bottom, points)[1:]
    for k, bound in enumerate(bounds):
        start = x_holding if k == bounds.size - 1 else x
        step = problem.solve(problem.comfort, start, tire_bound=bound * (1 + 1e-9))
        if problem.margin(step.x, bound * (1 + 1e-6)).min() >= -1e-6:
            x = step.x
            front_x.append(x)
    seat = np.array([problem.comfort(x) for x in front_x])
    tire = np.array([problem.holding(x) for x in front_x])
    order = np.argsort(tire)
    return seat[order], tire[order], np.exp(np.array(front_x))[order]


def optimise_setup(
    params,
    road,
    speeds,
    objective="seat_aw",
    limits=None,
    pareto_points=6,
    confirm=True,
    confirm_duration=300.0,
    confirm_dt=2e-3,
    points=300,
):
    """Choose the four suspension scales and the spring preloads for comfort under limits.

    On the frequency-domain model (:mod:`bajanb.spectral`), SLSQP on the logarithms of
    the scales minimises `objective` subject to the limits of a coil-over
    (:func:`bajanb.design.coilover_margins`, :data:`DEFAULT_LIMITS`): at every speed and
    corner, 3 sigma of the dynamic travel fits both in the droop travel below ride height
    and in the bump travel above it, the spring does not bind, and the bump travel takes
    the landing from limits["drop_height"] (a drop test, :func:`bajanb.droptest.drop_test`);
    with limits["tire_load"], each tire's dynamic load r.m.s. stays within that
    fraction of its static load; each scale in limits["scales"]. The preload of each
    spring then sets the ride height in the middle of the window these leave (the
    preload changes the ride height, not the rate, so not the linear response). The
    Pareto front of comfort against road holding follows by the epsilon-constraint
    method: the best seat a_w for a sequence of tighter tire-load bounds down to the
    least achievable. The chosen point is run in the time domain
    (:func:`bajanb.simulation.simulate`) at each speed.

    Parameters
    ----------
    params : FullCarParameters
        The starting car (scales 1).
    road : str or float
        Class or Gd(n0), m^3.
    speeds : float or sequence of float
        m/s; the time at each speed is taken as equal.
    objective : {"seat_aw", "tire_load"}, optional
        Seat Wk r.m.s. over the speeds (m/s^2), or the largest tire-load ratio.
    limits : dict, optional
        Any of the keys of :data:`DEFAULT_LIMITS`; the rest keep their defaults.
    pareto_points : int, optional
    confirm : bool, optional
        Run the time-domain check.
    confirm_duration : float, optional
        s of Newmark per speed for the check (300 s: the seat a_w of one road record
        scatters by about 3 % at 60 s to 120 s, about 1 % at 300 s).
    confirm_dt : float, optional
        Newmark time step of the check, s (2 ms changes the seat a_w by about 0.02 %
        against 1 ms).
    points : int, optional
        Log-spaced frequencies per speed of the model (300 keeps the seat a_w, travel
        and tire-load r.m.s. within 1e-4 of :func:`bajanb.spectral.spectral_response`
        at 8000 points, for scales 0.25 to 4).

    Returns
    -------
    SetupResult

    Raises
    ------
    ValueError
        When no setup within the scale range meets the limits; the message names
        the limit that binds.
    bajanb.ConvergenceError
        When SLSQP does not converge to the comfort or the road-holding optimum. A
        Pareto point whose solve fails is left out of the front.

    Notes
    -----
    The travel limits are those of Baja SAE cars (:data:`DEFAULT_LIMITS`: 10 to 12 in of
    wheel travel at the front, 12 to 14 in at the rear). The landing is the linear
    car's drop test without bump stops, its compression counted from ride height; the
    topped-out suspension of a preloaded car in the air is not modelled.

    Examples
    --------
    >>> best = optimise_setup(BAJA, "C", [10.0], pareto_points=3, confirm=False)
    >>> bool(best.seat_aw < best.baseline["seat_aw"]), bool(best.bottom_out_height > 0.59)
    (True, True)
    """
    if not isinstance(params, FullCarParameters):
        raise TypeError(f"params must be a FullCarParameters, got {type(params).__name__}")
    roughness_coefficient(road)
    speeds = np.atleast_1d(_array("speeds", speeds))
    if speeds.ndim != 1:
        raise ValueError(f"speeds must be a speed or a 1-D sequence of speeds, got {speeds.shape}")
    speeds = tuple(_real(f"speeds[{i}]", v, 1e-3, 1e3, unit="m/s") for i, v in enumerate(speeds))
    if not speeds:
        raise ValueError("speeds must hold at least one speed in m/s")
    if objective not in ("seat_aw", "tire_load"):
        raise ValueError(f"objective must be 'seat_aw' or 'tire_load', got {objective!r}")
    limits = _check_limits(limits)
    pareto_points = _whole("pareto_points", pareto_points, 2, 1000)
    points = _whole("points", points, 8, 10**6)
    if not isinstance(confirm, (bool, np.bool_)):
        raise TypeError(f"confirm must be a bool, got {type(confirm).__name__}")
    if confirm:
        confirm_duration = _real("confirm_duration", confirm_duration, 5.0, above=True, unit="s")
        confirm_dt = _positive("confirm_dt", confirm_dt, unit="s")
    problem = _SetupProblem(_RideModel(road, speeds, params, points), limits)
    x_feasible = _feasible_point(problem, speeds)
    x_comfort, x_holding = _optima(problem, x_feasible)
    front = _pareto_front(problem, x_comfort, x_holding, pareto_points)
    chosen = x_comfort if objective == "seat_aw" else x_holding
    time_domain = (confirm_duration, confirm_dt) if confirm else None
    return _setup_result(problem, params, road, objective, chosen, front, time_domain)


def _setup_result(problem, params, road, objective, chosen, front, time_domain):
    """The SetupResult of the log scales `chosen`: preloads, landing, baseline, check."""
    limits, speeds = problem.limits, problem.model.speeds
    seat, travel, tire, free = problem.evaluate(chosen)
    margin, names = problem.margins(chosen)
    binding = tuple(sorted({n for n, v in zip(names, margin, strict=True) if v < 5e-3}))
    sag = problem.coilover(chosen)[1]
    b_seat, b_travel, b_tire, b_free = problem.evaluate(np.zeros(4))
    baseline = {
        "seat_aw": float(np.sqrt(np.mean(b_seat**2))),
        "tire_load_ratio": float(b_tire.max()),
        "travel_3sigma": float(3 * b_travel.max()),
        "sag": float(b_free.max()),
    }
    scales = {n: float(v) for n, v in zip(SCALE_NAMES, np.exp(chosen), strict=True)}
    car = scale_suspension(params, **scales)
    check = spring_check(car)
    rates = check.corner_mass * GRAVITY / check.free_sag
    preload = np.maximum(rates * (check.free_sag - sag), 0.0)
    bump = problem.travel - sag
    highest = max(2.0, 4 * limits["drop_height"])
    try:
        bottom = bottom_out_height(bump, car, highest=highest, dt=LANDING_DT / 4)
    except ValueError:  # not even the highest drop uses the travel
        bottom = float("inf")
    time_aw = difference = None
    if time_domain is not None:
        time_aw = np.array([seat_aw_time_domain(car, road, v, *time_domain) for v in speeds])
        difference = float(np.abs(time_aw / seat - 1).max())
    return SetupResult(
        scales,
        car,
        objective,
        speeds,
        float(np.sqrt(np.mean(seat**2))),
        seat,
        float(tire.max()),
        float(3 * travel.max()),
        float(sag.max()),
        binding,
        baseline,
        *front,
        time_aw,
        difference,
        problem.model.evaluations,
        limits,
        preload,
        bump,
        float(bottom),
        check.ride_frequency,
    )


def _raise_binding(problem, x):
    """The ValueError of an infeasible problem, naming each limit broken at `x`."""
    limits = problem.limits
    _, travel, tire, free = problem.evaluate(x)
    landing = problem.landing(x)
    sigma3 = 3 * travel.max(axis=0)
    margin, names = problem.margins(x)
    broken = {n for n, v in zip(names, margin, strict=True) if v < -1e-6}
    texts = {
        "travel": f"6 sigma of travel {2 * sigma3.max():.4g} m > limits['travel'] = "
        f"{limits['travel']} m (droop and bump cannot both hold 3 sigma)",
        "drop_height": f"the landing from limits['drop_height'] = {limits['drop_height']:g} m "
        f"compresses {landing.max():.4g} m, which with 3 sigma ({sigma3.max():.4g} m) of droop "
        f"does not fit in limits['travel'] = {limits['travel']} m",
        "droop": f"droop: the springs are too stiff to sag 3 sigma ({sigma3.max():.4g} m) even "
        f"with no preload (spring compression at rest {free.min():.4g} m)",
        "coil_bind": f"the springs bind: compression at rest {free.max():.4g} m plus the bump "
        f"> limits['coil_bind'] = {limits['coil_bind']} m",
    }
    if limits["tire_load"] is not None:
        texts["tire_load"] = (
            f"tire-load ratio {tire.max():.4g} > limits['tire_load'] = {limits['tire_load']:.3g}"
        )
    low, high = limits["scales"]
    raise ValueError(
        f"no setup with scales in [{low:g}, {high:g}] meets the limits; at the closest "
        f"setup the binding limit(s): {'; '.join(texts[n] for n in texts if n in broken)}"
    )
