"""The paper's whole routine in one call: road, full car, Newmark."""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .fullcar import (
    BAJA,
    DOF_NAMES,
    WHEEL_NAMES,
    FullCarParameters,
    _links,
    matrices,
    road_forces,
    static_wheel_loads,
    suspension_travel,
    tire_damping,
    tire_forces,
    tire_stiffness,
)
from .integration import newmark
from .road import _real, road_profile, wheel_inputs
from .wheelhop import BumpStops, newmark_contact

MAX_STEPS = 10_000_000
"""Most time steps :func:`simulate` keeps in memory (about 4 GB of results); stream longer
runs with :func:`bajanb.endurance.ride_statistics`."""

ANGLE_LIMIT = 0.2
"""Largest |pitch| and |roll| (rad, 11.5 degrees) where the small-angle model of Eq. 7 holds:
sin and tan are within 1.4 % and cos within 2 % of their small-angle forms."""


class Validity(NamedTuple):
    """Whether a run stayed where the small-angle model holds (see :data:`ANGLE_LIMIT`).

    Attributes
    ----------
    small_angles : bool
        True if |pitch| and |roll| stayed at or below `angle_limit` all run.
    max_pitch, max_roll : float
        Largest |pitch| and |roll| in rad.
    angle_limit : float
        rad.
    """

    small_angles: bool
    max_pitch: float
    max_roll: float
    angle_limit: float


class DofResponse(NamedTuple):
    """Response of one DoF: displacement, velocity, acceleration, each shape (T,).

    SI units: m, m/s, m/s^2 for translations; rad, rad/s, rad/s^2 for pitch and roll.
    """

    u: np.ndarray
    v: np.ndarray
    a: np.ndarray


def dof_index(name):
    """Column of a DoF by name ("seat", "body", "pitch", "roll", "front_right", ...).

    Also accepts "z1".."z8" and the wheel abbreviations "FR", "FL", "RL", "RR".

    Examples
    --------
    >>> dof_index("seat"), dof_index("FL"), dof_index("z8")
    (0, 5, 7)
    """
    if not isinstance(name, str):
        raise TypeError(f"name must be a str, got {type(name).__name__}")
    key = name.strip().lower()
    short = {"fr": "front_right", "fl": "front_left", "rl": "rear_left", "rr": "rear_right"}
    key = short.get(key, key)
    if key in DOF_NAMES:
        return DOF_NAMES.index(key)
    if key.startswith("z") and key[1:].isdigit() and 1 <= int(key[1:]) <= 8:
        return int(key[1:]) - 1
    raise ValueError(
        f"name must be one of {', '.join(DOF_NAMES)} (or z1..z8, FR/FL/RL/RR), got {name!r}"
    )


@dataclass(frozen=True)
class SimulationResult:
    """Time response of the full car.

    Attributes
    ----------
    t : ndarray, shape (T,)
        Time in s.
    u, v, a : ndarray, shape (T, 8)
        Displacement, velocity, acceleration of the 8 DoF (order in ``dof_names``).
    z, z_rate : ndarray, shape (T, 4)
        Road inputs FR, FL, RL, RR under the tires in m and m/s.
    tire_force : ndarray, shape (T, 4)
        Total vertical tire force FR, FL, RL, RR in N, static load included. The
        linear model's goes below zero where a tire would have to pull its wheel
        down; the unilateral model's never does.
    params : FullCarParameters
    road_class : str or float
    speed : float
        m/s.
    dt : float
        s.
    validity : Validity or None
        Whether the run stayed in the small-angle model's range (None if not checked).
    """

    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray
    z: np.ndarray
    z_rate: np.ndarray
    params: FullCarParameters
    road_class: object
    speed: float
    dt: float
    tire_force: np.ndarray
    tire_contact: str = "linear"
    dof_names: tuple = DOF_NAMES
    wheel_names: tuple = WHEEL_NAMES
    validity: Validity | None = None

    @property
    def suspension_travel(self):
        """Suspension deflections FR, FL, RL, RR in m, shape (T, 4), extension positive."""
        return suspension_travel(self.params, self.u)

    def dof(self, name):
        """(u, v, a) of one DoF by name, see :func:`dof_index`."""
        i = dof_index(name)
        return DofResponse(self.u[:, i], self.v[:, i], self.a[:, i])


def simulate(
    road_class="H",
    speed=10.0,
    duration=20.0,
    dt=1e-3,
    params=BAJA,
    seed=0,
    method="fast",
    tire_contact="linear",
    bump_stops=None,
):
    """Response of the full car to an ISO 8608 road at constant speed.

    Builds the road (Eqs. 4 and corrected 5), the wheel inputs with the rear
    delay (Eq. 6), the matrices of Eq. 7 and integrates by Newmark (average
    acceleration), starting at rest at t = 0 as in the paper.

    Parameters
    ----------
    road_class : str or float, optional
        ISO 8608 class "A".."H" or Gd(n0) in m^3; "H" is the paper's case.
    speed : float, optional
        Vehicle speed in m/s (the paper does not state one; 10 m/s = 36 km/h here).
    duration : float, optional
        Simulated time in s, a whole number of steps.
    dt : float, optional
        Time step in s.
    params : FullCarParameters, optional
        Table 2's car by default.
    seed : int, optional
        Road seed.
    method : {"fast", "textbook"}, optional
        Newmark implementation: :func:`bajanb.integration.newmark` for the linear
        model, :func:`bajanb.wheelhop.newmark_contact` for the unilateral one.
    tire_contact : {"linear", "unilateral"}, optional
        "linear" is the paper's model (tires may pull). "unilateral" lets a wheel
        leave the ground: nonlinear Newmark with Newton-Raphson,
        :func:`bajanb.wheelhop.newmark_contact`.
    bump_stops : BumpStops or None, optional
        Bump stops on the four suspensions (unilateral model only).

    Returns
    -------
    SimulationResult

    Examples
    --------
    >>> r = simulate("C", speed=10.0, duration=10.0, dt=1e-3)
    >>> r.u.shape, r.dof("seat").a.shape
    ((10000, 8), (10000,))
    """
    if not isinstance(params, FullCarParameters):
        raise TypeError(f"params must be a FullCarParameters, got {type(params).__name__}")
    duration = _real("duration", duration, 0.0, above=True, unit="s")
    dt = _real("dt", dt, 0.0, above=True, unit="s")
    if duration / dt > MAX_STEPS:
        raise ValueError(
            f"duration/dt = {duration / dt:.3g} steps is too many to keep: at most "
            f"{MAX_STEPS:.0e} (stream a long run with bajanb.endurance.ride_statistics)"
        )
    if not isinstance(method, str) or method not in ("fast", "textbook"):
        raise ValueError(f"method must be 'fast' or 'textbook', got {method!r}")
    if not isinstance(tire_contact, str) or tire_contact not in ("linear", "unilateral"):
        raise ValueError(f"tire_contact must be 'linear' or 'unilateral', got {tire_contact!r}")
    if bump_stops is not None and not isinstance(bump_stops, BumpStops):
        raise TypeError(f"bump_stops must be a BumpStops or None, got {type(bump_stops).__name__}")
    if bump_stops is not None and tire_contact == "linear":
        raise ValueError("bump_stops need tire_contact='unilateral' (the linear model has none)")
    profile = road_profile(road_class, speed, duration, dt, seed=seed)
    z, z_rate = wheel_inputs(profile, params.wheelbase)
    M, C, K = matrices(params)
    if tire_contact == "linear":
        u, v, a = newmark(M, C, K, road_forces(params, z, z_rate), profile.dt, method=method)
        force = tire_forces(params, u, v, z, z_rate)
    else:
        kt, ct = tire_stiffness(params), tire_damping(params)
        wheels = np.arange(4, 8)
        structure_K, structure_C = K.copy(), C.copy()
        structure_K[wheels, wheels] -= kt
        structure_C[wheels, wheels] -= ct
        u, v, a, force = newmark_contact(
            M,
            structure_C,
            structure_K,
            profile.dt,
            wheels,
            kt,
            ct,
            static_wheel_loads(params),
            z,
            z_rate,
            stop_rows=_links(params)[0][1:],
            stops=bump_stops,
            method=method,
        )
    pitch, roll = float(np.abs(u[:, 2]).max()), float(np.abs(u[:, 3]).max())
    validity = Validity(max(pitch, roll) <= ANGLE_LIMIT, pitch, roll, ANGLE_LIMIT)
    if tire_contact == "unilateral" and not validity.small_angles:
        warnings.warn(
            f"the car pitched up to {pitch:.3g} rad and rolled up to {roll:.3g} rad, beyond "
            f"the small-angle model's limit of {ANGLE_LIMIT} rad: the result is not physical "
            "(result.validity records it)",
            RuntimeWarning,
            stacklevel=2,
        )
    return SimulationResult(
        profile.t,
        u,
        v,
        a,
        z,
        z_rate,
        params,
        road_class,
        profile.speed,
        profile.dt,
        force,
        tire_contact,
        validity=validity,
    )
