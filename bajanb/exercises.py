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


@answer(
    "11.1",
    rtol=0.02,
    hint="bajanb.droptest.bottom_out_height(0.10, dampers=(d, d)) with the stiffer "
    "high-speed bump damper d, in m",
)
def _bottom_out_with_firmer_high_speed_bump():
    from .droptest import bottom_out_height
    from .shocks import Damper

    firmer = Damper.asymmetric(
        1520.0, 3040.0, knee=0.2, high_speed_bump=1000.0, high_speed_rebound=1500.0
    )
    return bottom_out_height(0.10, dampers=(firmer, firmer))


@answer("11.2", rtol=1e-3, hint="in free fall h = g t^2 / 2 until the tires touch, in s")
def _first_contact_from_half_a_metre():
    from .droptest import drop_test

    return drop_test(height=0.5, duration=0.6).first_contact


# --- notebook 12 ---

# --- notebook 13 ---
