"""The quarter car: one corner's sprung and unsprung mass on an ISO 8608 road.

Two DoF, both measured up from static equilibrium (Gillespie, ch. 5; Wong, ch. 7)::

    z_s  body (sprung mass m_s) vertical displacement    m  (up +)
    z_u  wheel (unsprung mass m_u) vertical displacement m  (up +)
    z_r  road height under the tire (the input)          m  (up +)

Suspension spring k_s and damper c_s between body and wheel, tire spring k_t
between wheel and road, no tire damping (so that the closed forms below exist).
Newton's second law on each mass, forces up positive::

    m_s z_s'' = -k_s (z_s - z_u) - c_s (z_s' - z_u')
    m_u z_u'' =  k_s (z_s - z_u) + c_s (z_s' - z_u') - k_t (z_u - z_r)

On a road of ISO 8608 class with waviness w = 2 the road height has the temporal
PSD Gd(n0) n0^2 v / f^2 (the paper's Eq. 1 in time), so the road *velocity* z_r'
is white: one-sided PSD S = (2 pi n0)^2 Gd(n0) v in (m/s)^2/Hz at every frequency.
For that input, with M = m_s + m_u, the stationary variances are
(Gobbi and Mastinu, J. Sound Vib. 245 (2001) 457; Lyapunov equation of the
state-space model, see :func:`state_space`)::

    var(z_s'')       = S / 4 * (k_t c_s / m_s^2 + k_s^2 M / (m_s^2 c_s))
    var(z_s - z_u)   = S / 4 * M / c_s
    var(F_t)         = S / 4 * (k_t M^2 c_s / m_s^2
                                + (k_s^2 M^2 / m_s + m_u (k_t - k_s M / m_s)^2) / c_s)

with F_t = k_t (z_r - z_u) the dynamic tire load. Body acceleration and tire load
are a / c_s + b c_s in c_s, so each has one optimum damping sqrt(a / b)
(:func:`optimum_damping`); suspension travel only falls with more damping.

This module needs only numpy and scipy and imports nothing from the rest of
``bajanb``, so it can be copied alone. It therefore repeats two small tables: the
ISO 8608 class values Gd(n0) (the same as :data:`bajanb.road.CLASSES`) and the
Table 2 numbers it takes ``BAJA_FRONT`` and ``BAJA_REAR`` from (the same as
:data:`bajanb.fullcar.BAJA`); tests check both against the originals.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

REFERENCE_SPATIAL_FREQUENCY = 0.1
"""n0 of ISO 8608, in cycles/m."""

GRAVITY = 9.80665
"""Standard gravity in m/s^2."""

ISO_8608_CLASSES = {
    "A": 16e-6,
    "B": 64e-6,
    "C": 256e-6,
    "D": 1024e-6,
    "E": 4096e-6,
    "F": 16384e-6,
    "G": 65536e-6,
    "H": 262144e-6,
}
"""Degree of roughness Gd(n0) in m^3 per class (geometric mean, ISO 8608 Table 1)."""

PARAMETER_RANGES = {"mass": 1e6, "stiffness": 1e9, "damping": 1e7}
"""Largest accepted value of each kind of :class:`QuarterCarParameters` field, by name ending,
in kg, N/m and N s/m (each must also be > 0): wide, but physical, as
:data:`bajanb.fullcar.PARAMETER_RANGES`."""

MAX_SPEED = 1000.0
"""Largest accepted speed in m/s (as :mod:`bajanb.spectral`)."""

MAX_FREQUENCY = 1e9
"""Largest accepted frequency in Hz: far above any response of a car, and low enough that
the fourth power of 2 pi f in the transmissibility's determinant cannot overflow."""


# Argument checks. The same short block sits in each core module (road, fullcar, modal,
# integration, comfort) and in quartercar, so that each one can be copied alone; keep the
# copies alike.


def _real(name, value, low=-math.inf, high=math.inf, above=False, unit=""):
    """`value` as a float, if it is a finite real number (Python or numpy; not a bool, complex
    or str) with low <= value <= high (low < value if `above`); else TypeError/ValueError."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(
        value, (int, float, np.integer, np.floating)
    ):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__} {value!r:.50}")
    try:
        value = float(value)
    except OverflowError:
        value = math.inf
    if not (math.isfinite(value) and (value > low if above else value >= low) and value <= high):
        bounds = [f"{'>' if above else '>='} {low:g}"] if low > -math.inf else []
        bounds += [f"<= {high:g}"] if high < math.inf else []
        limits = "".join(f" and {bound}" for bound in bounds) + (f" {unit}" if unit else "")
        raise ValueError(f"{name} must be finite{limits}, got {value!r}")
    return value


def _array(name, value, shape=None, low=-math.inf, above=False):
    """`value` as a float ndarray, if it holds real numbers (not bools, complex or str), all
    finite and >= low (> low if `above`), with `shape` (a str entry is any length: ("T", 4))."""
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be an array of real numbers ({error})") from None
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{name} must hold real numbers, got an array of dtype {array.dtype}")
    if shape is not None and (
        array.ndim != len(shape)
        or any(isinstance(s, int) and s != n for s, n in zip(shape, array.shape, strict=False))
    ):
        wanted = "(" + ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
        raise ValueError(f"{name} must have shape {wanted}, got {array.shape}")
    array = array.astype(float, copy=False)
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite (it holds NaN or inf)")
    if np.any(array <= low if above else array < low):
        raise ValueError(f"{name} must be {'>' if above else '>='} {low:g}, got {array.min()!r}")
    return array


@dataclass(frozen=True)
class QuarterCarParameters:
    """One corner of a car: body share, wheel, suspension and tire (no tire damping).

    Attributes
    ----------
    sprung_mass : float
        m_s, the body's static share at this corner (seat and driver included), kg.
    unsprung_mass : float
        m_u, wheel, hub and the moving part of the suspension, kg.
    suspension_stiffness : float
        k_s, N/m.
    suspension_damping : float
        c_s, N s/m; must be > 0 (with none the variances on a white-velocity
        road are infinite).
    tire_stiffness : float
        k_t, N/m.

    Each field must be a real number (Python or numpy; not a bool, complex or str) > 0 and
    at most :data:`PARAMETER_RANGES` of its kind (1e6 kg, 1e9 N/m, 1e7 N s/m); it is stored
    as a float.
    """

    sprung_mass: float
    unsprung_mass: float
    suspension_stiffness: float
    suspension_damping: float
    tire_stiffness: float

    def __post_init__(self):
        for field in fields(self):
            high = PARAMETER_RANGES[field.name.rsplit("_", 1)[1]]
            value = _real(field.name, getattr(self, field.name), 0.0, high, above=True)
            object.__setattr__(self, field.name, value)

    @property
    def body_frequency(self):
        """Body bounce frequency sqrt(k_s k_t / (k_s + k_t) / m_s) / (2 pi), in Hz.

        The ride rate k_s k_t / (k_s + k_t) is the suspension and the tire in series;
        a good approximation of the lower natural frequency when m_u << m_s.
        """
        ride_rate = (
            self.suspension_stiffness
            * self.tire_stiffness
            / (self.suspension_stiffness + self.tire_stiffness)
        )
        return math.sqrt(ride_rate / self.sprung_mass) / (2 * math.pi)

    @property
    def wheel_hop_frequency(self):
        """Wheel-hop frequency sqrt((k_s + k_t) / m_u) / (2 pi), body held still, in Hz."""
        stiffness = self.suspension_stiffness + self.tire_stiffness
        return math.sqrt(stiffness / self.unsprung_mass) / (2 * math.pi)

    @property
    def damping_ratio(self):
        """Body damping ratio c_s / (2 sqrt(k_s m_s)), dimensionless (wheel held still).

        A nominal ratio of the body on the suspension spring alone, not the damping of
        the coupled body mode: for :data:`BAJA_FRONT` it is 0.85, while the eigenvalues of
        :func:`state_space` give one oscillating pair, at 3.23 Hz with zeta = 0.41, and
        an overdamped wheel (two real eigenvalues).

        >>> import numpy as np
        >>> pole = [s for s in np.linalg.eigvals(state_space(BAJA_FRONT)[0]) if s.imag > 0]
        >>> zeta = float(-pole[0].real / abs(pole[0]))
        >>> round(BAJA_FRONT.damping_ratio, 2), len(pole), round(zeta, 2)
        (0.85, 1, 0.41)
        """
        return self.suspension_damping / (
            2 * math.sqrt(self.suspension_stiffness * self.sprung_mass)
        )


# Table 2 of the paper (the numbers of bajanb.fullcar.BAJA, repeated so that this
# module stands alone): seat m1 at l_s, body m2 at the centre of mass, axles at
# l_f ahead of and l_r behind it.
_SEAT_MASS, _BODY_MASS = 82.4, 191.7  # m1, m2 in kg
_SEAT_X = -0.0159  # l_s in m (negative: behind the centre of mass)
_FRONT_AXLE, _REAR_AXLE = 0.8367, 0.5666  # l_f, l_r in m
_WHEELBASE = _FRONT_AXLE + _REAR_AXLE


def _corner_sprung_mass(front):
    """Lever rule: the share of m1 + m2 one corner of an axle carries at rest, in kg.

    Moments about the other axle give the axle's load; the two corners of an
    axle share it equally on average (this is what the full car's static loads
    give per axle, whatever the seat's small lateral offset does to each side).
    """
    if front:
        arm_body, arm_seat = _REAR_AXLE, _REAR_AXLE + _SEAT_X
    else:
        arm_body, arm_seat = _FRONT_AXLE, _FRONT_AXLE - _SEAT_X
    return (_BODY_MASS * arm_body + _SEAT_MASS * arm_seat) / _WHEELBASE / 2


BAJA_FRONT = QuarterCarParameters(
    sprung_mass=_corner_sprung_mass(front=True),
    unsprung_mass=9.72,  # m3
    suspension_stiffness=14420.0,  # k2
    suspension_damping=1520.73,  # c2
    tire_stiffness=39372.0,  # k6
)
"""A front corner of Table 2's Baja car; sprung mass by the lever rule (about 54.9 kg).

It equals the front static tire load of :func:`bajanb.fullcar.static_wheel_loads`
(mean of FR and FL) divided by g, minus the wheel mass m3. Table 2's tire damping
c6 = 150 N s/m is left out (the quarter car has none).
"""

BAJA_REAR = QuarterCarParameters(
    sprung_mass=_corner_sprung_mass(front=False),
    unsprung_mass=9.16,  # m5
    suspension_stiffness=23560.0,  # k4
    suspension_damping=1520.73,  # c4
    tire_stiffness=47820.0,  # k8
)
"""A rear corner of Table 2's Baja car; sprung mass by the lever rule (about 82.2 kg).

It equals the rear static tire load of :func:`bajanb.fullcar.static_wheel_loads`
(mean of RL and RR) divided by g, minus the wheel mass m5.
"""


def _check_params(params):
    if not isinstance(params, QuarterCarParameters):
        raise TypeError(f"params must be a QuarterCarParameters, got {type(params).__name__}")


def roughness_coefficient(road_class):
    """Gd(n0) in m^3 of an ISO 8608 class letter "A".."H", or of Gd(n0) given in m^3.

    Parameters
    ----------
    road_class : str or float
        Class letter (either case) or Gd(n0) in m^3.

    Returns
    -------
    float
        Gd(n0) in m^3 (n0 = 0.1 cycles/m).

    Examples
    --------
    >>> roughness_coefficient("c"), roughness_coefficient(1e-3)
    (0.000256, 0.001)
    """
    if isinstance(road_class, str):
        key = road_class.strip().upper()
        if key not in ISO_8608_CLASSES:
            raise ValueError(
                f"road_class must be one of {', '.join(ISO_8608_CLASSES)} (or Gd(n0) in m^3), "
                f"got {road_class!r}"
            )
        return ISO_8608_CLASSES[key]
    if isinstance(road_class, (bool, np.bool_)) or not isinstance(
        road_class, (int, float, np.integer, np.floating)
    ):
        raise TypeError(
            f"road_class must be a class letter or Gd(n0) in m^3, got {type(road_class).__name__}"
        )
    return _real("road_class as Gd(n0)", road_class, 0.0, 1.0, above=True, unit="m^3")


def road_velocity_psd(road_class, speed):
    """One-sided PSD of the road velocity z_r' of a w = 2 road, constant in f, (m/s)^2/Hz.

    S = (2 pi n0)^2 Gd(n0) v: the height PSD Gd(n0) n0^2 v / f^2 (ISO 8608, w = 2)
    times (2 pi f)^2.

    Parameters
    ----------
    road_class : str or float
        ISO 8608 class "A".."H", or Gd(n0) in m^3.
    speed : float
        Vehicle speed v in m/s, > 0 and at most :data:`MAX_SPEED` (1000 m/s).

    Returns
    -------
    float
        S in m^2 s^-2 Hz^-1 (= m^2/s).

    Examples
    --------
    >>> round(road_velocity_psd("A", 10.0), 12) == round((2 * np.pi * 0.1) ** 2 * 16e-6 * 10, 12)
    True
    """
    gd0 = roughness_coefficient(road_class)
    speed = _real("speed", speed, 0.0, MAX_SPEED, above=True, unit="m/s")
    return (2 * math.pi * REFERENCE_SPATIAL_FREQUENCY) ** 2 * gd0 * speed


def transmissibility(f, params=BAJA_FRONT):
    """Complex displacement transmissibility of body and wheel from the road height.

    From the equations of motion in the module docstring with z = Z e^{i w t}::

        [k_s - w^2 m_s + i w c_s,   -(k_s + i w c_s)            ] [Z_s]   [0      ]
        [-(k_s + i w c_s),   k_s + k_t - w^2 m_u + i w c_s      ] [Z_u] = [k_t Z_r]

    Parameters
    ----------
    f : array_like, shape (F,)
        Frequency in Hz, 0 <= f <= :data:`MAX_FREQUENCY`.
    params : QuarterCarParameters, optional
        The front corner of Table 2's car by default.

    Returns
    -------
    ndarray of complex, shape (F, 2)
        Column 0 body Z_s / Z_r, column 1 wheel Z_u / Z_r, in m/m. Multiply by
        -(2 pi f)^2 for acceleration per road height, in (m/s^2)/m.

    Examples
    --------
    At 0 Hz the car follows the road; far above wheel hop it is isolated:

    >>> T = transmissibility([0.0, 1000.0])
    >>> np.abs(T[0]).round(12).tolist(), bool(np.abs(T[1]).max() < 1e-3)
    ([1.0, 1.0], True)
    """
    _check_params(params)
    f = np.atleast_1d(_array("f", f, low=0.0))
    if f.ndim != 1:
        raise ValueError(f"f must be a 1-D array of frequencies >= 0 Hz, got shape {f.shape}")
    if np.any(f > MAX_FREQUENCY):
        raise ValueError(f"f must be at most MAX_FREQUENCY = {MAX_FREQUENCY:g} Hz, got {f.max()!r}")
    p = params
    omega = 2 * np.pi * f
    link = p.suspension_stiffness + 1j * omega * p.suspension_damping
    body_row = link - omega**2 * p.sprung_mass
    wheel_row = link + p.tire_stiffness - omega**2 * p.unsprung_mass
    determinant = body_row * wheel_row - link**2
    wheel = p.tire_stiffness * body_row / determinant
    body = link * wheel / body_row
    return np.stack([body, wheel], axis=1)


def state_space(params=BAJA_FRONT):
    """State-space model x' = A x + B z_r' driven by the road velocity.

    States, all stationary on a random road: x = [z_s - z_u, z_s', z_u - z_r, z_u']
    (suspension stretch in m, body velocity in m/s, tire stretch in m, wheel
    velocity in m/s). Absolute heights are not states: on a w = 2 road the road
    height itself wanders like a random walk, its differences do not.

    Parameters
    ----------
    params : QuarterCarParameters, optional

    Returns
    -------
    A : ndarray, shape (4, 4)
        System matrix in s^-1 (and s^-2, N/(m kg), per state pair).
    B : ndarray, shape (4, 1)
        Input column (dimensionless: z_r' enters the tire stretch rate).
    outputs : dict of str to ndarray, shape (1, 4)
        Output rows: ``"body_acceleration"`` (m/s^2), ``"suspension_travel"`` (m),
        ``"tire_load"`` (dynamic tire force k_t (z_r - z_u), in N).

    Examples
    --------
    The eigenvalues are the damped modes (two pairs, all in the left half-plane):

    >>> A, B, rows = state_space()
    >>> bool(np.all(np.linalg.eigvals(A).real < 0))
    True
    """
    _check_params(params)
    p = params
    ks, cs, kt = p.suspension_stiffness, p.suspension_damping, p.tire_stiffness
    ms, mu = p.sprung_mass, p.unsprung_mass
    A = np.array(
        [
            [0.0, 1.0, 0.0, -1.0],
            [-ks / ms, -cs / ms, 0.0, cs / ms],
            [0.0, 0.0, 0.0, 1.0],
            [ks / mu, cs / mu, -kt / mu, -cs / mu],
        ]
    )
    B = np.array([[0.0], [0.0], [-1.0], [0.0]])
    outputs = {
        "body_acceleration": A[1:2].copy(),
        "suspension_travel": np.array([[1.0, 0.0, 0.0, 0.0]]),
        "tire_load": np.array([[0.0, 0.0, -kt, 0.0]]),
    }
    return A, B, outputs


@dataclass(frozen=True)
class QuarterCarVariances:
    """Stationary variances of a quarter car on a w = 2 ISO 8608 road.

    Attributes
    ----------
    body_acceleration : float
        var(z_s''), (m/s^2)^2 (comfort).
    suspension_travel : float
        var(z_s - z_u), m^2 (rattle space).
    tire_load : float
        var(F_t) of the dynamic tire force, N^2 (road holding).
    """

    body_acceleration: float
    suspension_travel: float
    tire_load: float


def response_variances(params, road_class, speed):
    """Closed-form variances of body acceleration, suspension travel and tire load.

    For the band-unlimited ISO 8608 road with w = 2 (white road velocity of
    one-sided PSD S, :func:`road_velocity_psd`); formulas in the module docstring.
    They are the solution of the Lyapunov equation A P + P A^T + B B^T S / 2 = 0 of
    :func:`state_space` (S / 2 is the two-sided intensity).

    Parameters
    ----------
    params : QuarterCarParameters
    road_class : str or float
        ISO 8608 class "A".."H", or Gd(n0) in m^3.
    speed : float
        m/s.

    Returns
    -------
    QuarterCarVariances
        In (m/s^2)^2, m^2 and N^2.

    Examples
    --------
    Variances grow as v and as Gd(n0) (one class rougher: 4 times):

    >>> a = response_variances(BAJA_FRONT, "C", 10.0)
    >>> b = response_variances(BAJA_FRONT, "D", 20.0)
    >>> round(b.tire_load / a.tire_load, 12), round(b.suspension_travel / a.suspension_travel, 12)
    (8.0, 8.0)

    The body of Table 2's front corner on class C at 36 km/h, RMS in m/s^2:

    >>> round(float(np.sqrt(a.body_acceleration)), 2)
    2.4
    """
    _check_params(params)
    S = road_velocity_psd(road_class, speed)
    p = params
    ks, cs, kt = p.suspension_stiffness, p.suspension_damping, p.tire_stiffness
    ms, mu = p.sprung_mass, p.unsprung_mass
    total = ms + mu
    body = S / 4 * (kt * cs / ms**2 + ks**2 * total / (ms**2 * cs))
    travel = S / 4 * total / cs
    tire_per_inverse_damping = ks**2 * total**2 / ms + mu * (kt - ks * total / ms) ** 2
    tire = S / 4 * (kt * total**2 * cs / ms**2 + tire_per_inverse_damping / cs)
    return QuarterCarVariances(float(body), float(travel), float(tire))


def optimum_damping(params=BAJA_FRONT, criterion="comfort"):
    """Suspension damping that minimises one variance on a w = 2 road, in N s/m.

    Each variance is a / c_s + b c_s (module docstring), minimal at c_s = sqrt(a / b);
    the optimum does not depend on road class or speed.

    - ``"comfort"``: body acceleration, c_s = k_s sqrt((m_s + m_u) / k_t).
    - ``"road_holding"``: dynamic tire load,
      c_s = sqrt(m_s k_s^2 + m_s^2 m_u (k_t - k_s M / m_s)^2 / M^2) / sqrt(k_t), M = m_s + m_u.

    Suspension travel has no optimum: its variance S M / (4 c_s) only falls.

    Parameters
    ----------
    params : QuarterCarParameters, optional
        Its ``suspension_damping`` is ignored.
    criterion : {"comfort", "road_holding"}, optional

    Returns
    -------
    float
        N s/m.

    Examples
    --------
    Table 2's front corner would be most comfortable, and hold the road best, with
    less than half its 1521 N s/m:

    >>> [round(optimum_damping(BAJA_FRONT, c)) for c in ("comfort", "road_holding")]
    [584, 616]
    """
    _check_params(params)
    p = params
    ks, kt = p.suspension_stiffness, p.tire_stiffness
    ms, mu = p.sprung_mass, p.unsprung_mass
    total = ms + mu
    if criterion == "comfort":
        return ks * math.sqrt(total / kt)
    if criterion == "road_holding":
        a = ks**2 * total**2 / ms + mu * (kt - ks * total / ms) ** 2
        b = kt * total**2 / ms**2
        return math.sqrt(a / b)
    raise ValueError(f"criterion must be 'comfort' or 'road_holding', got {criterion!r}")
