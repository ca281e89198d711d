"""Discrete obstacles of a Baja track as road profiles in space, and tire enveloping.

An obstacle is a height profile h(s) in m against the distance s in m from its own
start, placed in a :class:`bajanb.course.Section` at ``position`` m from the
section's start, across both tracks (``side="both"``) or under one side
(``"right"`` or ``"left"``). :func:`bajanb.course.course_road` adds it to the
section's random ISO 8608 road.

- :class:`Bump`: a cosine (1 - cos) or half-sine bump of a height over a length.
- :class:`Pothole`: the same shapes downwards, or a box with vertical walls.
- :class:`LogObstacle`: a log of a diameter lying across the track (the top half of its circle).
- :class:`Step`: a step up (or down), a plateau, and a ramp back to the road's level,
  so that the lap still closes.
- :class:`Jump`: a straight take-off ramp up to a height, then a vertical drop.

A point-contact tire on a log or a step reads a vertical face: an infinite slope that
no tire feels, because its contact patch spans it. :func:`envelope` is the tire's
enveloping filter, applied to the obstacles (not to the random road, whose shortest
ISO 8608 wavelength, 0.35 m, is longer than the contact patch):

- ``"moving_average"`` (default): the mean height over the contact patch length l,
  w(x) = (1/l) int_{x - l/2}^{x + l/2} h(s) ds, the simplest enveloping model
  (Pacejka, Tire and Vehicle Dynamics, 3rd ed., 2012, Sec. 10.1; Zegelaar 1998);
- ``"two_point"``: the two-point follower w(x) = (h(x - l/2) + h(x + l/2)) / 2 of the
  same references, the front and rear ends of the patch;
- ``None``: the point follower (the raw profile).

The contact length of Table 2's Baja tire is about 2 sqrt(2 R delta) = 0.19 m
(R = 0.29 m for a 23-inch tire, static deflection delta = 638 N / 39372 N/m = 16 mm),
hence the default 0.2 m.

Every public function here needs only numpy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .road import MAX_SAMPLES, _array, _real

SIDES = ("both", "right", "left")
"""Where an obstacle lies: across both tracks, or under the right or left track only."""

ENVELOPING = ("moving_average", "two_point", None)
"""The tire enveloping filters of :func:`envelope`."""

CONTACT_LENGTH = 0.2
"""Default tire contact patch length for enveloping, m (Table 2's tire, module docstring)."""


MAX_LENGTH = 1e7
"""Longest obstacle dimension or position accepted, m (as a section's length)."""


def _length(owner, name, value, allow_zero=False):
    """`value` in m as a float: a real number (not a bool), 0 (if allowed) < value <= 1e7."""
    return _real(f"{owner}: {name}", value, 0.0, MAX_LENGTH, above=not allow_zero, unit="m")


def _placement(obstacle):
    """Check the fields every obstacle has: position (m) and side."""
    owner = type(obstacle).__name__
    _length(owner, "position", obstacle.position, allow_zero=True)
    if obstacle.side not in SIDES:
        raise ValueError(f"{owner}: side must be one of {SIDES}, got {obstacle.side!r}")


def _cosine(s, length):
    return (1.0 - np.cos(2.0 * np.pi * s / length)) / 2.0


@dataclass(frozen=True)
class Bump:
    """A bump: h(s) = height (1 - cos(2 pi s / length)) / 2, or height sin(pi s / length).

    Attributes
    ----------
    height : float
        Peak height in m, > 0.
    length : float
        Length along the road in m, > 0.
    position : float
        Start, in m from the section's start.
    side : {"both", "right", "left"}
        Tracks it lies under.
    shape : {"cosine", "half_sine"}
        "cosine" starts and ends with zero slope; "half_sine" with slopes
        +-pi height / length.
    """

    height: float
    length: float
    position: float = 0.0
    side: str = "both"
    shape: str = "cosine"

    def __post_init__(self):
        _length("Bump", "height", self.height)
        _length("Bump", "length", self.length)
        _placement(self)
        if self.shape not in ("cosine", "half_sine"):
            raise ValueError(f"Bump: shape must be 'cosine' or 'half_sine', got {self.shape!r}")

    @property
    def extent(self):
        """Length of road the obstacle covers, m."""
        return float(self.length)

    def profile(self, s):
        """Height in m at distances `s` (m, from the obstacle's start); zero outside."""
        s = np.asarray(s, dtype=float)
        inside = (s >= 0) & (s <= self.length)
        if self.shape == "cosine":
            shape = _cosine(s, self.length)
        else:
            shape = np.sin(np.pi * np.clip(s, 0, self.length) / self.length)
        return np.where(inside, self.height * shape, 0.0)


@dataclass(frozen=True)
class Pothole:
    """A pothole: a cosine dip of a depth over a length, or a box with vertical walls.

    Attributes
    ----------
    depth : float
        Deepest point below the road in m, > 0.
    length : float
        Length along the road in m, > 0.
    position : float
        Start, in m from the section's start.
    side : {"both", "right", "left"}
    shape : {"cosine", "box"}
    """

    depth: float
    length: float
    position: float = 0.0
    side: str = "both"
    shape: str = "cosine"

    def __post_init__(self):
        _length("Pothole", "depth", self.depth)
        _length("Pothole", "length", self.length)
        _placement(self)
        if self.shape not in ("cosine", "box"):
            raise ValueError(f"Pothole: shape must be 'cosine' or 'box', got {self.shape!r}")

    @property
    def extent(self):
        """Length of road the obstacle covers, m."""
        return float(self.length)

    def profile(self, s):
        """Height in m (negative) at distances `s` from the obstacle's start; zero outside."""
        s = np.asarray(s, dtype=float)
        if self.shape == "box":
            return np.where((s >= 0) & (s < self.length), -self.depth, 0.0)
        return np.where((s >= 0) & (s <= self.length), -self.depth * _cosine(s, self.length), 0.0)


@dataclass(frozen=True)
class LogObstacle:
    """A log of a diameter lying across the road: the top half of its circle.

    h(s) = r + sqrt(r^2 - (s - r)^2) for 0 <= s <= 2 r, r = diameter / 2: a point
    follower meets a vertical face of height r at s = 0 and leaves one at s = 2 r.

    Attributes
    ----------
    diameter : float
        m, > 0.
    position : float
        Start (the log's near face), in m from the section's start.
    side : {"both", "right", "left"}
    """

    diameter: float
    position: float = 0.0
    side: str = "both"

    def __post_init__(self):
        _length("LogObstacle", "diameter", self.diameter)
        _placement(self)

    @property
    def extent(self):
        """Length of road the obstacle covers, m (its diameter)."""
        return float(self.diameter)

    def profile(self, s):
        """Height in m at distances `s` from the log's near face; zero outside."""
        s = np.asarray(s, dtype=float)
        r = self.diameter / 2.0
        inside = (s >= 0) & (s <= self.diameter)
        return np.where(inside, r + np.sqrt(np.clip(r**2 - (s - r) ** 2, 0.0, None)), 0.0)


@dataclass(frozen=True)
class Step:
    """A step up (or down) by a height, a plateau, then a straight ramp back to the road.

    h(s) = +-height on [0, plateau), then back to zero linearly over `ramp` m, so the
    lap closes. Set `ramp` long (a gentle slope) to study the step alone.

    Attributes
    ----------
    height : float
        Step height in m, > 0.
    position : float
        Where the step is, in m from the section's start.
    side : {"both", "right", "left"}
    down : bool
        False for a step up (a ledge), True for a step down (a drop-off).
    plateau : float
        Length of the raised (or lowered) road after the step, m, > 0.
    ramp : float
        Length of the ramp back to the road's level, m, > 0.
    """

    height: float
    position: float = 0.0
    side: str = "both"
    down: bool = False
    plateau: float = 10.0
    ramp: float = 5.0

    def __post_init__(self):
        _length("Step", "height", self.height)
        _length("Step", "plateau", self.plateau)
        _length("Step", "ramp", self.ramp)
        _placement(self)
        if not isinstance(self.down, bool):
            raise TypeError(f"Step: down must be a bool, got {type(self.down).__name__}")

    @property
    def extent(self):
        """Length of road the obstacle covers, m (plateau and ramp)."""
        return float(self.plateau + self.ramp)

    def profile(self, s):
        """Height in m at distances `s` from the step; zero outside."""
        s = np.asarray(s, dtype=float)
        back = 1.0 - (s - self.plateau) / self.ramp
        shape = np.where(s < self.plateau, 1.0, np.clip(back, 0.0, 1.0))
        sign = -1.0 if self.down else 1.0
        return np.where((s >= 0) & (s <= self.extent), sign * self.height * shape, 0.0)


@dataclass(frozen=True)
class Jump:
    """A jump: a straight take-off ramp up to a height, then a vertical drop to the road.

    h(s) = height s / length on [0, length), zero after: the car leaves the lip at
    the ramp's slope and lands on the road beyond the drop.

    Attributes
    ----------
    height : float
        Height of the lip in m, > 0.
    length : float
        Length of the ramp in m, > 0 (its slope is height / length).
    position : float
        Foot of the ramp, in m from the section's start.
    side : {"both", "right", "left"}
    """

    height: float
    length: float
    position: float = 0.0
    side: str = "both"

    def __post_init__(self):
        _length("Jump", "height", self.height)
        _length("Jump", "length", self.length)
        _placement(self)

    @property
    def extent(self):
        """Length of road the obstacle covers, m (the ramp)."""
        return float(self.length)

    def profile(self, s):
        """Height in m at distances `s` from the foot of the ramp; zero outside."""
        s = np.asarray(s, dtype=float)
        return np.where((s >= 0) & (s < self.length), self.height * s / self.length, 0.0)


OBSTACLE_TYPES = (Bump, Pothole, LogObstacle, Step, Jump)
"""The obstacle classes."""


def envelope(height, dx, contact_length=CONTACT_LENGTH, method="moving_average"):
    """The tire's effective road: a profile filtered over the contact patch (module docstring).

    Parameters
    ----------
    height : ndarray, shape (X,)
        Profile sampled every `dx` m, zero (or constant) well beyond both ends.
    dx : float
        Grid step in m.
    contact_length : float, optional
        Contact patch length l in m, > 0; rounded to a whole number of steps (at least 1).
    method : {"moving_average", "two_point", None}, optional
        The filter; None returns the profile unchanged.

    Returns
    -------
    ndarray, shape (X,)
        Effective height in m.

    Examples
    --------
    The moving average turns a step into a ramp over the contact length, and keeps
    the area of a bump:

    >>> dx = 0.01
    >>> s = np.arange(-100, 200) * dx
    >>> w = envelope(np.where(s >= 0, 0.1, 0.0), dx, contact_length=0.2)
    >>> bool(np.all(np.diff(w) <= 0.1 * dx / 0.2 + 1e-15))  # slope at most h / l
    True
    >>> h = LogObstacle(0.15).profile(s)
    >>> bool(np.isclose(envelope(h, dx).sum(), h.sum()))
    True
    """
    if method not in ENVELOPING:
        raise ValueError(f"method must be one of {ENVELOPING}, got {method!r}")
    height = _array("height", height, shape=("X",))
    dx = _real("dx", dx, 0.0, above=True, unit="m")
    contact_length = _length("envelope", "contact_length", contact_length)
    if contact_length / (2 * dx) > MAX_SAMPLES:
        raise ValueError(f"contact_length / dx = {contact_length / dx:.3g} steps is too many")
    if method is None or height.size == 0:
        return height.copy()
    half = max(int(round(contact_length / (2 * dx))), 1)  # half the patch, in steps
    padded = np.pad(height, half, mode="edge")
    if method == "two_point":
        return (padded[: -2 * half] + padded[2 * half :]) / 2.0
    # trapezoidal mean over [x - l/2, x + l/2]: the ends weigh half
    window = np.ones(2 * half + 1)
    window[[0, -1]] = 0.5
    return np.convolve(padded, window / (2 * half), mode="valid")


def check_obstacles(obstacles, section_length, owner="section"):
    """Check a section's obstacles: known types, inside the section, not overlapping.

    Two obstacles overlap if their spans [position, position + extent] meet and
    they share a track. Returns the obstacles as a tuple.

    Parameters
    ----------
    obstacles : sequence of Bump, Pothole, LogObstacle, Step or Jump
    section_length : float
        m.
    owner : str, optional
        Name used in the error messages.

    Returns
    -------
    tuple
    """
    if not isinstance(obstacles, (tuple, list)):
        raise TypeError(
            f"{owner}: obstacles must be a tuple of obstacles, got {type(obstacles).__name__}"
        )
    obstacles = tuple(obstacles)
    section_length = _real("section_length", section_length, 0.0, unit="m")
    for i, obstacle in enumerate(obstacles):
        if not isinstance(obstacle, OBSTACLE_TYPES):
            names = ", ".join(t.__name__ for t in OBSTACLE_TYPES)
            raise TypeError(
                f"{owner}: obstacles[{i}] must be one of {names}, got {type(obstacle).__name__}"
            )
        end = obstacle.position + obstacle.extent
        if end > section_length:
            raise ValueError(
                f"{owner}: obstacles[{i}] ({type(obstacle).__name__} at {obstacle.position} m, "
                f"{obstacle.extent:.4g} m long) ends at {end:.4g} m, outside the section "
                f"(length {section_length} m)"
            )
    order = sorted(range(len(obstacles)), key=lambda i: obstacles[i].position)
    for a, i in enumerate(order):
        for j in order[a + 1 :]:
            first, second = obstacles[i], obstacles[j]
            if second.position > first.position + first.extent:
                break
            shared = "both" in (first.side, second.side) or first.side == second.side
            if shared:
                raise ValueError(
                    f"{owner}: obstacles[{i}] and obstacles[{j}] overlap "
                    f"({first.position}-{first.position + first.extent:.4g} m and "
                    f"{second.position}-{second.position + second.extent:.4g} m on one track)"
                )
    return obstacles


def obstacle_heights(
    obstacles, dx, offset=0.0, contact_length=CONTACT_LENGTH, enveloping="moving_average"
):
    """Sample a section's obstacles, enveloped, on the grid x_i = i dx of a lap.

    Parameters
    ----------
    obstacles : tuple of obstacles
    dx : float
        Grid step in m.
    offset : float, optional
        Distance of the section's start along the lap, m.
    contact_length : float, optional
        Tire contact patch length in m, for the enveloping.
    enveloping : {"moving_average", "two_point", None}, optional
        See :func:`envelope`.

    Returns
    -------
    start : int
        Grid index i of the first sample (may be negative or past the lap: wrap it).
    height : ndarray, shape (2, X)
        Right and left track heights the obstacles add at x_start ... , m.
    slope : ndarray, shape (2, X)
        Their derivative along the road (central differences), m/m.

    Examples
    --------
    A 10 cm cosine bump without enveloping is sampled exactly, its peak mid-length:

    >>> start, h, slope = obstacle_heights((Bump(0.1, 1.0, position=2.0),), 0.01,
    ...                                    enveloping=None)
    >>> float(h[0].max()), round(float((start + np.argmax(h[0])) * 0.01), 6)
    (0.1, 2.5)
    """
    if not isinstance(obstacles, (tuple, list)) or not all(
        isinstance(o, OBSTACLE_TYPES) for o in obstacles
    ):
        raise TypeError(f"obstacles must be a tuple of obstacles, got {obstacles!r:.60}")
    dx = _real("dx", dx, 0.0, above=True, unit="m")
    offset = _real("offset", offset, -MAX_LENGTH, MAX_LENGTH, unit="m")
    contact_length = _length("obstacle_heights", "contact_length", contact_length)
    if not obstacles:
        return 0, np.zeros((2, 0)), np.zeros((2, 0))
    margin = contact_length + 2 * dx
    first = offset + min(o.position for o in obstacles) - margin
    last = offset + max(o.position + o.extent for o in obstacles) + margin
    if (last - first) / dx > MAX_SAMPLES:
        raise ValueError(
            f"the obstacles span {(last - first) / dx:.3g} samples of dx = {dx!r} m: "
            f"at most {MAX_SAMPLES:.0e} (a larger dx)"
        )
    start, stop = math.floor(first / dx), math.ceil(last / dx) + 1
    s = np.arange(start, stop) * dx - offset
    raw = np.zeros((2, s.size))
    for obstacle in obstacles:
        h = obstacle.profile(s - obstacle.position)
        if obstacle.side in ("both", "right"):
            raw[0] += h
        if obstacle.side in ("both", "left"):
            raw[1] += h
    height = np.vstack([envelope(track, dx, contact_length, enveloping) for track in raw])
    slope = np.gradient(height, dx, axis=1)
    return start, height, slope
