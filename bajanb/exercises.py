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
    """Register a zero-argument function as the reference answer of exercise `key`.

    Parameters
    ----------
    key : str
        ``"NN.k"``: notebook NN, exercise k.
    rtol : float, optional
        Relative tolerance a student's value may miss the answer by (dimensionless).
    atol : float, optional
        Absolute tolerance, in the unit of the answer.
    hint : str, optional
        Printed by :func:`check` when the value is not yet right.

    Returns
    -------
    callable
        A decorator that registers the function and returns it unchanged.
    """

    def register(compute):
        if key in ANSWERS:
            raise ValueError(f"exercise key {key!r} is registered twice")
        ANSWERS[key] = Answer(compute, rtol, atol, hint)
        return compute

    return register


def is_right(key: str, value) -> bool:
    """True when `value` matches the reference answer of exercise `key` within its tolerance.

    Parameters
    ----------
    key : str
        ``"NN.k"``: notebook NN, exercise k.
    value : float, array_like or str
        The student's answer, in the unit the exercise asks for.

    Returns
    -------
    bool
        True when `value` has the answer's shape and lies within its tolerances.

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

    Examples
    --------
    >>> @answer("doc.2", rtol=1e-6, hint="The mass is in kg.")
    ... def _mass():
    ...     return 82.4
    >>> check("doc.2", 82.4)
    Exercise doc.2: right.
    True
    >>> check("doc.2", 0.0824)
    Exercise doc.2: not yet. Hint: The mass is in kg.
    False
    >>> check("doc.2", ...)
    Exercise doc.2: put your answer in place of the ... and run the cell again.
    False
    >>> _ = ANSWERS.pop("doc.2")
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


@answer("01.1", rtol=0.02, hint="std of right_rate at 20 m/s over that at 10 m/s, same seed")
def _road_velocity_growth():
    from . import road

    rates = [road.road_profile("E", v, 100.0, 1e-3, seed=1).right_rate for v in (10.0, 20.0)]
    return np.std(rates[1]) / np.std(rates[0])


@answer(
    "01.2",
    rtol=0.01,
    hint="gamma(f) of Eq. 3 = 1/2 where f / v equals the cut-off v_l = 0.2 cycles/m",
)
def _half_coherence_frequency():
    import scipy.optimize

    from . import road

    return scipy.optimize.brentq(lambda f: road.coherence(f, 10.0) - 0.5, 0.01, 50.0)


@answer("01.3", hint="a class letter; integrate (2 pi f)^2 Gd(f) over the band at 10 m/s")
def _class_velocity_closest_to_3_m_per_s():
    from . import road

    low, high = road.ISO_BAND
    f = np.linspace(low * 10.0, high * 10.0, 20001)
    rms = {
        c: np.sqrt(np.trapezoid((2 * np.pi * f) ** 2 * road.temporal_psd(f, 10.0, c), f))
        for c in road.CLASSES
    }
    return min(rms, key=lambda c: abs(rms[c] - 3.0))


# --- notebook 02 ---

# --- notebook 03 ---


@answer(
    "03.1",
    rtol=0.01,
    hint="set seat_stiffness=1e9 with dataclasses.replace; the lowest mode is now bounce",
)
def _rigid_seat_bounce():
    import dataclasses

    from . import fullcar, modal

    rigid = dataclasses.replace(fullcar.BAJA, seat_stiffness=1e9)
    M, _, K = fullcar.matrices(rigid)
    return modal.modal_analysis(M, K).frequencies[0]


@answer("03.2", rtol=0.005, hint="k2 + k6 over m3, square root, over 2 pi")
def _front_wheel_hop_quarter_car():
    from . import fullcar

    p = fullcar.BAJA
    stiffness = p.front_suspension_stiffness + p.front_tire_stiffness
    return np.sqrt(stiffness / p.front_wheel_mass) / (2 * np.pi)


@answer(
    "03.3",
    rtol=0.01,
    hint="halve both suspension dampings; damped_modes(...).damped_frequencies[4]",
)
def _halved_dampers_slowest_wheel_mode():
    import dataclasses

    from . import fullcar, modal

    p = fullcar.BAJA
    soft = dataclasses.replace(
        p,
        front_suspension_damping=p.front_suspension_damping / 2,
        rear_suspension_damping=p.rear_suspension_damping / 2,
    )
    return modal.damped_modes(*fullcar.matrices(soft)).damped_frequencies[4]


# --- notebook 04 ---


def _chain():
    """Notebook 04's 4-DoF chain: M (kg), K (N/m), u0 (m), v0 (m/s)."""
    M = np.diag([2.0, 1.5, 1.0, 0.5])
    K = 10.0 * np.array([[3.0, -1, 0, 0], [-1, 2, -1, 0], [0, -1, 2, -1], [0, 0, -1, 1]])
    return M, K, np.array([1.0, 0.0, -0.5, 0.0]), np.array([0.0, 2.0, 0.0, -1.0])


@answer(
    "04.1",
    rtol=0.01,
    hint="in ms; rear tires twice as stiff; bisect on max |eig(A)| > 1 (newmark_recurrence)",
)
def _largest_stable_linear_acceleration_step():
    import dataclasses

    from . import fullcar, modal

    stiff = dataclasses.replace(
        fullcar.BAJA, rear_tire_stiffness=2 * fullcar.BAJA.rear_tire_stiffness
    )
    M, _, K = fullcar.matrices(stiff)
    omega_max = 2 * np.pi * modal.modal_analysis(M, K).frequencies.max()
    return 1000 * 2 * np.sqrt(3) / omega_max


@answer(
    "04.2", rtol=0.02, hint="E = v M v / 2 + u K u / 2 at every step; beta=1/6, dt=0.1 s, 100 s"
)
def _linear_acceleration_energy_deviation():
    from . import integration

    M, K, u0, v0 = _chain()
    u, v, _ = integration.newmark(M, 0 * K, K, np.zeros((1001, 4)), 0.1, u0, v0, beta=1 / 6)
    energy = 0.5 * np.einsum("ti,ij,tj->t", v, M, v) + 0.5 * np.einsum("ti,ij,tj->t", u, K, u)
    return np.abs(energy / energy[0] - 1).max()


@answer(
    "04.3", rtol=1e-6, atol=1e-9, hint="u at t = 5 s, all four DoF: compare with newmark_textbook"
)
def _own_newmark_step():
    from . import integration

    M, K, u0, v0 = _chain()
    u, _, _ = integration.newmark_textbook(
        M, 0.02 * K, K, np.zeros((501, 4)), 0.01, u0, v0, beta=1 / 6
    )
    return u[-1]


# --- notebook 05 ---


@answer(
    "05.1", rtol=0.0, atol=0.5, hint="lift_off_probability('C', v).max() < 1e-3 for v = 1..30 m/s"
)
def _class_c_speed_limit():
    from . import spectral

    return max(v for v in range(1, 31) if spectral.lift_off_probability("C", float(v)).max() < 1e-3)


@answer(
    "05.2",
    rtol=0.03,
    hint="spectral_response('H', v).acceleration_rms[0] at 20 m/s over that at 5 m/s",
)
def _seat_growth_5_to_20():
    from . import spectral

    rms = [spectral.spectral_response("H", v).acceleration_rms[0] for v in (5.0, 20.0)]
    return rms[1] / rms[0]


# --- notebook 06 ---

# --- notebook 07 ---

# --- notebook 08 ---

# --- notebook 09 ---

# --- notebook 10 ---

# --- notebook 11 ---

# --- notebook 12 ---

# --- notebook 13 ---
