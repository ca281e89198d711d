"""The drop test: the car released level from a height onto flat ground, as on a Baja rig.

The car is held with its tires `height` above the ground, at rest, every spring at
its free length (seat, suspension, tires), so that no internal force acts: released,
every part falls together at g, and the tires meet the ground at

    t_c = sqrt(2 h / g)   with a vertical momentum   m_total sqrt(2 g h).

Then the tires (unilateral, :mod:`bajanb.wheelhop`, pushing only while compressed:
``contact="penetration"``), the springs and dampers (linear
from Table 2, or the tables of :mod:`bajanb.shocks`) and the bump stops take the
landing. Displacements here are measured from that free-length configuration, with
gravity as a load, so the energy balance reads

    potential energy lost = kinetic energy + energy stored in the springs
                            + work absorbed by the dampers, the stops and the tires,

every work summed by the trapezoidal rule over the steps, which is exact for
average-acceleration Newmark (:meth:`DropTestResult.energy`).

Bump stops engage at their compression from the static ride position (as in
:func:`bajanb.simulation.simulate`), the static deflection being that of each corner's
static load.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .fullcar import (
    BAJA,
    GRAVITY,
    FullCarParameters,
    matrices,
    spring_damper_links,
    static_wheel_loads,
    suspension_rows,
    suspension_travel,
)
from .fullcar import tire_damping as _tire_damping
from .fullcar import tire_stiffness as _tire_stiffness
from .road import _array, _real
from .shocks import car_shock_links, contact_structure
from .wheelhop import BumpStops, newmark_contact

MAX_STEPS = 10_000_000
"""Most time steps a drop test may take (its state then takes 2 GB)."""

TRANSLATIONS = np.array([0, 1, 4, 5, 6, 7])
"""The vertical-translation DoF (seat, body, four wheels); pitch and roll are 2 and 3."""


@dataclass(frozen=True)
class DropTestResult:
    """Response of the car to a drop test.

    Attributes
    ----------
    t : ndarray, shape (T,)
        Time in s from the release.
    u, v, a : ndarray, shape (T, 8)
        Displacement (m, rad) from the free-length configuration with the tires on the
        ground, velocity and acceleration of the 8 DoF (Table 1's order); at t = 0 the
        translations are `height`.
    tire_force : ndarray, shape (T, 4)
        Tire forces FR, FL, RL, RR in N, >= 0.
    first_contact : float
        Time of the first tire contact in s, from the last free-fall step (exact in
        free fall); nan never: a drop that does not land in `duration` raises.
    height : float
        Drop height in m.
    params : FullCarParameters
    dt : float
        s.
    bump_stops : BumpStops or None
    links : ShockLinks or None
        The nonlinear suspension links, if dampers or springs were given.
    stop_reference : ndarray, shape (4,)
        Suspension stretch of the static ride position in m (from free length).
    gravity : float
        m/s^2.
    """

    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray
    tire_force: np.ndarray
    first_contact: float
    height: float
    params: FullCarParameters
    dt: float
    bump_stops: object
    links: object
    stop_reference: np.ndarray
    gravity: float = GRAVITY

    @property
    def suspension_travel(self):
        """Suspension stretch FR, FL, RL, RR from the free length in m, shape (T, 4)."""
        return suspension_travel(self.params, self.u)

    @property
    def compression(self):
        """Suspension compression from the static ride position in m, shape (T, 4)."""
        return self.stop_reference - self.suspension_travel

    @property
    def stops_engaged(self):
        """True where a bump stop is compressed, shape (T, 4) (all False without stops)."""
        if self.bump_stops is None:
            return np.zeros(self.compression.shape, dtype=bool)
        return self.compression > self.bump_stops.compression

    def energy(self):
        """The energy balance of the drop, each term in J at the end of the record.

        Returns
        -------
        dict
            ``potential_lost`` (gravity), ``kinetic``, ``springs`` (seat and suspension
            springs, stored), ``dampers``, ``stops`` and ``tires`` (work absorbed, the
            tires' stored energy included), and ``residual`` = potential_lost minus
            all the others.
        """
        return _energy(self)


def _trapezoid_work(stretch, force):
    """Work a force does along a stretch, summed by the trapezoidal rule over steps, J."""
    return float(np.sum(np.diff(stretch, axis=0) * (force[1:] + force[:-1]) / 2))


def _energy(result):
    p = result.params
    M, C, K = matrices(p)
    g = result.gravity
    masses = np.diag(M)
    u, v = result.u, result.v
    potential_lost = float(np.sum(masses[TRANSLATIONS] * g * (u[0] - u[-1])[TRANSLATIONS]))
    kinetic = float(0.5 * v[-1] @ M @ v[-1] - 0.5 * v[0] @ M @ v[0])
    rows, stiffness, damping = spring_damper_links(p)
    stretch, rate = u @ rows.T, v @ rows.T
    if result.links is not None:  # the suspension springs and dampers are tables
        stiffness, damping = stiffness.copy(), damping.copy()
        stiffness[1:], damping[1:] = 0.0, 0.0
    springs = _trapezoid_work(stretch, stretch * stiffness)
    dampers = _trapezoid_work(stretch, rate * damping)
    if result.links is not None:
        links = result.links
        s, sdot = u @ links.rows.T, v @ links.rows.T
        for i, (spring, damper) in enumerate(zip(links.springs, links.dampers, strict=True)):
            ms, md = spring.motion_ratio, damper.motion_ratio
            springs -= _trapezoid_work(s[:, i], ms * spring.force(-ms * s[:, i]))
            dampers -= _trapezoid_work(s[:, i], md * damper.force(-md * sdot[:, i]))
    stops = 0.0
    if result.bump_stops is not None:  # against k_b (s - limit) past either limit
        stops_ = result.bump_stops
        suspension = stretch[:, 1:]
        high = result.stop_reference + stops_.extension
        low = result.stop_reference - stops_.compression
        excess = np.where(suspension > high, suspension - high, 0.0)
        excess += np.where(suspension < low, suspension - low, 0.0)
        stops = _trapezoid_work(suspension, stops_.stiffness * excess)
    wheels = u[:, 4:8]
    tires = -_trapezoid_work(wheels, result.tire_force)
    absorbed = kinetic + springs + dampers + stops + tires
    return {
        "potential_lost": potential_lost,
        "kinetic": kinetic,
        "springs": springs,
        "dampers": dampers,
        "stops": stops,
        "tires": tires,
        "residual": potential_lost - absorbed,
    }


def _stop_reference(params, dampers, springs, gravity):
    """Suspension stretch of the static ride position from free length, m, shape (4,).

    That of :func:`bajanb.shocks.car_shock_links` at the static loads; with Table 2's
    linear springs (``Spring.linear``: travel_at(F) = (F - 0) / k, motion ratio 1) the
    same numbers, -(static load less the wheel's weight) / k, without building the links.
    """
    if dampers is None and springs is None:
        stiffness = spring_damper_links(params)[1][1:][[0, 0, 2, 2]]
        for k in np.unique(stiffness):  # Spring.linear's check
            _real("stiffness", k, 0.0, 1e9, above=True, unit="N/m")
        wheel_masses = np.array([params.front_wheel_mass] * 2 + [params.rear_wheel_mass] * 2)
        load = static_wheel_loads(params, gravity) - wheel_masses * gravity
        return -(load / stiffness)
    static_links, _, _ = car_shock_links(params, dampers, springs, at_static=True, gravity=gravity)
    ratios = np.array([s.motion_ratio for s in static_links.springs])
    return -static_links.spring_travel / ratios


def drop_test(
    params=BAJA,
    height=0.3,
    duration=1.0,
    dt=1e-4,
    bump_stops=None,
    dampers=None,
    springs=None,
    gravity=GRAVITY,
    method="fast",
):
    """Drop the car level from `height` onto flat ground (module docstring).

    Parameters
    ----------
    params : FullCarParameters, optional
    height : float, optional
        Gap between the tires and the ground at release, m, 0 to 100.
    duration : float, optional
        Simulated time in s from the release, long enough to land: > sqrt(2 h / g).
    dt : float, optional
        Time step in s.
    bump_stops : BumpStops or None, optional
        Bump stops, compression counted from the static ride position.
    dampers, springs : (front, rear) pair of Damper / Spring, or None, optional
        Nonlinear shocks (:mod:`bajanb.shocks`); None keeps Table 2's linear ones.
    gravity : float, optional
        m/s^2, > 0 and <= 100.
    method : {"fast", "textbook"}, optional
        As in :func:`bajanb.wheelhop.newmark_contact`.

    Returns
    -------
    DropTestResult
        ``t``, ``u``, ``v``, ``a``, ``tire_force`` as in ``simulate``'s result, and
        ``first_contact`` in s.

    Raises
    ------
    ValueError
        For a negative `height`, or a `duration` too short to land.

    Examples
    --------
    From 30 cm the tires meet the ground at sqrt(2 h / g) = 0.247 s:

    >>> r = drop_test(height=0.3, duration=0.5)
    >>> bool(abs(r.first_contact - math.sqrt(2 * 0.3 / GRAVITY)) < r.dt)
    True
    >>> e = r.energy()
    >>> bool(abs(e["residual"]) < 1e-6 * e["potential_lost"])
    True
    """
    if not isinstance(params, FullCarParameters):
        raise TypeError(f"params must be a FullCarParameters, got {type(params).__name__}")
    height = _real("height (the tires' gap above the ground)", height, 0.0, 100.0, unit="m")
    duration = _real("duration", duration, 0.0, above=True, unit="s")
    dt = _real("dt", dt, 0.0, above=True, unit="s")
    gravity = _real("gravity", gravity, 0.0, 100.0, above=True, unit="m/s^2")
    if duration / dt > MAX_STEPS:
        raise ValueError(
            f"duration/dt = {duration / dt:.3g} steps is too many: at most {MAX_STEPS:.0e}"
        )
    if bump_stops is not None and not isinstance(bump_stops, BumpStops):
        raise TypeError(f"bump_stops must be a BumpStops or None, got {type(bump_stops).__name__}")
    fall = math.sqrt(2 * height / gravity)
    steps = round(duration / dt)
    if fall >= (steps - 2) * dt:
        raise ValueError(
            f"duration={duration} s is too short to land from height={height} m "
            f"(first contact at {fall:.4g} s)"
        )
    M, _, _ = matrices(params)
    kt, ct = _tire_stiffness(params), _tire_damping(params)
    wheels = np.arange(4, 8)
    # the car without tires (and without the suspension links that tables carry)
    C, K, links = contact_structure(params, dampers, springs, at_static=False)
    stop_reference = _stop_reference(params, dampers, springs, gravity)
    weight = np.zeros(8)
    weight[TRANSLATIONS] = -np.diag(M)[TRANSLATIONS] * gravity
    u0 = np.zeros(8)
    u0[TRANSLATIONS] = height
    ground = np.zeros((steps, 4))
    u, v, a, force = newmark_contact(
        M,
        C,
        K,
        dt,
        wheels,
        kt,
        ct,
        np.zeros(4),
        ground,
        ground,
        u0=u0,
        stop_rows=suspension_rows(params),
        stops=bump_stops,
        method=method,
        shocks=links,
        external_load=weight,
        stop_reference=None if bump_stops is None else stop_reference,
        contact="penetration",
    )
    touching = np.any(force > 0, axis=1)
    if not touching.any():
        raise ValueError(f"the car did not land within duration={duration} s")
    j = int(np.argmax(touching)) - 1  # the last step in free fall
    wheel = u[j, 4:8].min()  # level: the four wheels are at one height
    speed = -v[j, 4:8].max()
    # free fall from step j: wheel - speed tau - g tau^2 / 2 = 0
    tau = (-speed + math.sqrt(speed**2 + 2 * gravity * wheel)) / gravity
    t = np.arange(steps) * dt
    return DropTestResult(
        t,
        u,
        v,
        a,
        force,
        float(t[j] + tau),
        float(height),
        params,
        float(dt),
        bump_stops,
        links,
        stop_reference,
        float(gravity),
    )


def bottom_out_height(
    travel=0.10,
    params=BAJA,
    dampers=None,
    springs=None,
    highest=2.0,
    tolerance=0.005,
    dt=2e-4,
    gravity=GRAVITY,
):
    """Lowest drop height at which a suspension uses `travel` of bump travel, by bisection.

    The drop (:func:`drop_test`, no bump stops) compresses the suspension from the
    static ride position by a peak that rises with the height; this is the height at
    which the largest corner's peak reaches `travel` (the bump stop's point: the car
    bottoms out from there).

    Parameters
    ----------
    travel : float or array_like, shape (4,), optional
        Bump travel from the static ride position in m, > 0 (10 cm as ``BumpStops()``),
        or one per corner (FR, FL, RL, RR): the height at which the first corner uses
        its own.
    params : FullCarParameters, optional
    dampers, springs : optional
        As in :func:`drop_test`.
    highest : float, optional
        Upper end of the search in m.
    tolerance : float, optional
        Width of the final bracket in m.
    dt : float, optional
        Time step of the drops in s, at most 0.01.
    gravity : float, optional

    Returns
    -------
    float
        Height in m (the bracket's middle), or 0.0 if the static car already uses it.

    Raises
    ------
    ValueError
        If even `highest` does not use the travel.

    Examples
    --------
    >>> h = bottom_out_height(0.10)
    >>> peak = drop_test(height=h + 0.01, duration=0.5 + math.sqrt(2 * h / GRAVITY)).compression
    >>> bool(peak.max() > 0.10)
    True
    """
    if not isinstance(travel, (list, tuple, np.ndarray)):
        travel = _real("travel", travel, 0.0, 10.0, above=True, unit="m")
    else:
        travel = _array("travel", travel, shape=(4,), low=0.0, above=True)
        if travel.max() > 10.0:
            raise ValueError(f"travel must be at most 10 m per corner, got {travel!r}")
    highest = _real("highest", highest, 0.0, 100.0, above=True, unit="m")
    tolerance = _real("tolerance", tolerance, 1e-6 * highest, highest, above=True, unit="m")
    gravity = _real("gravity", gravity, 0.0, 100.0, above=True, unit="m/s^2")
    dt = _real("dt (a step within the 0.5 s of each drop's landing)", dt, 0.0, 0.01, above=True)

    def peak(height):
        duration = 0.5 + math.sqrt(2 * height / gravity)
        result = drop_test(params, height, duration, dt, None, dampers, springs, gravity)
        return float((result.compression.max(axis=0) / travel).max())

    travel_text = travel
    travel = np.broadcast_to(travel, (4,))
    if peak(highest) < 1:
        raise ValueError(f"a drop from highest={highest} m does not use travel={travel_text} m")
    low, high = 0.0, float(highest)
    if peak(low) >= 1:
        return 0.0
    while high - low > tolerance:
        middle = (low + high) / 2
        low, high = (middle, high) if peak(middle) < 1 else (low, middle)
    return (low + high) / 2
