"""Long runs at bounded memory: the 4-hour endurance race, streamed chunk by chunk.

Each chunk carries over the Newmark state (the modal state of the exact recurrence),
the ISO 2631 weighting filter's state and the running-r.m.s. window, so cutting the run
into chunks does not change the answer: every step's numbers are bit for bit the same,
so MTVV is exactly the same and sums (r.m.s., VDV) differ only by the order of addition.
Only sums, maxima and the last second of the weighted signal are kept.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass

import numpy as np
import scipy.signal

from .comfort import (
    comfort_reaction,
    equivalent_rms,
    health_guidance,
    weight_chunk,
    weighting_filter,
    weighting_state,
)
from .course import Course, Section, course_road, course_wheel_inputs, section_at
from .fullcar import BAJA, FullCarParameters, _links, matrices, road_forces, tire_forces
from .integration import modal_recurrence
from .road import ISO_BAND, _real, roughness_coefficient

STATIONARY_LAP_MAX = 20_000.0
"""Longest lap (m) synthesised for a single road class; longer runs repeat it."""

MIN_CHUNK_STEPS = 4096
"""Shorter chunks are merged up to this many steps: the answer does not depend on the
chunking, and a chunk's fixed cost then stays small against its arithmetic."""

MAX_STEPS = 1_000_000_000
"""Most time steps of one :func:`ride_statistics` run (11.6 days at dt = 1 ms)."""


@dataclass(frozen=True)
class RideStatistics:
    """Statistics of a long ride (all after the weighting filter's 8-sample lag).

    Attributes
    ----------
    duration : float
        s.
    rms_acceleration : ndarray, shape (8,)
        Unweighted r.m.s. of the 8 DoF, m/s^2 (rad/s^2).
    seat_weighted_rms, seat_vdv, seat_mtvv, seat_crest_factor : float
        ISO 2631-1 Wk: a_w (m/s^2), VDV (m/s^1.75), MTVV over 1 s (m/s^2), peak / r.m.s.
    max_suspension_travel : ndarray, shape (4,)
        Largest |suspension deflection| per corner FR, FL, RL, RR, m.
    contact_loss_fraction : ndarray, shape (4,)
        Share of time each linear tire would have to pull (total force below zero).
    comfort_reaction : tuple of str
        ISO 2631-1 Annex C for `seat_weighted_rms`.
    equivalent_8h_rms : float
        a_w carried to 8 h by Annex B Eq. B.1, m/s^2.
    health_guidance_rms, health_guidance_vdv : str
        Annex B caution zone by r.m.s. (for the duration) and by VDV.
    section_dose : dict of str to float
        Share of the seat's fourth-power dose (VDV^4) collected in each course section.
    """

    duration: float
    rms_acceleration: np.ndarray
    seat_weighted_rms: float
    seat_vdv: float
    seat_mtvv: float
    seat_crest_factor: float
    max_suspension_travel: np.ndarray
    contact_loss_fraction: np.ndarray
    comfort_reaction: tuple
    equivalent_8h_rms: float
    health_guidance_rms: str
    health_guidance_vdv: str
    section_dose: dict


class _Progress:
    """A progress bar: an ipywidgets bar in a notebook, a text line on a terminal."""

    def __init__(self, total, enabled):
        self.total, self.enabled, self.start = total, enabled, time.perf_counter()
        self.widget = None
        if not enabled:
            return
        try:
            from IPython import get_ipython

            if get_ipython() is not None and "IPKernelApp" in get_ipython().config:
                import ipywidgets
                from IPython.display import display

                self.widget = ipywidgets.FloatProgress(min=0, max=total, description="ride")
                self.label = ipywidgets.Label()
                display(ipywidgets.HBox([self.widget, self.label]))
        except ImportError:
            self.widget = None

    def update(self, done):
        if not self.enabled:
            return
        elapsed = time.perf_counter() - self.start
        remaining = elapsed * (self.total - done) / max(done, 1e-12)
        text = (
            f"{done:,.0f} / {self.total:,.0f} s simulated, elapsed {elapsed:.1f} s, "
            f"about {remaining:.1f} s left"
        )
        if self.widget is not None:
            self.widget.value = done
            self.label.value = text
        else:
            bar = "#" * int(30 * done / self.total)
            sys.stderr.write(f"\r[{bar:<30}] {text}")
            if done >= self.total:
                sys.stderr.write("\n")
            sys.stderr.flush()


class _RunningWindow:
    """Maximum running mean square over N samples, independent of how the input is chunked.

    Window sums are built from prefix sums restarted at every multiple of N in the
    whole signal, so each window's value comes from the same additions whatever the
    chunk boundaries.
    """

    def __init__(self, samples):
        self.n = samples
        self.block = np.empty(0)  # the current, incomplete aligned block
        self.previous = None  # prefix sums of the last complete block
        self.maximum = 0.0

    def _windows(self, previous, current):
        # windows starting in `previous` block at i = 1..n-1 end inside `current`
        total = previous[-1]
        i = np.arange(1, min(self.n, current.size + 1))
        sums = (total - previous[i - 1]) + current[i - 1]
        return sums.max() if sums.size else 0.0

    def add(self, squares):
        data = np.concatenate([self.block, squares])
        full = data.size // self.n
        for b in range(full):
            prefix = np.cumsum(data[b * self.n : (b + 1) * self.n])
            self.maximum = max(self.maximum, prefix[-1])  # the window that is the block
            if self.previous is not None:
                self.maximum = max(self.maximum, self._windows(self.previous, prefix))
            self.previous = prefix
        self.block = data[full * self.n :]

    def finish(self):
        if self.previous is not None and self.block.size:
            self.maximum = max(self.maximum, self._windows(self.previous, np.cumsum(self.block)))
        return math.sqrt(self.maximum / self.n)


class _ModalStream:
    """Newmark's exact recurrence, as in the fast path of :func:`bajanb.integration.newmark`,
    run chunk by chunk with its modal state carried over.

    Everything between the modal filters and the outputs is written as elementwise sums (no
    matrix products), so each step's numbers come out bit for bit the same however the run
    is cut into chunks. The car starts at rest at t = 0; loads act on the `loaded` DoF only.
    """

    def __init__(self, M, C, K, dt, loaded):
        modes = modal_recurrence(M, C, K, dt)
        if modes is None:
            raise ValueError(
                "the Newmark step matrix is nearly defective; use bajanb.integration.newmark"
            )
        self.lam, self.back = modes.eigenvalues, modes.back
        self.now, self.next = modes.now[:, loaded], modes.next[:, loaded]
        self.loaded = loaded
        self.n = M.shape[0]
        self.M_inv, self.C, self.K = np.linalg.inv(M), C, K
        self.y = np.zeros(self.lam.size, dtype=complex)
        self.last_load = None

    def run(self, F):
        """States (u, v, a) at the steps whose loads F (rows, shape (b, n)) are given."""
        loads = F[:, self.loaded].T
        if self.last_load is None:  # step 0: at rest
            previous = np.concatenate([loads[:, :1], loads[:, :-1]], axis=1)
        else:
            previous = np.concatenate([self.last_load[:, None], loads[:, :-1]], axis=1)
        y = np.empty((self.lam.size, loads.shape[1]), dtype=complex)
        for i, root in enumerate(self.lam):
            drive = np.zeros(loads.shape[1], dtype=complex)
            for c in range(loads.shape[0]):
                drive += self.now[i, c] * previous[c] + self.next[i, c] * loads[c]
            if self.last_load is None:
                drive[0] = 0.0  # y[0] = 0: the state at t = 0
            y[i], _ = scipy.signal.lfilter([1.0], [1.0, -root], drive, zi=[root * self.y[i]])
        self.y, self.last_load = y[:, -1], loads[:, -1]
        state = np.zeros((2 * self.n, loads.shape[1]))
        for k in range(2 * self.n):
            for i in range(self.lam.size):
                state[k] += (self.back[k, i] * y[i]).real
        u, v = state[: self.n], state[self.n :]
        a = np.zeros_like(u)
        for k in range(self.n):
            force = F[:, k].copy()
            for m in range(self.n):
                force -= self.C[k, m] * v[m] + self.K[k, m] * u[m]
            for r in range(self.n):
                a[r] += self.M_inv[r, k] * force
        return u.T, v.T, a.T


def _as_course(course_or_road_class, speed, duration):
    if isinstance(course_or_road_class, Course):
        if speed is not None:
            raise ValueError("speed is set by the course's sections; leave speed=None")
        return course_or_road_class
    if speed is None:
        raise ValueError("speed (m/s) is needed for a single road class")
    speed = _real("speed", speed, 0.0, 1e3, above=True, unit="m/s")
    try:
        roughness_coefficient(course_or_road_class)
    except (TypeError, ValueError) as error:
        raise type(error)(f"course_or_road_class: {error}") from None
    length = min(speed * duration, STATIONARY_LAP_MAX)
    if length * ISO_BAND[1] < 1:
        raise ValueError(
            f"speed x duration = {length:.3g} m is too short a drive: the road band needs "
            f"at least 1/n_high = {1 / ISO_BAND[1]:.3g} m"
        )
    return Course((Section("road", course_or_road_class, length, float(speed)),), transition=0.0)


def ride_statistics(
    course_or_road_class,
    speed=None,
    duration=4 * 3600.0,
    dt=1e-3,
    params=BAJA,
    seed=0,
    chunk=60.0,
    progress=False,
):
    """Ride statistics of a long run, simulated in chunks at bounded memory.

    Parameters
    ----------
    course_or_road_class : Course, str or float
        A lap course, or one ISO 8608 class (or Gd(n0) in m^3) driven at `speed`.
    speed : float or None
        m/s, only with a road class.
    duration : float, optional
        s (4 h by default, the endurance race).
    dt : float, optional
        Time step in s.
    params : FullCarParameters, optional
    seed : int, optional
        Road seed.
    chunk : float, optional
        Chunk length in s, a whole number of steps (chunks under 4096 steps are merged up to
        that: the answer does not depend on the chunking).
    progress : bool, optional
        Show a progress bar (ipywidgets in a notebook, text on a terminal).

    Returns
    -------
    RideStatistics

    Examples
    --------
    Two minutes on class C at 36 km/h, in 7 s chunks, against the frequency domain:

    >>> from bajanb.spectral import acceleration_rms
    >>> stats = ride_statistics("C", speed=10.0, duration=120.0, chunk=7.0)
    >>> expected = acceleration_rms("C", 10.0, curve="Wk")[0]
    >>> bool(abs(stats.seat_weighted_rms / expected - 1) < 0.05), stats.comfort_reaction
    (True, ('fairly uncomfortable',))
    """
    if not isinstance(params, FullCarParameters):
        raise TypeError(f"params must be a FullCarParameters, got {type(params).__name__}")
    duration = _real("duration", duration, 0.0, above=True, unit="s")
    dt = _real("dt", dt, 0.0, above=True, unit="s")
    chunk = _real("chunk", chunk, 0.0, above=True, unit="s")
    if duration / dt > MAX_STEPS:
        raise ValueError(
            f"duration/dt = {duration / dt:.3g} steps is too many: at most {MAX_STEPS:.0e}"
        )
    steps = round(duration / dt)
    if abs(steps * dt - duration) > 1e-9 * duration:
        raise ValueError(
            f"duration must be a whole number of steps dt: duration/dt = {duration / dt!r}"
        )
    if steps * dt < 1.0 + 16 * dt:
        raise ValueError(
            f"duration must cover the 1 s MTVV window and the weighting's lag, "
            f"at least {1.0 + 16 * dt:.6g} s; got {duration!r} s"
        )
    if chunk / dt > MAX_STEPS:
        raise ValueError(f"chunk/dt = {chunk / dt:.3g} steps is too many: at most {MAX_STEPS:.0e}")
    chunk_steps = round(chunk / dt)
    if chunk_steps < 1 or abs(chunk_steps * dt - chunk) > 1e-9 * chunk:
        raise ValueError(f"chunk must be a whole multiple of dt: chunk/dt = {chunk / dt!r}")
    chunk_steps = max(chunk_steps, MIN_CHUNK_STEPS)  # same answer, less overhead
    course = _as_course(course_or_road_class, speed, duration)
    fs = 1.0 / dt
    if 2.83 * course.top_speed >= fs / 2:
        raise ValueError(f"dt is too coarse: use dt < {1 / (2 * 2.83 * course.top_speed):.4g} s")
    road = course_road(course, seed)
    M, C, K = matrices(params)
    suspension_rows = _links(params)[0][1:]
    design = weighting_filter(fs, "Wk")
    filter_state = weighting_state(design)
    window = _RunningWindow(round(fs))
    lag = filter_state.history.size // 2  # the weighting's delay, in samples
    squares = np.zeros(8)
    weighted_square = weighted_fourth = peak = 0.0
    weighted_count = 0
    travel = np.zeros(4)
    pulling = np.zeros(4)
    section_fourth = np.zeros(len(course.sections))
    stream = _ModalStream(M, C, K, dt, np.arange(4, 8))
    bar = _Progress(steps * dt, progress)
    previous_x = np.empty(0)
    for first in range(0, steps, chunk_steps):
        last = min(first + chunk_steps, steps)  # steps first .. last-1
        t = np.arange(first, last) * dt
        z, z_rate, x = course_wheel_inputs(road, t, params.wheelbase)
        u, v, a = stream.run(road_forces(params, z, z_rate))
        squares += np.sum(a**2, axis=0)
        travel = np.maximum(travel, np.abs(u @ suspension_rows.T).max(axis=0))
        pulling += np.sum(tire_forces(params, u, v, z, z_rate) < 0, axis=0)
        weighted, filter_state = weight_chunk(a[:, 0], design, filter_state)
        # the weighting lags by `lag` samples: drop its start-up, attribute doses by x
        positions = np.concatenate([previous_x, x])
        if first == 0:
            weighted = weighted[lag:]
        weighted_positions = positions[: weighted.size]
        previous_x = positions[weighted.size :]
        weighted_square += float(np.sum(weighted**2))
        fourth = weighted**4
        weighted_fourth += float(np.sum(fourth))
        section_fourth += np.bincount(
            section_at(course, weighted_positions), weights=fourth, minlength=section_fourth.size
        )
        peak = max(peak, float(np.abs(weighted).max(initial=0.0)))
        weighted_count += weighted.size
        window.add(weighted**2)
        bar.update(last * dt)
    seat_rms = math.sqrt(weighted_square / weighted_count)
    seat_vdv = (weighted_fourth * dt) ** 0.25
    total = steps * dt
    names = [s.name for s in course.sections]
    dose = {}
    for name, value in zip(names, section_fourth / max(weighted_fourth, 1e-300), strict=True):
        dose[name] = dose.get(name, 0.0) + float(value)
    return RideStatistics(
        duration=total,
        rms_acceleration=np.sqrt(squares / steps),
        seat_weighted_rms=seat_rms,
        seat_vdv=seat_vdv,
        seat_mtvv=window.finish(),
        seat_crest_factor=peak / seat_rms,
        max_suspension_travel=travel,
        contact_loss_fraction=pulling / steps,
        comfort_reaction=comfort_reaction(seat_rms),
        equivalent_8h_rms=equivalent_rms(seat_rms, total),
        health_guidance_rms=health_guidance(a_w=seat_rms, duration=total),
        health_guidance_vdv=health_guidance(vdv_value=seat_vdv),
        section_dose=dose,
    )
