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

# --- notebook 01 ---

# --- notebook 02 ---


@answer("02.1", rtol=0.01, hint="ride rate: the suspension and the tire in series, on m_s.")
def _rear_body_bounce_frequency():
    from .quartercar import BAJA_REAR

    return BAJA_REAR.body_frequency  # Hz


@answer("02.2", rtol=0.02, hint="var = S M / (4 c_s) with S = (2 pi n0)^2 Gd(n0) v; then sqrt.")
def _front_travel_rms_class_d_15():
    from .quartercar import BAJA_FRONT, response_variances

    return response_variances(BAJA_FRONT, "D", 15.0).suspension_travel ** 0.5  # m


@answer(
    "02.3", rtol=0.02, hint="minimise a / c + b c: c = sqrt(a / b) = k_s sqrt((m_s + m_u) / k_t)."
)
def _rear_comfort_damping():
    from .quartercar import BAJA_REAR, optimum_damping

    return optimum_damping(BAJA_REAR, "comfort")  # N s/m


@answer("02.4", rtol=0.02, hint="the variance grows as v: solve var(v) = (F_static / 3)^2 for v.")
def _front_speed_tire_rms_third_of_static_class_c():
    from .quartercar import BAJA_FRONT, GRAVITY, response_variances

    static = (BAJA_FRONT.sprung_mass + BAJA_FRONT.unsprung_mass) * GRAVITY
    per_speed = response_variances(BAJA_FRONT, "C", 1.0).tire_load  # N^2 at 1 m/s
    return (static / 3) ** 2 / per_speed  # m/s


# --- notebook 03 ---

# --- notebook 04 ---

# --- notebook 05 ---

# --- notebook 06 ---


@answer("06.1", rtol=0.01, hint="heave input (z_f + z_r) / 2 vanishes where f l / v = 1/2.")
def _first_heave_notch_at_15():
    from .fullcar import BAJA

    return 15.0 / (2 * BAJA.wheelbase)  # Hz


@answer(
    "06.2", rtol=0.01, hint="put the first heave notch v / (2 l) on the lowest natural frequency."
)
def _speed_heave_notch_on_first_mode():
    from .fullcar import BAJA, matrices
    from .modal import modal_analysis

    M, _, K = matrices(BAJA)
    return 2 * BAJA.wheelbase * modal_analysis(M, K).frequencies[0]  # m/s


@answer(
    "06.3", rtol=0.02, hint="(1 - sqrt(gamma)) / (1 + sqrt(gamma)) with gamma of Eq. 3 at n = 0.1."
)
def _roll_to_heave_input_at_10_m():
    from .road import coherence

    root = float(coherence(0.1 * 10.0, 10.0)) ** 0.5  # n = 0.1 cycles/m at any speed
    return (1 - root) / (1 + root)  # dimensionless


@answer("06.4", rtol=0.02, hint="log(rms(20) / rms(10)) / log(2), rms from spectral_response.")
def _seat_exponent_10_to_20():
    import math

    from .spectral import spectral_response

    low, high = (spectral_response("C", v).acceleration_rms[0] for v in (10.0, 20.0))
    return math.log(high / low) / math.log(2.0)  # dimensionless


# --- notebook 07 ---

# --- notebook 08 ---

# --- notebook 09 ---

# --- notebook 10 ---

# --- notebook 11 ---

# --- notebook 12 ---

# --- notebook 13 ---
