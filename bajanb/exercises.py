"""Checks for the course's exercises: a student's value against the reference answer.

The reference answers are functions registered here by key ``"NN.k"`` (notebook NN,
exercise k), so a notebook's "your turn" cell can tell a student whether a value is
right without printing the answer. Each function computes its answer with ``bajanb``;
nothing is a stored number.

A notebook's check cell reads::

    from bajanb.exercises import check
    check("05.1", my_answer)

and the solution cell, tagged ``solution`` with its source and outputs hidden, is
removed by ``tools/student_edition.py`` from the copy a teacher hands out.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Answer:
    """A registered reference answer.

    Attributes
    ----------
    compute : callable
        No arguments; returns the reference value (float or array, SI units).
    rtol : float
        Relative tolerance accepted (dimensionless).
    atol : float
        Absolute tolerance accepted, in the answer's unit.
    hint : str
        Printed when the student's value is not yet right.
    """

    compute: Callable[[], object]
    rtol: float
    atol: float
    hint: str


ANSWERS: dict[str, Answer] = {}


def answer(key: str, rtol: float = 0.02, atol: float = 0.0, hint: str = ""):
    """Register a zero-argument function as the reference answer of exercise `key`."""

    def register(compute):
        if key in ANSWERS:
            raise ValueError(f"exercise key {key!r} is registered twice")
        ANSWERS[key] = Answer(compute, rtol, atol, hint)
        return compute

    return register


def is_right(key: str, value) -> bool:
    """True when `value` matches the reference answer of exercise `key` within its tolerance.

    Examples
    --------
    >>> @answer("doc.1", rtol=1e-3)
    ... def _two():
    ...     return 2.0
    >>> is_right("doc.1", 2.001), is_right("doc.1", 2.1)
    (True, False)
    >>> _ = ANSWERS.pop("doc.1")
    """
    if key not in ANSWERS:
        raise KeyError(f"no exercise {key!r}; known: {sorted(ANSWERS)}")
    reference = ANSWERS[key]
    expected = np.asarray(reference.compute())
    try:
        given = np.asarray(value, dtype=expected.dtype if expected.dtype != object else None)
    except (TypeError, ValueError):
        return False
    if given.shape != expected.shape:
        return False
    if expected.dtype.kind in "biuf":
        return bool(np.allclose(given, expected, rtol=reference.rtol, atol=reference.atol))
    return bool(np.all(given == expected))


def check(key: str, value) -> bool:
    """Print whether `value` answers exercise `key`, without printing the answer.

    Parameters
    ----------
    key : str
        ``"NN.k"``: notebook NN, exercise k.
    value : float, array_like or str
        The student's answer, in the unit the exercise asks for.

    Returns
    -------
    bool
        True when right.
    """
    if value is None or value is Ellipsis:
        print(f"Exercise {key}: put your answer in place of the ... and run the cell again.")
        return False
    right = is_right(key, value)
    if right:
        print(f"Exercise {key}: right.")
    else:
        hint = ANSWERS[key].hint
        print(f"Exercise {key}: not yet." + (f" Hint: {hint}" if hint else ""))
    return right


# The answers, one block per notebook, in course order.
# Keep each block under its own header so that notebooks can add answers independently.

# --- notebook 00 ---


@answer("00.1", rtol=1e-3, hint="add the six masses (two of each wheel) and multiply by g")
def _car_weight():
    from .fullcar import static_wheel_loads

    return float(static_wheel_loads().sum())  # N; the tires carry the whole weight


@answer("00.2", rtol=1e-3, hint="the rear wheels pass a point one wheelbase later: T = l / v")
def _rear_delay_ms():
    from .fullcar import BAJA

    return 1000.0 * BAJA.wheelbase / (36.0 / 3.6)  # ms


# --- notebook 01 ---

# --- notebook 02 ---

# --- notebook 03 ---

# --- notebook 04 ---

# --- notebook 05 ---

# --- notebook 06 ---

# --- notebook 07 ---

# --- notebook 08 ---


@answer("08.1", rtol=0.0, atol=0.6, hint="bisect on bb.acceleration_rms('B', v, curve='Wk')[0]")
def _class_b_comfort_edge_kmh():
    import scipy.optimize

    from .spectral import acceleration_rms

    def excess(speed_kmh):
        return acceleration_rms("B", speed_kmh / 3.6, curve="Wk")[0] - 0.315

    return scipy.optimize.brentq(excess, 5.0, 100.0, xtol=1e-3)  # km/h


@answer("08.2", rtol=0.05, hint="0.8 m times the pitch acceleration, weighted by Wd, r.m.s.")
def _head_fore_aft_aw():
    from .spectral import spectral_response

    return 0.8 * spectral_response("C", 10.0, curve="Wd").weighted_acceleration_rms[2]  # m/s^2


# --- notebook 09 ---


@answer("09.1", rtol=0.01, hint="constrained_optimum with limits=DesignLimits(0.08, 0.08)")
def _short_stroke_seat_aw():
    from .design import DesignLimits, constrained_optimum

    limits = DesignLimits(static_sag=0.08, travel=0.08)
    return constrained_optimum("D", 10.0, limits=limits, start=(0.5, 0.3)).metrics.seat_weighted_rms


@answer("09.2", rtol=1e-6, hint="the argmin of the seat a_w over the damping scales")
def _best_damping_at_half_stiffness():
    from .design import sweep

    scales = np.geomspace(0.25, 4.0, 13)
    seat = sweep("D", 10.0, [0.5], scales)["seat_weighted_rms"][0]
    return float(scales[np.argmin(seat)])


# --- notebook 10 ---


@answer(
    "10.1",
    rtol=0.0,
    atol=0.5,
    hint="the first whole km/h where lift_off_probability exceeds 1e-3",
)
def _class_c_lift_off_speed_kmh():
    from .spectral import lift_off_probability

    speeds = np.arange(36, 101)
    share = np.array([lift_off_probability("C", s / 3.6).max() for s in speeds])
    return float(speeds[np.argmax(share > 1e-3)])  # km/h


@answer("10.2", rtol=0.0, atol=1.0, hint="np.mean(run.tire_force[run.t >= 2] == 0), in %")
def _airborne_share_with_tire_damping_percent():
    import dataclasses

    from .fullcar import BAJA
    from .simulation import simulate

    damped = dataclasses.replace(BAJA, front_tire_damping=1500.0, rear_tire_damping=1500.0)
    run = simulate("E", 10.0, 20.0, 1e-3, params=damped, seed=0, tire_contact="unilateral")
    return 100.0 * float(np.mean(run.tire_force[run.t >= 2.0] == 0))  # %


# --- notebook 11 ---

# --- notebook 12 ---

# --- notebook 13 ---
