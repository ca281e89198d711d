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

# --- notebook 03 ---

# --- notebook 04 ---

# --- notebook 05 ---

# --- notebook 06 ---

# --- notebook 07 ---

# --- notebook 08 ---

# --- notebook 09 ---

# --- notebook 10 ---

# --- notebook 11 ---

# --- notebook 12 ---


def _whoops_vdv_factor(tire_contact):
    """4-hour VDV with the whoops at 10 km/h over that at 15 km/h (one lap each, carried to 4 h)."""
    import dataclasses

    from .comfort import exposure_vdv
    from .course import BAJA_ENDURANCE_LAP, Course
    from .endurance import ride_statistics

    slower = Course(
        tuple(
            dataclasses.replace(s, speed=10 / 3.6) if s.name == "whoops" else s
            for s in BAJA_ENDURANCE_LAP.sections
        )
    )
    race_vdv = []
    for course in (slower, BAJA_ENDURANCE_LAP):
        one_lap = round(course.lap_time / 1e-3) * 1e-3
        stats = ride_statistics(course, duration=one_lap, tire_contact=tire_contact)
        race_vdv.append(exposure_vdv(stats.seat_vdv, stats.duration, 4 * 3600.0))
    return race_vdv[0] / race_vdv[1]


@answer(
    "12.1",
    rtol=0.01,
    hint="run one lap of each course with ride_statistics, carry each VDV to 4 h with "
    "bajanb.comfort.exposure_vdv, and divide slow by base",
)
def _whoops_slower_linear():
    return _whoops_vdv_factor("linear")


@answer(
    "12.2",
    rtol=0.03,
    hint="as in exercise 1, with tire_contact='unilateral' in both runs",
)
def _whoops_slower_unilateral():
    return _whoops_vdv_factor("unilateral")


@answer("12.3", hint="the name of the section, as a str, from RideStatistics.section_dose")
def _own_lap_worst_section():
    from .course import Course, Section
    from .endurance import ride_statistics

    mine = Course((Section("trail", "D", 500.0, 40 / 3.6), Section("rocks", "F", 100.0, 15 / 3.6)))
    stats = ride_statistics(mine, duration=mine.lap_time, seed=1)
    return max(stats.section_dose, key=stats.section_dose.get)


# --- notebook 13 ---
