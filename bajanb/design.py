"""Suspension design study: ride comfort, suspension travel and road holding over a sweep.

Uses the frequency-domain response (:mod:`bajanb.spectral`), so a whole grid of
settings costs about a second. The three classic ride metrics:

* comfort: the seat's Wk-weighted r.m.s. acceleration (ISO 2631-1), m/s^2;
* suspension travel: the largest r.m.s. suspension deflection of the four corners, m;
* road holding: the largest ratio of dynamic tire-load r.m.s. to static wheel load
  (above about 1/3, a Gaussian tire load goes negative more than 0.1 % of the time).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from .fullcar import BAJA, static_wheel_loads
from .spectral import spectral_response


def scale_suspension(
    params=BAJA,
    front_stiffness=1.0,
    rear_stiffness=1.0,
    front_damping=1.0,
    rear_damping=1.0,
    seat_stiffness=1.0,
):
    """Table 2's car with its suspension stiffness (k2..k5) and damping (c2..c5) scaled.

    Parameters
    ----------
    params : FullCarParameters, optional
        The car to scale (Table 2's by default).
    front_stiffness, rear_stiffness : float, optional
        Factors on k2 = k3 (front) and k4 = k5 (rear), dimensionless, > 0.
    front_damping, rear_damping : float, optional
        Factors on c2 = c3 (front) and c4 = c5 (rear), dimensionless, > 0.
    seat_stiffness : float, optional
        Factor on the seat cushion stiffness k1, dimensionless, > 0.

    Returns
    -------
    FullCarParameters
        The scaled car; every other parameter is `params`'s.

    Examples
    --------
    >>> scale_suspension(front_damping=2.0).front_suspension_damping
    3041.46
    >>> scale_suspension(seat_stiffness=0.5).seat_stiffness
    7500.0
    """
    scales = dict(
        front_stiffness=front_stiffness,
        rear_stiffness=rear_stiffness,
        front_damping=front_damping,
        rear_damping=rear_damping,
        seat_stiffness=seat_stiffness,
    )
    for name, value in scales.items():
        if not np.isfinite(value) or value <= 0:
            raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    return dataclasses.replace(
        params,
        front_suspension_stiffness=params.front_suspension_stiffness * front_stiffness,
        rear_suspension_stiffness=params.rear_suspension_stiffness * rear_stiffness,
        front_suspension_damping=params.front_suspension_damping * front_damping,
        rear_suspension_damping=params.rear_suspension_damping * rear_damping,
        seat_stiffness=params.seat_stiffness * seat_stiffness,
    )


@dataclass(frozen=True)
class RideMetrics:
    """The three ride metrics of one car on one road (see the module docstring).

    Attributes
    ----------
    seat_weighted_rms : float
        m/s^2 (Wk).
    suspension_travel_rms : float
        Largest of the four corners, m.
    tire_load_ratio : float
        Largest dynamic tire-load r.m.s. over static load, dimensionless.
    """

    seat_weighted_rms: float
    suspension_travel_rms: float
    tire_load_ratio: float


def ride_metrics(road_class, speed, params=BAJA):
    """Ride comfort, suspension travel and road holding from the frequency domain.

    Examples
    --------
    >>> m = ride_metrics("C", 10.0)
    >>> bool(m.tire_load_ratio < 1 / 3)  # class C at 36 km/h: the tires stay loaded
    True
    """
    response = spectral_response(road_class, speed, params, curve="Wk")
    return RideMetrics(
        float(response.weighted_acceleration_rms[0]),
        float(response.suspension_travel_rms.max()),
        float((response.tire_load_rms / static_wheel_loads(params)).max()),
    )


def sweep(road_class, speed, stiffness_scales, damping_scales, params=BAJA, axle="both"):
    """Ride metrics over a grid of suspension stiffness and damping scale factors.

    Parameters
    ----------
    road_class : str or float
    speed : float
        m/s.
    stiffness_scales, damping_scales : sequence of float
        Factors on Table 2's suspension stiffness and damping (rows and columns).
    params : FullCarParameters, optional
    axle : {"both", "front", "rear"}, optional
        Which axle's suspension is scaled.

    Returns
    -------
    dict of str to ndarray, shape (len(stiffness_scales), len(damping_scales))
        "seat_weighted_rms", "suspension_travel_rms", "tire_load_ratio".
    """
    if axle not in ("both", "front", "rear"):
        raise ValueError(f"axle must be 'both', 'front' or 'rear', got {axle!r}")
    names = ("seat_weighted_rms", "suspension_travel_rms", "tire_load_ratio")
    out = {name: np.empty((len(stiffness_scales), len(damping_scales))) for name in names}
    for i, k in enumerate(stiffness_scales):
        for j, c in enumerate(damping_scales):
            front = axle in ("both", "front")
            rear = axle in ("both", "rear")
            car = scale_suspension(
                params,
                front_stiffness=k if front else 1.0,
                rear_stiffness=k if rear else 1.0,
                front_damping=c if front else 1.0,
                rear_damping=c if rear else 1.0,
            )
            metrics = ride_metrics(road_class, speed, car)
            for name in names:
                out[name][i, j] = getattr(metrics, name)
    return out
