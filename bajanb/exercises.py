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

from .road import _seed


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


def _significant_digits(value) -> int | None:
    """Significant digits a typed number carries (``0.63`` -> 2), or None past 6 digits.

    A student who copies a printed number types as many digits as the notebook shows; a
    computed float carries about 16, and is then judged by the answer's tolerances alone.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        return None
    number = float(value)
    if not np.isfinite(number) or number == 0.0:
        return None
    mantissa = f"{abs(number):.6e}".split("e")[0].replace(".", "").rstrip("0")
    digits = len(mantissa)
    return digits if digits <= 6 else None


def _matches_rounded(given: np.ndarray, expected: np.ndarray, raw) -> bool:
    """True when each typed entry equals the reference rounded to the digits typed (>= 2)."""
    entries = np.ravel(np.asarray(raw, dtype=object)) if np.ndim(raw) else [raw]
    digits = [_significant_digits(entry) for entry in entries]
    if len(digits) != expected.size or any(d is None or d < 2 for d in digits):
        return False
    for typed, reference, d in zip(given.ravel(), expected.ravel(), digits, strict=True):
        if reference == 0 or not np.isfinite(reference):
            return False
        exponent = int(np.floor(np.log10(abs(reference)))) - d + 1
        # half a unit in the last typed digit, plus a little for the float's own rounding
        if abs(typed - reference) > 0.5 * 10.0**exponent * (1 + 1e-9):
            return False
    return True


def _shape_words(shape: tuple) -> str:
    return "a single number" if shape == () else f"an array of shape {shape}"


def _verdict(key: str, value) -> tuple[bool, str]:
    """(right, message) for exercise `key`: the shared judge of :func:`check`."""
    if key not in ANSWERS:
        raise KeyError(f"no exercise {key!r}; known: {sorted(ANSWERS)}")
    if value is None or value is Ellipsis:
        return False, "put your answer in place of the ... and run the cell again."
    reference = ANSWERS[key]
    expected = np.asarray(reference.compute())
    if expected.dtype.kind in "US":
        typed = np.asarray(value, dtype=object)
        if typed.shape != expected.shape:
            return False, f"not yet: the answer is {_shape_words(expected.shape)} of text."
        same = all(
            str(a).strip().casefold() == str(b).strip().casefold()
            for a, b in zip(np.ravel(typed), np.ravel(expected), strict=True)
        )
        return same, "right." if same else "not yet."
    try:
        given = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return False, "not yet: the answer is a number (or numbers), in SI units."
    if given.shape != expected.shape:
        return False, (
            f"your answer is {_shape_words(given.shape)}; the exercise asks for "
            f"{_shape_words(expected.shape)}."
        )
    close = np.allclose(given, expected, rtol=reference.rtol, atol=reference.atol)
    if close or _matches_rounded(given, expected, value):
        return True, "right."
    for factor, words in (
        (100.0, "a percentage; give it as a fraction"),
        (0.01, "a fraction; give it as a percentage"),
    ):
        if np.allclose(given, factor * expected, rtol=max(reference.rtol, 0.01)):
            return False, f"not yet: this looks like {words}."
    return False, "not yet."


def is_right(key: str, value) -> bool:
    """True when `value` answers exercise `key`: within its tolerance or as printed.

    Parameters
    ----------
    key : str
        ``"NN.k"``: notebook NN, exercise k.
    value : float, array_like or str
        The student's answer, in the unit the exercise asks for. Text compares without
        case or surrounding space; a typed number is also right when it equals the
        answer rounded to the digits typed (at least two significant digits), so a value
        copied from a printed table is accepted.

    Returns
    -------
    bool
        True when `value` has the answer's shape and is right.

    Examples
    --------
    >>> @answer("doc.1", rtol=1e-3)
    ... def _two():
    ...     return 2.0004
    >>> is_right("doc.1", 2.001), is_right("doc.1", 2.1), is_right("doc.1", 2.0)
    (True, False, True)
    >>> _ = ANSWERS.pop("doc.1")
    """
    return _verdict(key, value)[0]


def check(key: str, value) -> None:
    """Print whether `value` answers exercise `key`, without printing the answer.

    Parameters
    ----------
    key : str
        ``"NN.k"``: notebook NN, exercise k.
    value : float, array_like or str
        The student's answer, in the unit the exercise asks for (see :func:`is_right`).

    Returns
    -------
    None
        The verdict is printed: right, not yet (with the hint), or what is wrong with the
        answer's form (its shape, or a percentage where a fraction is asked).

    Examples
    --------
    >>> @answer("doc.2", rtol=1e-6, hint="The mass is in kg.")
    ... def _mass():
    ...     return 82.4
    >>> check("doc.2", 82.4)
    Exercise doc.2: right.
    >>> check("doc.2", 0.0824)
    Exercise doc.2: not yet. Hint: The mass is in kg.
    >>> check("doc.2", [82.4])
    Exercise doc.2: your answer is an array of shape (1,); the exercise asks for a single number.
    >>> check("doc.2", ...)
    Exercise doc.2: put your answer in place of the ... and run the cell again.
    >>> _ = ANSWERS.pop("doc.2")
    >>> @answer("doc.3", rtol=0.01)
    ... def _share():
    ...     return 0.25
    >>> check("doc.3", 25.0)
    Exercise doc.3: not yet: this looks like a percentage; give it as a fraction.
    >>> _ = ANSWERS.pop("doc.3")
    """
    right, message = _verdict(key, value)
    hint = ANSWERS[key].hint
    if message == "not yet." and hint:
        message = f"not yet. Hint: {hint}"
    print(f"Exercise {key}: {message}")


# --- functions a student writes ---


@dataclass(frozen=True)
class FunctionAnswer:
    """A registered reference function for a build-it exercise.

    Attributes
    ----------
    reference : callable
        The package's own function, called with the same keyword arguments as the student's.
    cases : callable
        ``cases(rng) -> dict``: one random valid set of keyword arguments.
    rtol, atol : float
        Tolerances of the comparison (dimensionless; the output's unit).
    hint : str
        Printed when a case fails; it guides without giving the call or the formula.
    compare : callable or None
        ``compare(student_output, reference_output, inputs) -> bool`` for outputs that are
        judged by a property rather than equality (a random road by its periodogram);
        None compares with ``numpy.allclose``.
    """

    reference: Callable[..., object]
    cases: Callable[[np.random.Generator], dict]
    rtol: float
    atol: float
    hint: str
    compare: Callable[[object, object, dict], bool] | None = None


FUNCTIONS: dict[str, FunctionAnswer] = {}


def function_answer(key, cases, rtol=1e-6, atol=0.0, hint="", compare=None):
    """Register a reference function for the build-it exercise `key`.

    Parameters
    ----------
    key : str
        ``"NN.k"``: notebook NN, exercise k (shared with :data:`ANSWERS`' keys: unique).
    cases : callable
        ``cases(rng) -> dict`` of keyword arguments, one random valid case per call.
    rtol, atol : float, optional
        Tolerances (dimensionless; the output's unit).
    hint : str, optional
        Printed with a failing case.
    compare : callable, optional
        ``compare(student_output, reference_output, inputs) -> bool``; default allclose.

    Returns
    -------
    callable
        A decorator that registers the reference function and returns it unchanged.
    """

    def register(reference):
        if key in FUNCTIONS or key in ANSWERS:
            raise ValueError(f"exercise key {key!r} is registered twice")
        FUNCTIONS[key] = FunctionAnswer(reference, cases, rtol, atol, hint, compare)
        return reference

    return register


def _same_output(given, expected, rtol, atol) -> bool:
    try:
        given, expected = np.asarray(given, dtype=complex), np.asarray(expected, dtype=complex)
    except (TypeError, ValueError):
        return False
    return given.shape == expected.shape and bool(
        np.allclose(given, expected, rtol=rtol, atol=atol)
    )


def _show(value) -> str:
    text = np.array2string(np.asarray(value), precision=4, threshold=12, separator=", ")
    return text if len(text) < 300 else text[:300] + " ..."


def _first_failure(registered: FunctionAnswer, fn, n: int, seed):
    """(inputs, student's output or exception, reference output) of the first failing case."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        inputs = registered.cases(rng)
        expected = registered.reference(**inputs)
        try:
            given = fn(**inputs)
        except Exception as error:  # the student's code: report whatever it raised
            return inputs, error, expected
        if registered.compare is not None:
            right = registered.compare(given, expected, inputs)
        else:
            right = _same_output(given, expected, registered.rtol, registered.atol)
        if not right:
            return inputs, given, expected
    return None


def check_function(key: str, fn, n: int = 20, seed=0) -> None:
    """Call a student's function on `n` random valid inputs and compare it with the package's.

    Parameters
    ----------
    key : str
        ``"NN.k"``: the build-it exercise.
    fn : callable
        The student's function, called with the keyword arguments the exercise names.
    n : int, optional
        Number of random cases (dimensionless, >= 1).
    seed : int, SeedSequence or Generator, optional
        Seed of the cases, so that a failing case can be reproduced (see Seeds in
        :mod:`bajanb.road`).

    Returns
    -------
    None
        Prints "right on N random cases", or the first case that fails with its inputs and
        both outputs (never the reference's code).

    Examples
    --------
    >>> @function_answer("doc.4", cases=lambda rng: {"x": rng.uniform(-2, 2, 3)})
    ... def _square(x):
    ...     return x**2
    >>> check_function("doc.4", lambda x: x * x)
    Exercise doc.4: right on 20 random cases.
    >>> check_function("doc.4", lambda x: 2 * x, n=3)  # doctest: +ELLIPSIS
    Exercise doc.4: not yet. For x = [...]
      your function returned [...]
      the reference gives    [...]
    >>> _ = FUNCTIONS.pop("doc.4")
    """
    if key not in FUNCTIONS:
        raise KeyError(f"no build-it exercise {key!r}; known: {sorted(FUNCTIONS)}")
    if fn is None or fn is Ellipsis or not callable(fn):
        print(f"Exercise {key}: define your function and pass it (the name, without calling it).")
        return
    registered = FUNCTIONS[key]
    failure = _first_failure(registered, fn, int(n), _seed(seed))
    if failure is None:
        print(f"Exercise {key}: right on {int(n)} random cases.")
        return
    inputs, given, expected = failure
    if given is None:
        print(f"Exercise {key}: not yet: your function returned None (is `return` missing?).")
        return
    shown = ", ".join(f"{name} = {_show(value)}" for name, value in inputs.items())
    lines = [f"Exercise {key}: not yet. For {shown}"]
    if isinstance(given, Exception):
        lines.append(f"  your function raised {type(given).__name__}: {given}")
    else:
        lines.append(f"  your function returned {_show(given)}")
    lines.append(f"  the reference gives    {_show(expected)}")
    if registered.hint:
        lines.append(f"  Hint: {registered.hint}")
    print("\n".join(lines))


# The answers, one block per notebook, in course order.
# Keep each block under its own header so that notebooks can add answers independently.

# --- notebook 00 ---


@answer("00.1", rtol=1e-3, hint="add the six masses (two of each wheel) and multiply by g")
def _car_weight():
    from .fullcar import static_wheel_loads

    return float(static_wheel_loads().sum())  # N; the tires carry the whole weight


@answer(
    "00.2",
    rtol=1e-3,
    hint="antiphase: the delay T = l / v is half a period of the input",
)
def _rear_antiphase_frequency():
    from .fullcar import BAJA

    return 1.0 / (2.0 * BAJA.wheelbase / (36.0 / 3.6))  # Hz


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


def _road_cases(rng):
    """A random valid road: class, speed (m/s), a record of 1 or 2 km (s), dt (s)."""
    speed = float(rng.choice([5.0, 7.5, 10.0, 15.0, 20.0]))
    return {
        "road_class": str(rng.choice(list("ABCDEFGH"))),
        "speed": speed,
        "duration": 50.0 * float(np.ceil(1000.0 / speed / 50.0)) * float(rng.choice([1, 2])),
        "dt": 5e-3,  # s: the band's top, 2.83 cycles/m x 20 m/s, lies below 1 / (2 dt)
        "seed": int(rng.integers(0, 2**31)),
    }


def road_statistics_agree(height, _reference, inputs, risk=1e-6, sigmas=6.0) -> bool:
    """Is `height` a random road of Eq. 1's PSD? Judged by its periodogram and its variance.

    A road from Eq. 4 (amplitudes sqrt(2 Gd df), random phases) passes exactly; so does one
    with Gaussian random amplitudes, whose periodogram scatters as Gd times an exponential
    variable on each line (so the mean over m lines, times m / Gd, is Gamma(m) distributed).
    The checks:

    - in each octave of ISO 8608's band, the mean of periodogram / Eq. 1 lies between the
      `risk` and 1 - `risk` quantiles of Gamma(m) / m, for the octave's m lines;
    - the variance is the integral of Eq. 1 over the band, within `sigmas` standard errors
      (sqrt of the sum over the lines of (Gd df)^2) plus the line grid's Riemann error
      (at most Gd df at the band's lower edge, Gd falling with f);
    - outside the band the periodogram holds under 1 % of the variance.

    Parameters
    ----------
    height : array_like, shape (T,)
        The student's road heights in m, T = duration / dt samples.
    _reference : ndarray
        The package's road (unused: two random roads are compared by their statistics).
    inputs : dict
        road_class, speed (m/s), duration (s), dt (s), seed.
    risk : float, optional
        Chance that one octave of a right road is refused (dimensionless).
    sigmas : float, optional
        Tolerance of the variance in standard errors (dimensionless).

    Returns
    -------
    bool

    Examples
    --------
    >>> from bajanb.road import road_profile
    >>> case = {"road_class": "D", "speed": 10.0, "duration": 100.0, "dt": 5e-3, "seed": 3}
    >>> right = road_profile(**case).right
    >>> road_statistics_agree(right, right, case), road_statistics_agree(right / 2, right, case)
    (True, False)
    """
    import scipy.stats

    from . import road

    try:
        height = np.asarray(height, dtype=float)
    except (TypeError, ValueError):
        return False
    steps = round(inputs["duration"] / inputs["dt"])
    if height.shape != (steps,) or not np.all(np.isfinite(height)):
        return False
    speed, duration, df = inputs["speed"], inputs["duration"], 1.0 / inputs["duration"]
    low, high = road.ISO_BAND[0] * speed, road.ISO_BAND[1] * speed
    f = np.fft.rfftfreq(steps, inputs["dt"])
    pxx = 2.0 * np.abs(np.fft.rfft(height - height.mean()) / steps) ** 2 * duration
    inside = (f >= low) & (f <= high)
    eq1 = road.temporal_psd(f[inside], speed, inputs["road_class"])
    ratio = pxx[inside] / eq1
    for start in low * 2.0 ** np.arange(np.ceil(np.log2(high / low))):
        octave = (f[inside] >= start) & (f[inside] < 2.0 * start)
        m = int(octave.sum())
        if m and not (
            scipy.stats.gamma.ppf(risk, m) / m
            <= ratio[octave].mean()
            <= scipy.stats.gamma.ppf(1.0 - risk, m) / m
        ):
            return False
    grid = np.geomspace(low, high, 4001)
    expected = np.trapezoid(road.temporal_psd(grid, speed, inputs["road_class"]), grid)
    grid_error = road.temporal_psd(low, speed, inputs["road_class"]) * df  # Riemann sum's
    error = sigmas * np.sqrt(np.sum((eq1 * df) ** 2)) + grid_error
    variance = np.var(height)
    outside = np.sum(pxx[~inside][1:]) * df
    return bool(abs(variance - expected) <= error and outside <= 0.01 * variance)


@function_answer(
    "01.4",
    cases=_road_cases,
    compare=road_statistics_agree,
    hint="one line on each FFT bin k / duration inside ISO 8608's band, carrying the power "
    "of Eq. 1 over one bin, with a random phase; mind how numpy's inverse FFT scales",
)
def _road_by_inverse_fft(road_class, speed, duration, dt, seed):
    from . import road

    return road.road_profile(road_class, speed, duration, dt, seed=seed).right  # m


# --- notebook 02 ---


def _quarter_car_cases(rng):
    """Random corners about Table 2's front corner (each parameter 0.5x to 2x) and frequencies."""
    from .quartercar import BAJA_FRONT

    names = (
        "sprung_mass",
        "unsprung_mass",
        "suspension_stiffness",
        "suspension_damping",
        "tire_stiffness",
    )
    corner = {name: getattr(BAJA_FRONT, name) * rng.uniform(0.5, 2.0) for name in names}
    return {"f": np.sort(rng.uniform(0.0, 30.0, 8))} | corner


@function_answer(
    "02.1",
    cases=_quarter_car_cases,
    rtol=1e-6,
    atol=1e-12,
    hint="substitute z = Z exp(i w t) in both equations of motion: a 2x2 linear system for "
    "(Z_s, Z_u) at each frequency, with the road entering through the tire only; this time "
    "the wheel's unknown is the answer.",
)
def _wheel_transmissibility(
    f, sprung_mass, unsprung_mass, suspension_stiffness, suspension_damping, tire_stiffness
):
    from .quartercar import QuarterCarParameters, transmissibility

    corner = QuarterCarParameters(
        sprung_mass, unsprung_mass, suspension_stiffness, suspension_damping, tire_stiffness
    )
    return transmissibility(f, corner)[:, 1]  # Z_u / Z_r, m/m, complex


@answer(
    "02.2",
    rtol=0.02,
    hint="the travel variance depends only on the road velocity's PSD, the corner's total mass "
    "and its damper; 54 km/h is 15 m/s.",
)
def _front_travel_rms_class_d_15():
    from .quartercar import BAJA_FRONT, response_variances

    return response_variances(BAJA_FRONT, "D", 15.0).suspension_travel ** 0.5  # m


@answer(
    "02.3",
    rtol=0.02,
    hint="the tire-load variance has the form a / c_s + b c_s: where is its derivative zero? "
    "Change only the rear spring, then minimise.",
)
def _rear_road_holding_damping_stiffer_spring():
    import dataclasses

    from .quartercar import BAJA_REAR, optimum_damping

    stiffer = dataclasses.replace(
        BAJA_REAR, suspension_stiffness=1.5 * BAJA_REAR.suspension_stiffness
    )
    return optimum_damping(stiffer, "road_holding")  # N s/m


@answer(
    "02.4",
    rtol=0.02,
    hint="how does a variance on a w = 2 road grow with speed? Compute it at one speed, then "
    "scale.",
)
def _front_speed_tire_rms_third_of_static_class_c():
    from .quartercar import BAJA_FRONT, GRAVITY, response_variances

    static = (BAJA_FRONT.sprung_mass + BAJA_FRONT.unsprung_mass) * GRAVITY
    per_speed = response_variances(BAJA_FRONT, "C", 1.0).tire_load  # N^2 at 1 m/s
    return (static / 3) ** 2 / per_speed  # m/s


# --- notebook 03 ---


@answer(
    "03.1",
    rtol=0.005,  # tighter than the 0.8 % between the answer and the 2.21 Hz ride estimate
    hint="a rigid cushion ties the driver to the body: which mode is then the lowest, and "
    "what mass does it carry?",
)
def _rigid_seat_bounce():
    import dataclasses

    from . import fullcar, modal

    rigid = dataclasses.replace(fullcar.BAJA, seat_stiffness=1e9)
    M, _, K = fullcar.matrices(rigid)
    return modal.modal_analysis(M, K).frequencies[0]


@answer(
    "03.2",
    rtol=0.003,
    hint="change only the front wheels' mass; find the mode by its kinetic-energy shares and "
    "the signs of its FR and FL entries, not by its number.",
)
def _heavier_front_wheels_in_phase_mode():
    import dataclasses

    from . import fullcar, modal

    heavy = dataclasses.replace(fullcar.BAJA, front_wheel_mass=10.0)
    M, _, K = fullcar.matrices(heavy)
    result = modal.modal_analysis(M, K)
    shapes = result.shapes
    front = np.abs(shapes[4:6]).min(axis=0) >= 0.5 * np.abs(shapes).max(axis=0)
    in_phase = front & (shapes[4] * shapes[5] > 0)
    (mode,) = np.flatnonzero(in_phase)
    return result.frequencies[mode]  # Hz


@answer(
    "03.3",
    rtol=0.01,
    hint="halve both axles' suspension damping (not the tires'); an overdamped mode has a "
    "damped frequency of zero.",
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


def _scaled_car_cases(rng):
    """A random car: every field of Table 2's car scaled by 0.7 to 1.3."""
    import dataclasses

    from .fullcar import BAJA

    scaled = {
        field.name: getattr(BAJA, field.name) * rng.uniform(0.7, 1.3)
        for field in dataclasses.fields(BAJA)
    }
    return {"car": dataclasses.replace(BAJA, **scaled)}


@function_answer(
    "03.4",
    cases=_scaled_car_cases,
    rtol=1e-9,
    atol=1e-9,
    hint="one row r per link (seat cushion, four suspensions, four tires): the stretch of the "
    "link is r @ x. Mind the signs: positive pitch lowers the nose, positive roll raises the "
    "right side, y is positive to the left.",
)
def _stiffness_matrix(car):
    from .fullcar import matrices

    return matrices(car)[2]  # N/m and N m/rad, 8 x 8


# --- notebook 04 ---


def _chain():
    """Notebook 04's 4-DoF chain: M (kg), K (N/m), u0 (m), v0 (m/s)."""
    M = np.diag([2.0, 1.5, 1.0, 0.5])
    K = 10.0 * np.array([[3.0, -1, 0, 0], [-1, 2, -1, 0], [0, -1, 2, -1], [0, 0, -1, 1]])
    return M, K, np.array([1.0, 0.0, -0.5, 0.0]), np.array([0.0, 2.0, 0.0, -1.0])


@answer(
    "04.1",
    rtol=0.01,
    hint="in ms; rear tires twice as stiff; a step is unstable once an eigenvalue of its "
    "step matrix leaves the unit circle: bisect between a stable and an unstable step",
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
    "04.4", rtol=1e-6, atol=1e-9, hint="u at t = 5 s, all four DoF: compare with newmark_textbook"
)
def _own_newmark_step():
    from . import integration

    M, K, u0, v0 = _chain()
    u, _, _ = integration.newmark_textbook(
        M, 0.02 * K, K, np.zeros((501, 4)), 0.01, u0, v0, beta=1 / 6
    )
    return u[-1]


def _random_spd(rng, n, scale):
    """A random symmetric positive-definite n x n matrix, entries of order `scale`."""
    A = rng.normal(size=(n, n))
    return scale * (A @ A.T / n + 0.5 * np.eye(n))


def _newmark_step_case(rng):
    n = int(rng.integers(1, 6))
    return {
        "M": _random_spd(rng, n, 2.0),
        "C": _random_spd(rng, n, 5.0),
        "K": _random_spd(rng, n, 500.0),
        "u": rng.normal(size=n),
        "v": rng.normal(size=n),
        "a": rng.normal(size=n),
        "f_next": rng.normal(size=n),
        "dt": float(rng.uniform(1e-3, 0.05)),
        "beta": float(rng.choice([1 / 4, 1 / 6])),
        "gamma": 0.5,
    }


@function_answer(
    "04.3",
    cases=_newmark_step_case,
    rtol=1e-8,
    atol=1e-10,
    hint="solve the effective stiffness against the effective load for u_next first; then "
    "a_next from the displacement assumption, v_next from the velocity one. Return (u, v, a).",
)
def _newmark_step(M, C, K, u, v, a, f_next, dt, beta, gamma):
    """One Newmark step from (u, v, a) at t_j to t_j + dt (Rao, Sec. 11.7).

    M, C, K in kg, N s/m, N/m (n x n); u, v, a in m, m/s, m/s^2 and f_next in N (n,);
    dt in s; beta, gamma dimensionless. Returns (u, v, a) at t_j + dt, each (n,).

    Examples
    --------
    >>> from bajanb import integration
    >>> M, C, K = np.diag([2.0, 1.0]), np.diag([0.5, 0.2]), np.array([[30.0, -10], [-10, 10]])
    >>> u0, v0 = np.array([0.1, -0.2]), np.array([0.3, 0.0])
    >>> F = np.array([[0.0, 1.0], [2.0, -1.0]])
    >>> a0 = np.linalg.solve(M, F[0] - C @ v0 - K @ u0)
    >>> step = _newmark_step(M, C, K, u0, v0, a0, F[1], 0.01, 1 / 6, 0.5)
    >>> textbook = integration.newmark_textbook(M, C, K, F, 0.01, u0, v0, beta=1 / 6)
    >>> all(np.allclose(mine, theirs[1]) for mine, theirs in zip(step, textbook))
    True
    """
    c0, c1, c2 = 1 / (beta * dt**2), 1 / (beta * dt), 1 / (2 * beta) - 1
    d0, d1, d2 = gamma / (beta * dt), gamma / beta - 1, dt / 2 * (gamma / beta - 2)
    K_hat = K + c0 * M + d0 * C
    F_hat = f_next + M @ (c0 * u + c1 * v + c2 * a) + C @ (d0 * u + d1 * v + d2 * a)
    u_next = np.linalg.solve(K_hat, F_hat)
    a_next = c0 * (u_next - u) - c1 * v - c2 * a
    v_next = v + dt * ((1 - gamma) * a + gamma * a_next)
    return u_next, v_next, a_next


# --- notebook 05 ---


@answer(
    "05.1",
    rtol=0.0,
    atol=0.5,
    hint="a whole number of m/s: the fastest speed at which the worst tire's Gaussian share "
    "is still below 0.001",
)
def _class_c_speed_limit():
    from . import spectral

    def below(v):  # the worst tire's Gaussian share on class C at v m/s is below 0.1 %
        return spectral.lift_off_probability("C", float(v)).max() < 1e-3

    low, high = 1, 31  # the share grows with speed: bisect for the last whole m/s below it
    while high - low > 1:
        middle = (low + high) // 2
        low, high = (middle, high) if below(middle) else (low, middle)
    return low


@answer(
    "05.2",
    rtol=0.03,
    hint="the seat's stationary acceleration RMS (frequency domain) at 20 m/s over 5 m/s",
)
def _seat_growth_5_to_20():
    from . import spectral

    rms = [spectral.spectral_response("H", v).acceleration_rms[0] for v in (5.0, 20.0)]
    return rms[1] / rms[0]


# --- notebook 06 ---


@answer(
    "06.1",
    rtol=0.01,
    hint="54 km/h is 15 m/s; at the first heave notch the rear wheel is in the trough behind the "
    "front wheel's crest: how many wavelengths is the wheelbase then?",
)
def _first_heave_notch_at_15():
    from .fullcar import BAJA

    return 15.0 / (2 * BAJA.wheelbase)  # Hz


@answer(
    "06.2",
    rtol=0.01,
    hint="how many wavelengths fit the wheelbase when both axles are at the same height of the "
    "wave? Read the damped frequency of the mode whose kinetic energy is mostly pitch, as the "
    "notebook names modes.",
)
def _speed_pitch_notch_on_damped_pitch():
    from .fullcar import BAJA, DOF_NAMES, matrices
    from .modal import damped_modes

    M, C, K = matrices(BAJA)
    damped = damped_modes(M, C, K)
    energy = np.abs(damped.shapes) ** 2 * np.diag(M)[:, None]  # kinetic energy per DoF and mode
    pitch = [DOF_NAMES[k] for k in energy.argmax(axis=0)].index("pitch")
    return BAJA.wheelbase * damped.damped_frequencies[pitch]  # m/s: f l / v = 1


@answer(
    "06.3",
    rtol=0.02,
    hint="first find the sqrt(gamma) at which the roll/heave PSD ratio of the left/right section "
    "is 1/2, then the spatial frequency n at which Eq. 3 gives that gamma; a wavelength is 1 / n.",
)
def _wavelength_where_roll_is_half_heave():
    root = (1 - 0.5) / (1 + 0.5)  # sqrt(gamma) with (1 - root) / (1 + root) = 1/2
    cutoff = 0.2  # cycles/m: v_l of Eq. 3
    n_half = cutoff * (1 / root**2 - 1) ** 0.5  # gamma = v_l^2 / (v_l^2 + n^2), solved for n
    return 1 / n_half  # m


@answer(
    "06.4",
    rtol=0.01,
    hint="a_w at 10 and at 20 m/s, each from the call in the exercise (seat: entry 0); if "
    "a_w grows as v^p, by what factor does it grow when the speed doubles?",
)
def _seat_exponent_10_to_20():
    import math

    from .spectral import spectral_response

    low, high = (
        spectral_response("C", v, curve="Wk").weighted_acceleration_rms[0] for v in (10.0, 20.0)
    )
    return math.log(high / low) / math.log(2.0)  # dimensionless


def _seat_psd_cases(rng):
    from .road import ISO_BAND
    from .spectral import road_transmissibility

    speed = rng.uniform(3.0, 20.0)
    low, high = max(0.5, ISO_BAND[0] * speed), min(25.0, ISO_BAND[1] * speed)
    f = np.sort(rng.uniform(low, high, int(rng.integers(3, 12))))  # inside the ISO band
    return {
        "H": road_transmissibility(f),
        "f": f,
        "speed": speed,
        "road_class": str(rng.choice(list("ABCDE"))),
        "wheelbase": float(rng.uniform(0.0, 2.0)),
    }


@function_answer(
    "06.5",
    cases=_seat_psd_cases,
    rtol=1e-9,
    atol=1e-30,
    hint="S_x[i, j] is E[x_i conj(x_j)] per Hz. FR and RR run on the right track, FL and RL on "
    "the left: two wheels on one track share its PSD, two on different tracks sqrt(gamma) of it, "
    "and a rear wheel is its front wheel delayed by l / v, a phase factor (mind it under conj). "
    "The seat is row 0 of H.",
)
def _seat_psd(H, f, speed, road_class, wheelbase):
    from .spectral import wheel_input_spectrum

    h = H[:, 0, :]  # (F, 4): the seat's transmissibility from each wheel input
    S_x = wheel_input_spectrum(f, speed, road_class, wheelbase)  # (F, 4, 4), m^2/Hz
    return np.real(np.einsum("fi,fij,fj->f", h, S_x, h.conj()))  # m^2/Hz


# --- notebook 07 ---


@answer(
    "07.1",
    rtol=0.01,
    hint="the seat's a_w is a function of the damping scale alone once the cushion is halved: "
    "compute it in the frequency domain (curve 'Wk', class D, 36 km/h is 10 m/s) and minimise it "
    "over the scale, e.g. with scipy.optimize.minimize_scalar",
)
def _lowest_aw_with_soft_cushion():
    import scipy.optimize

    from .explorer import car
    from .spectral import spectral_response

    def seat_aw(scale):
        params = car(damping_scale=scale, seat_stiffness_scale=0.5)
        return spectral_response("D", 10.0, params=params, curve="Wk").weighted_acceleration_rms[0]

    lowest = scipy.optimize.minimize_scalar(seat_aw, bounds=(0.25, 4.0), method="bounded")
    return lowest.fun  # m/s^2


@answer(
    "07.2",
    rtol=0.02,
    hint="ask the frequency domain (no random record) for the seat's Wk-weighted a_w of the car "
    "with its dampers doubled, on class C at 54 km/h (15 m/s)",
)
def _class_c_aw_at_54_kmh_dampers_doubled():
    from .explorer import car
    from .spectral import spectral_response

    params = car(damping_scale=2.0)
    return spectral_response("C", 54.0 / 3.6, params=params, curve="Wk").weighted_acceleration_rms[
        0
    ]  # m/s^2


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


@function_answer(
    "08.3",
    cases=lambda rng: {
        "a_w": rng.standard_normal(int(rng.integers(200, 3000))) * rng.uniform(0.1, 20.0),
        "fs": float(rng.choice([100.0, 500.0, 1000.0])),
    },
    rtol=1e-9,
    hint="read clause 6.3.2's integral over the whole record; with samples, dt is 1 / fs, "
    "and the dose has the unit m/s^1.75",
)
def _vdv_of_a_record(a_w, fs):
    from .comfort import vdv

    return vdv(a_w, fs)  # m/s^1.75


# --- notebook 09 ---


@answer("09.1", rtol=0.01, hint="the sag is (m_corner g - P) / k: solve it for P")
def _front_preload_for_25_mm_of_sag():
    from .design import spring_check
    from .fullcar import BAJA

    front = spring_check(BAJA)
    return float(front.corner_mass[0] * 9.81 - BAJA.front_suspension_stiffness * 0.025)


@answer("09.2", rtol=1e-6, hint="the argmin of the seat a_w over the damping scales")
def _best_damping_at_half_stiffness():
    from .design import sweep

    scales = np.geomspace(0.25, 4.0, 13)
    seat = sweep("D", 10.0, [0.5], scales)["seat_weighted_rms"][0]
    return float(scales[np.argmin(seat)])


# --- notebook 10 ---


@answer(
    "10.1",
    rtol=0.01,
    hint="energy, from release to the deepest squeeze: what the fall gives, the tire spring "
    "stores; mind that the wheel falls further than the drop height. Give the force in N",
)
def _dropped_wheel_peak_tire_force():
    from .fullcar import GRAVITY

    weight, stiffness, drop = 10.0 * GRAVITY, 4.0e4, 0.20  # N, N/m, m
    # m g (h + s) = k s^2 / 2 for the deepest squeeze s; the tire force is then k s
    return float(weight + np.sqrt(weight**2 + 2 * stiffness * weight * drop))  # N


@answer(
    "10.2",
    rtol=0.0,
    atol=1.0,
    hint="a sample is airborne where a unilateral tire's force is exactly zero; leave out "
    "the first 2 s, average over all four wheels and over the two roads, give it in %",
)
def _airborne_share_with_tire_damping_percent():
    import dataclasses

    from .fullcar import BAJA
    from .simulation import simulate

    damped = dataclasses.replace(BAJA, front_tire_damping=1500.0, rear_tire_damping=1500.0)
    shares = []
    for seed in range(2):
        run = simulate("E", 10.0, 20.0, 1e-3, params=damped, seed=seed, tire_contact="unilateral")
        shares.append(np.mean(run.tire_force[run.t >= 2.0] == 0))  # mean over wheels and samples
    return 100.0 * float(np.mean(shares))  # %


# --- notebook 11 ---


@answer(
    "11.1",
    rtol=0.02,
    hint="the bisection of sections 4 and 5 again, with the firmer damper on both axles; "
    "the answer is a drop height in m",
)
def _bottom_out_with_firmer_high_speed_bump():
    from .droptest import bottom_out_height
    from .shocks import Damper

    firmer = Damper.asymmetric(
        1520.0, 3040.0, knee=0.2, high_speed_bump=1000.0, high_speed_rebound=1500.0
    )
    return bottom_out_height(0.10, dampers=(firmer, firmer), dt=5e-4)  # 0.5 ms: converged


@answer(
    "11.2",
    rtol=0.01,
    hint="the drop test's energy balance has one entry for what the dampers absorbed "
    "and one for the potential energy lost: a ratio of the two",
)
def _damper_share_of_a_half_metre_drop():
    from .droptest import drop_test
    from .wheelhop import BumpStops

    balance = drop_test(height=0.5, duration=4.0, dt=5e-4, bump_stops=BumpStops()).energy()
    return balance["dampers"] / balance["potential_lost"]  # dimensionless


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
    rtol=0.01,
    hint="the rear lags the front by a phase set by the wheelbase and the spacing alone "
    "(section 1): ask for half a cycle, the smallest lag that puts the axles in opposition",
)
def _out_of_phase_spacing():
    """Longest whoops spacing (m) that puts the rear axle half a cycle behind the front: 2 l."""
    from .fullcar import BAJA

    return 2 * BAJA.wheelbase


@answer("12.3", hint="the name of the section, as a str, from RideStatistics.section_dose")
def _own_lap_worst_section():
    from .course import Course, Section
    from .endurance import ride_statistics

    mine = Course((Section("trail", "E", 500.0, 40 / 3.6), Section("rocks", "F", 100.0, 15 / 3.6)))
    stats = ride_statistics(mine, duration=mine.lap_time, seed=1)
    return max(stats.section_dose, key=stats.section_dose.get)


# --- notebook 13 ---


@answer(
    "13.1",
    rtol=0.03,
    hint="section 3's estimator on the upright's channel: name the DoF it sits on and hand "
    "it Table 2's car, at the log's mean speed",
)
def _example_roughness_from_the_front_left_upright_with_table_2s_car():
    from .fullcar import BAJA
    from .measured import EXAMPLE_SPEED, estimate_roughness, example_log

    log = example_log()
    return estimate_roughness(
        log.channels["fl_az"], log.fs, EXAMPLE_SPEED, "front_left", params=BAJA
    ).gd_n0


# --- notebook 14 ---


@answer(
    "14.1",
    rtol=0.02,
    hint="read the long section at v = 0 as section 1 reads the tracks, then its IRI as "
    "section 5 does (the first value it returns, in m/km)",
)
def _centre_line_iri():
    from pathlib import Path

    from .opencrg import read_crg
    from .roughness import iri

    path = Path(__file__).resolve().parents[1] / "notebooks" / "data" / "belgian_block.crg"
    return iri(*read_crg(path).profile(0.0))[0]
