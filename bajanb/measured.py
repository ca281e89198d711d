"""Your car, your track: from a logged run to the road class, the car's parameters and a setup.

The inverse problems of ride dynamics, on the frequency-domain model of
:mod:`bajanb.spectral` (stationary random vibration of the linear 8-DoF car of
Section 2.2 on an ISO 8608 road):

* :func:`read_log` reads a logger's CSV into a :class:`Log` (time in s, named channels);
* :func:`ride_report` evaluates a measured seat signal per ISO 2631-1 (clause 6, Annexes B, C);
* :func:`classify_profile` fits Gd(n0) and the waviness w to a measured road profile
  (ISO 8608, 5.3 and Table 1) and gives the class;
* :func:`estimate_roughness` finds Gd(n0) from a measured acceleration and the car model;
* :func:`identify_suspension` finds the suspension stiffness and damping scales (and
  optionally the tire stiffness) from measured accelerations on a known road;
* :func:`optimise_setup` chooses the four suspension scales for comfort under travel,
  sag and road-holding limits, with the Pareto front of comfort against road holding,
  and confirms the chosen point by a time-domain run (:func:`bajanb.simulation.simulate`).

Measured spectra are Welch estimates averaged in logarithmic frequency bins; the fits are
least squares on the logarithm of the bin means, with each bin weighted by the square root
of its number of Welch frequencies (the log of a mean of many estimates is nearly
unbiased and its scatter falls as one over that root). Confidence intervals come from
the Jacobian at the optimum, with the residual variance estimated from the fit.

:func:`synthetic_profile`, :func:`synthetic_log` and :func:`write_log` make test data
with a known answer: a spatial profile with any waviness w (``bajanb.road`` has w = 2
only) and the steady-state response of a car on an ISO road, both by one inverse FFT.

Public functions import only numpy and scipy.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import os
import warnings
from dataclasses import dataclass, field

import numpy as np
import scipy.optimize
import scipy.signal

from .comfort import (
    comfort_reaction,
    crest_factor,
    exposure_vdv,
    health_guidance,
    mtvv,
    rms,
    vdv,
    weight,
    weighting_response,
)
from .design import scale_suspension
from .fullcar import (
    BAJA,
    GRAVITY,
    FullCarParameters,
    matrices,
    static_wheel_loads,
    suspension_rows,
    tire_damping,
    tire_stiffness,
)
from .road import (
    CLASS_BOUNDS,
    ISO_BAND,
    MAX_SAMPLES,
    REFERENCE_SPATIAL_FREQUENCY,
    _array,
    _real,
    _seed,
    road_lines,
    roughness_coefficient,
)
from .simulation import dof_index, simulate
from .spectral import receptance, wheel_input_spectrum
from .wheelhop import ConvergenceError


class _NoFit(ConvergenceError, ValueError):
    """The fit cannot match the inputs (no car in the search range, or too few channels):
    a ConvergenceError, and a ValueError on the arguments it names."""


SCALE_NAMES = ("front_stiffness", "rear_stiffness", "front_damping", "rear_damping")
"""Keys of the suspension scales (factors on k2, k3 / k4, k5 / c2, c3 / c4, c5 of Table 2)."""

TIRE_NAMES = ("front_tire_stiffness", "rear_tire_stiffness")
"""Keys of the optional tire stiffness scales (factors on k6, k7 / k8, k9)."""

UNITS = {
    "m/s^2": 1.0,
    "m/s2": 1.0,
    "g": GRAVITY,
    "m": 1.0,
    "cm": 1e-2,
    "mm": 1e-3,
    "m/s": 1.0,
    "km/h": 1.0 / 3.6,
    "s": 1.0,
    "ms": 1e-3,
}
"""Units :func:`read_log` converts to SI, with their factors."""

LOG_CHANNELS = {
    "seat_az": "seat",
    "body_az": "body",
    "fr_az": "front_right",
    "fl_az": "front_left",
    "rl_az": "rear_left",
    "rr_az": "rear_right",
}
"""Channels of :func:`synthetic_log` (vertical accelerations, m/s^2) and their DoF."""

EXAMPLE_ROAD = "D"
"""Road class of the example log."""

EXAMPLE_SPEED = 10.0
"""Speed of the example log in m/s."""

_EXAMPLE_SCALES = dict(front_stiffness=1.3, rear_stiffness=0.8, front_damping=0.7, rear_damping=1.2)
# The hidden car of the example log; notebook 13 identifies it, then looks.

MIN_ROUGHNESS = 1e-12
"""Smallest Gd(n0) in m^3 :func:`identify_suspension` fits on (a millionth of class A's)."""

MAX_NAN_RUN = 10
"""Longest run of missing samples :func:`read_log` interpolates."""

UNEVEN_TOLERANCE = 0.01
"""Largest relative deviation of a time step from the mean step that :func:`read_log` resamples."""


# --------------------------------------------------------------------------- reading a log


@dataclass(frozen=True)
class Log:
    """A logged run, evenly sampled.

    Attributes
    ----------
    t : ndarray, shape (T,)
        Time in s, ``t[j] = t[0] + j / fs``.
    fs : float
        Sampling rate in Hz.
    channels : dict of str to ndarray, shape (T,)
        The logged signals in SI units (m/s^2 for accelerations).
    source : str, optional
        Where it came from (the file name).
    """

    t: np.ndarray
    fs: float
    channels: dict
    source: str = ""

    def __post_init__(self):
        t = _array("t", self.t, shape=("T",))
        if t.size < 2:
            raise ValueError(f"t must be 1-D with at least 2 samples, got shape {t.shape}")
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "fs", _positive("fs", self.fs, unit="Hz"))
        if not isinstance(self.channels, dict):
            raise TypeError(f"channels must be a dict, got {type(self.channels).__name__}")
        channels = {}
        for name, values in self.channels.items():
            values = _array(f"channels[{name!r}]", values)
            if values.shape != t.shape:
                raise ValueError(
                    f"channels[{name!r}] must have the shape of t {t.shape}, got {values.shape}"
                )
            channels[name] = values
        object.__setattr__(self, "channels", channels)
        if not isinstance(self.source, str):
            raise TypeError(f"source must be a str, got {type(self.source).__name__}")

    @property
    def duration(self):
        """Length of the record, T / fs, in s."""
        return self.t.size / self.fs

    def channel(self, name):
        """One channel by name; the error lists the channels there are."""
        if name not in self.channels:
            raise KeyError(f"no channel {name!r} in the log; it has {', '.join(self.channels)}")
        return self.channels[name]


def _unit_factor(name, unit):
    if isinstance(unit, (int, float)) and not isinstance(unit, bool):
        if not (math.isfinite(unit) and unit != 0):
            raise ValueError(f"units[{name!r}] must be a finite, non-zero factor, got {unit!r}")
        return float(unit)
    if isinstance(unit, str) and unit.strip() in UNITS:
        return UNITS[unit.strip()]
    raise ValueError(f"units[{name!r}] must be one of {', '.join(UNITS)} or a factor, got {unit!r}")


def _nan_runs(values):
    """(start, stop) index pairs of the runs of NaN in a 1-D array."""
    missing = np.concatenate([[False], np.isnan(values), [False]])
    edges = np.flatnonzero(np.diff(missing.astype(int)))
    return list(zip(edges[::2], edges[1::2], strict=True))


def read_log(path, time="t", channels=None, units=None):
    """Read a logger's CSV (a header, one time column in s, named channels) into a Log.

    Empty fields and ``nan`` are missing samples: a run of at most 10 is interpolated
    linearly in time (with a warning that says how many), a longer one is an error.
    Time steps within 1 % of the mean step are resampled to the mean rate (linear
    interpolation); a larger spread is an error.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file, comma separated, first line the header.
    time : str, optional
        Name of the time column (s, or as `units` says).
    channels : sequence of str or None, optional
        Columns to keep; all but the time column by default.
    units : dict of str to str or float, optional
        Unit of a column (``"g"``, ``"mm"``, ``"km/h"``, ``"ms"``, ... see :data:`UNITS`) or
        the factor that takes it to SI; SI is assumed for the others.

    Returns
    -------
    Log

    Raises
    ------
    ValueError
        Naming the file, line and column: a missing column, text in a number field,
        time that does not increase, uneven sampling, fewer than 2 s of data, a run of
        more than 10 missing samples.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> rows = ["t,seat_az"] + [f"{j / 100},{np.sin(j / 10):.6f}" for j in range(300)]
    >>> _ = (folder / "run.csv").write_text("\\n".join(rows))
    >>> log = read_log(folder / "run.csv")
    >>> log.fs, log.duration, list(log.channels)
    (100.0, 3.0, ['seat_az'])
    >>> _ = (folder / "bad.csv").write_text("t,seat_az\\n0,1\\n0.01,one\\n")
    >>> read_log(folder / "bad.csv")
    Traceback (most recent call last):
    ...
    ValueError: bad.csv, line 3, column 2 ('seat_az'): 'one' is not a number
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a str or path, got {type(path).__name__}")
    if not isinstance(time, str):
        raise TypeError(f"time must be a column name (str), got {type(time).__name__}")
    label = os.path.basename(os.fspath(path))
    units = {} if units is None else dict(units)
    with open(path, newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader, None)
        if header is None:
            raise ValueError(f"{label}, line 1: the file is empty (a header is needed)")
        header = [name.strip() for name in header]
        wanted = [n for n in header if n != time] if channels is None else list(channels)
        for name in [time, *wanted]:
            if name not in header:
                raise ValueError(
                    f"{label}, line 1: no column {name!r}; the header has {', '.join(header)}"
                )
        for name in units:
            if name not in [time, *wanted]:
                raise ValueError(f"units[{name!r}]: no such column among {time}, {wanted}")
        columns = [header.index(name) for name in [time, *wanted]]
        rows, lines = [], []
        for row in reader:
            if not any(cell.strip() for cell in row):
                continue
            line = reader.line_num
            if len(row) != len(header):
                raise ValueError(
                    f"{label}, line {line}: {len(row)} fields, the header has {len(header)}"
                )
            values = []
            for column in columns:
                text = row[column].strip()
                if text == "" or text.lower() == "nan":
                    values.append(math.nan)
                    continue
                try:
                    values.append(float(text))
                except ValueError:
                    raise ValueError(
                        f"{label}, line {line}, column {column + 1} ({header[column]!r}): "
                        f"{text!r} is not a number"
                    ) from None
            rows.append(values)
            lines.append(line)
    data = np.array(rows, dtype=float).reshape(-1, len(columns))
    lines = np.array(lines, dtype=int)
    factors = [_unit_factor(n, units[n]) if n in units else 1.0 for n in [time, *wanted]]
    data = data * np.array(factors)
    t = data[:, 0]
    time_column = columns[0] + 1
    if t.size and np.isnan(t).any():
        line = lines[np.flatnonzero(np.isnan(t))[0]]
        raise ValueError(f"{label}, line {line}, column {time_column} ({time!r}): time is missing")
    steps = np.diff(t)
    if np.any(steps <= 0):
        j = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise ValueError(
            f"{label}, line {lines[j]}, column {time_column} ({time!r}): time {t[j]:g} s "
            f"does not increase (the line before has {t[j - 1]:g} s)"
        )
    duration = t[-1] - t[0] if t.size > 1 else 0.0
    if t.size < 2 or duration < 2.0:
        raise ValueError(
            f"{label}: {duration:g} s of data in {t.size} line(s); at least 2 s are needed"
        )
    mean_step = duration / (t.size - 1)
    deviation = np.abs(steps / mean_step - 1)
    if deviation.max() > UNEVEN_TOLERANCE:
        j = int(np.argmax(deviation)) + 1
        raise ValueError(
            f"{label}, line {lines[j]}, column {time_column} ({time!r}): the time step "
            f"{steps[j - 1]:.6g} s is {100 * deviation[j - 1]:.3g} % off the mean step "
            f"{mean_step:.6g} s (at most 1 % is resampled)"
        )
    out = {}
    for k, name in enumerate(wanted, start=1):
        values = data[:, k]
        runs = _nan_runs(values)
        if runs:
            start, stop = max(runs, key=lambda r: r[1] - r[0])
            if stop - start > MAX_NAN_RUN:
                raise ValueError(
                    f"{label}, lines {lines[start]} to {lines[stop - 1]}, column "
                    f"{columns[k] + 1} ({name!r}): {stop - start} missing values in a row "
                    f"(at most {MAX_NAN_RUN} are interpolated)"
                )
            good = ~np.isnan(values)
            if not good.any():
                raise ValueError(f"{label}, column {columns[k] + 1} ({name!r}): no values")
            count = int((~good).sum())
            values = np.interp(t, t[good], values[good])
            warnings.warn(
                f"{label}, column {columns[k] + 1} ({name!r}): interpolated {count} missing "
                f"value(s)",
                stacklevel=2,
            )
        out[name] = values
    fs = 1.0 / mean_step
    even = t[0] + np.arange(t.size) * mean_step
    if deviation.max() > 1e-9:
        out = {name: np.interp(even, t, values) for name, values in out.items()}
    return Log(even, float(fs), out, os.fspath(path))


def write_log(log, path, digits=6):
    """Write a Log as CSV (header ``t`` and the channel names, SI units), the inverse of read_log.

    Parameters
    ----------
    log : Log
    path : str or os.PathLike
    digits : int, optional
        Significant digits per value.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    if not isinstance(log, Log):
        raise TypeError(f"log must be a Log, got {type(log).__name__}")
    _path("path", path)
    digits = _whole("digits", digits, 1, 17)
    names = list(log.channels)
    table = np.column_stack([log.t] + [log.channels[n] for n in names])
    fmt = ["%.6f"] + [f"%.{digits}g"] * len(names)
    np.savetxt(path, table, fmt=fmt, delimiter=",", header=",".join(["t", *names]), comments="")


# --------------------------------------------------------------------------- ride report


@dataclass(frozen=True)
class RideReport:
    """ISO 2631-1 evaluation of a measured seat acceleration.

    Attributes
    ----------
    a_w : float
        Wk-weighted r.m.s. (6.1), m/s^2.
    vdv : float
        Vibration dose value of the record (6.3.2), m/s^1.75.
    mtvv : float
        Maximum transient vibration value, 1 s running r.m.s. (6.3.1), m/s^2.
    crest_factor : float
        Peak over r.m.s. of the weighted signal (6.2.1), dimensionless.
    comfort : tuple of str
        Annex C.2.3 reactions that contain a_w.
    exposure_hours : float
        The exposure the health verdicts are for, h.
    exposure_vdv : float
        VDV carried to that exposure, VDV (T/t)^(1/4), m/s^1.75.
    health_rms : str
        Annex B.3.1 by r.m.s. (Eq. B.1 time dependence).
    health_vdv : str
        Annex B.3.1 by VDV.
    duration : float
        Length of the record, s.
    """

    a_w: float
    vdv: float
    mtvv: float
    crest_factor: float
    comfort: tuple
    exposure_hours: float
    exposure_vdv: float
    health_rms: str
    health_vdv: str
    duration: float

    def table(self):
        """The report as a small fixed-width text table."""
        rows = [
            ("record", f"{self.duration:.1f} s"),
            ("a_w (Wk, 6.1)", f"{self.a_w:.3g} m/s^2"),
            ("VDV (6.3.2)", f"{self.vdv:.3g} m/s^1.75"),
            ("MTVV (6.3.1)", f"{self.mtvv:.3g} m/s^2"),
            ("crest factor (6.2.1)", f"{self.crest_factor:.3g}"),
            ("comfort (Annex C)", " / ".join(self.comfort)),
            (f"VDV over {self.exposure_hours:g} h", f"{self.exposure_vdv:.3g} m/s^1.75"),
            (f"health by r.m.s., {self.exposure_hours:g} h (B)", self.health_rms),
            (f"health by VDV, {self.exposure_hours:g} h (B)", self.health_vdv),
        ]
        width = max(len(name) for name, _ in rows)
        return "\n".join(f"{name:<{width}}  {value}" for name, value in rows)

    def __str__(self):
        return self.table()


def ride_report(log, seat="seat_az", exposure_hours=8.0):
    """ISO 2631-1 evaluation of a logged seat acceleration for a stated exposure.

    The channel's mean (gravity, if the sensor logs it) is removed, the signal is
    Wk-weighted (:func:`bajanb.comfort.weight`) and evaluated by clause 6; the
    health verdicts carry the record to `exposure_hours` by Annex B (Eq. B.1 for
    r.m.s., the fourth-power rule for VDV).

    Parameters
    ----------
    log : Log
    seat : str, optional
        Channel of the seat's vertical acceleration, m/s^2.
    exposure_hours : float, optional
        Daily exposure, h.

    Returns
    -------
    RideReport
        ``print(report)`` shows it as a table.

    Examples
    --------
    A steady 1 m/s^2 sine at 6.3 Hz (|Wk| = 1.054, Table 3) on the seat:

    >>> t = np.arange(0, 60, 0.002)
    >>> log = Log(t, 500.0, {"seat_az": np.sqrt(2) * np.sin(2 * np.pi * 6.3 * t)})
    >>> report = ride_report(log, exposure_hours=1.0)
    >>> round(report.a_w, 2), report.comfort
    (1.05, ('uncomfortable',))
    """
    if not isinstance(log, Log):
        raise TypeError(f"log must be a Log, got {type(log).__name__}")
    if not isinstance(seat, str) or seat not in log.channels:
        raise ValueError(
            f"seat must name a channel of the log ({', '.join(log.channels)}); got {seat!r}"
        )
    exposure_hours = _positive("exposure_hours", exposure_hours, 24.0, unit="h (a day's)")
    signal = log.channels[seat] - np.mean(log.channels[seat])
    with warnings.catch_warnings():
        # scipy flags the interpolated design at low logger rates; weight() meets its own
        # 0.5 % tolerance on |W(f)| (bajanb.comfort.weighting_filter), so the flag is noise here
        warnings.filterwarnings("ignore", message="Badly conditioned filter coefficients")
        a_w_signal = weight(signal, log.fs, "Wk")
    a_w = rms(a_w_signal)
    dose = vdv(a_w_signal, log.fs)
    exposure = exposure_hours * 3600.0
    dose_exposure = exposure_vdv(dose, log.duration, exposure)
    return RideReport(
        a_w,
        dose,
        mtvv(a_w_signal, log.fs) if log.duration >= 1.0 else a_w,
        crest_factor(a_w_signal),
        comfort_reaction(a_w),
        float(exposure_hours),
        dose_exposure,
        health_guidance(a_w=a_w, duration=exposure),
        health_guidance(vdv_value=dose_exposure),
        log.duration,
    )


# --------------------------------------------------------------------------- spectra


def _log_bins(f, low, high, per_decade):
    """Bin index (-1 outside) of each frequency in log bins over [low, high]."""
    count = max(1, int(math.ceil(per_decade * math.log10(high / low))))
    edges = np.geomspace(low, high, count + 1)
    index = np.searchsorted(edges, f, side="right") - 1
    index[(f < low) | (f > high)] = -1
    index[f == high] = count - 1
    return index, count


def _bin_means(values, index, count):
    """Mean of `values` (shape (F,) or (F, P)) per bin, and the number per bin."""
    inside = index >= 0
    number = np.bincount(index[inside], minlength=count).astype(float)
    values = np.asarray(values)
    if values.ndim == 1:
        sums = np.bincount(index[inside], weights=values[inside], minlength=count)
    else:
        sums = np.stack(
            [
                np.bincount(index[inside], weights=values[inside, p], minlength=count)
                for p in range(values.shape[1])
            ],
            axis=1,
        )
        number = number[:, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        return sums / number, np.squeeze(number)


def _welch(x, fs, segment):
    samples = min(x.size, max(8, int(round(segment * fs))))
    return scipy.signal.welch(x, fs=fs, nperseg=samples, detrend="constant")


# Argument checks: road's _real and _array (the common checks of every public function),
# with the bounds this module needs.


def _signal(name, x, minimum=16):
    """A 1-D finite real signal of at least `minimum` samples, as floats."""
    x = _array(name, x, shape=("T",))
    if x.size < minimum:
        raise ValueError(f"{name} must be 1-D with at least {minimum} samples, got {x.shape}")
    return x


def _positive(name, value, high=math.inf, unit=""):
    """A finite real number > 0 (and <= high) as a float; numpy scalars pass, bools do not."""
    return _real(name, value, 0.0, high, above=True, unit=unit)


def _whole(name, value, low, high):
    """A whole number (Python or numpy int, not a bool) with low <= value <= high, as an int."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be a whole number, got {type(value).__name__} {value!r:.50}")
    if not low <= value <= high:
        raise ValueError(f"{name} must be a whole number from {low} to {high}, got {value!r}")
    return int(value)


def _samples(names, count):
    """Refuse a record of more than MAX_SAMPLES samples before allocating it."""
    if count > MAX_SAMPLES:
        raise ValueError(f"{names} = {count:.3g} samples is too many: at most {MAX_SAMPLES:.0e}")
    return int(round(count))


def _dof(name, value):
    """The DoF index of a DoF name (:func:`bajanb.simulation.dof_index`), errors naming `name`."""
    try:
        return dof_index(value)
    except (TypeError, ValueError) as error:
        raise type(error)(f"{name}: {error}") from None


def _path(name, path):
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"{name} must be a str or os.PathLike, got {type(path).__name__}")


def _band(name, band):
    if isinstance(band, (str, bytes)) or not hasattr(band, "__len__") or len(band) != 2:
        raise TypeError(f"{name} must be a pair (low, high), got {band!r:.60}")
    low = _positive(f"{name}[0] (low)", band[0])
    high = _positive(f"{name}[1] (high)", band[1])
    if not low < high:
        raise ValueError(f"{name} must be (low, high) with 0 < low < high, got {band!r}")
    return low, high


def class_of(gd_n0):
    """ISO 8608 class (Table 1 bounds, :data:`bajanb.road.CLASS_BOUNDS`) of a Gd(n0) in m^3.

    Parameters
    ----------
    gd_n0 : float
        Roughness coefficient Gd(n0) in m^3 (n0 = 0.1 cycles/m).

    Returns
    -------
    str
        "A".."H" (below A is A, above H is H).

    Examples
    --------
    >>> class_of(300e-6), class_of(1e-9), class_of(1.0)
    ('C', 'A', 'H')
    """
    gd_n0 = _positive("gd_n0", gd_n0)
    for name, (low, high) in CLASS_BOUNDS.items():
        if low <= gd_n0 < high:
            return name
    raise AssertionError("the class bounds cover (0, inf)")


# --------------------------------------------------------------------------- road profile


def synthetic_profile(road, length, dx, waviness=2.0, seed=None, band=ISO_BAND):
    """A road profile with PSD Gd(n0) (n/n0)^-w, by one inverse FFT (ISO 8608, 5.3).

    The same construction as :func:`bajanb.road.road_profile` (cosines of amplitude
    sqrt(2 Gd(n_k) dn) at n_k = k / length with uniform random phases), in space and
    for any waviness `w`: ``bajanb.road`` has w = 2 only.

    Parameters
    ----------
    road : str or float
        Class "A".."H" or Gd(n0) in m^3.
    length : float
        Profile length in m.
    dx : float
        Sample spacing in m; the band's top must be below 1 / (2 dx).
    waviness : float, optional
        Exponent w, dimensionless.
    seed : int or None, optional
    band : (float, float), optional
        Spatial band in cycles/m.

    Returns
    -------
    ndarray, shape (round(length / dx),)
        Heights in m at x_j = j dx.

    Examples
    --------
    The variance is the band integral of the PSD (w = 2: Gd(n0) n0^2 (1/n1 - 1/n2)):

    >>> h = synthetic_profile("C", 1000.0, 0.05, seed=1)
    >>> expected = 256e-6 * 0.1**2 * (1 / 0.011 - 1 / 2.83)
    >>> bool(abs(np.var(h) / expected - 1) < 0.1)
    True
    """
    gd0 = roughness_coefficient(road)
    length, dx = _positive("length", length, unit="m"), _positive("dx", dx, unit="m")
    waviness = _positive("waviness", waviness, 10.0)
    seed = _seed(seed)
    low, high = _band("band", band)
    if high >= 0.5 / dx:
        raise ValueError(f"dx={dx} m is too coarse: band top {high} cycles/m >= 1/(2 dx)")
    steps = _samples("length/dx", length / dx)
    k = np.arange(math.ceil(low * length), math.floor(high * length) + 1)
    k = k[k >= 1]
    if k.size == 0:
        raise ValueError(f"length={length} m is too short for the band {band}")
    n = k / length
    amplitude = np.sqrt(2 * gd0 * (n / REFERENCE_SPATIAL_FREQUENCY) ** -waviness / length)
    phase = np.random.default_rng(seed).uniform(0, 2 * np.pi, k.size)
    spectrum = np.zeros(steps // 2 + 1, dtype=complex)
    spectrum[k] = amplitude * np.exp(1j * phase) * steps / 2
    return np.fft.irfft(spectrum, n=steps)


@dataclass(frozen=True)
class RoughnessFit:
    """ISO 8608 fit of a road profile's spatial PSD.

    Attributes
    ----------
    gd_n0 : float
        Degree of roughness Gd(n0) at n0 = 0.1 cycles/m, m^3.
    waviness : float
        Exponent w of Gd(n) = Gd(n0) (n/n0)^-w, dimensionless.
    road_class : str
        ISO 8608 class of `gd_n0` (Table 1 bounds).
    band : (float, float)
        Spatial band actually fitted, cycles/m.
    n : ndarray, shape (F,)
        Spatial frequencies of the Welch PSD, cycles/m.
    psd : ndarray, shape (F,)
        Welch estimate of Gd(n), m^3.
    """

    gd_n0: float
    waviness: float
    road_class: str
    band: tuple
    n: np.ndarray
    psd: np.ndarray

    def model(self, n):
        """The fitted Gd(n) in m^3 at spatial frequencies `n` (cycles/m)."""
        n = np.asarray(n, dtype=float)
        return self.gd_n0 * (n / REFERENCE_SPATIAL_FREQUENCY) ** -self.waviness


def classify_profile(height, dx, band=ISO_BAND, segment_length=None, bins_per_decade=10):
    """Classify a road profile per ISO 8608: fit Gd(n0) and w to its spatial PSD.

    The Welch PSD (Hann window, 50 % overlap) is averaged in logarithmic bins and
    Gd(n0) (n/n0)^-w is fitted to the bin means in log-log (least squares, each bin
    weighted by the root of its number of frequencies), over the part of `band` the
    record resolves: from 8 Welch frequency steps (below that the window's leakage
    biases a steep spectrum) to 0.4 / dx.

    Parameters
    ----------
    height : array_like, shape (N,)
        Profile heights in m, spaced `dx`.
    dx : float
        Sample spacing in m.
    band : (float, float), optional
        Spatial band in cycles/m (ISO 8608's 0.011 to 2.83 by default).
    segment_length : float or None, optional
        Welch segment in m; by default a quarter of the record, at most 8 / band[0].
    bins_per_decade : int, optional

    Returns
    -------
    RoughnessFit

    Notes
    -----
    On 1 km at dx = 5 cm made like :func:`bajanb.road.road_profile` (cosines of fixed
    amplitude, random phase: :func:`synthetic_profile`), every class A to H with w in
    {1.8, 2.0, 2.2} is classified exactly, Gd(n0) within 1.5 % and w within 0.01
    (tests/test_measured.py). A Gaussian profile (random amplitudes too) of the same length
    scatters more: over 30 such records Gd(n0) had a standard deviation of 6 % (largest
    error 16 %) and w of 0.023 (largest 0.07); the few Welch frequencies below 0.1
    cycles/m set that limit, and a longer record lowers it.

    Examples
    --------
    >>> fit = classify_profile(synthetic_profile("E", 1000.0, 0.05, waviness=2.2, seed=3), 0.05)
    >>> fit.road_class, bool(abs(fit.waviness - 2.2) < 0.05)
    ('E', True)
    """
    dx = _real("dx", dx, 1e-12, unit="m")
    height = _signal("height", height, minimum=64)
    low, high = _band("band", band)
    length = height.size * dx
    if segment_length is None:
        segment_length = min(length / 4, 8 / low)
    segment_length = _positive("segment_length", segment_length, unit="m")
    bins_per_decade = _whole("bins_per_decade", bins_per_decade, 1, 1000)
    if segment_length > length:
        raise ValueError(f"segment_length={segment_length} m is longer than the record {length} m")
    if segment_length < 16 * dx:
        raise ValueError(
            f"segment_length={segment_length} m holds fewer than 16 samples of dx={dx} m"
        )
    n, psd = _welch(height, 1 / dx, segment_length)
    fit_low, fit_high = max(low, 8 / segment_length), min(high, 0.4 / dx)
    if fit_low >= fit_high / 2:
        raise ValueError(
            f"height is too short ({length:g} m) or too coarse (dx={dx} m) to fit the band "
            f"{band} cycles/m: it resolves {fit_low:.3g} to {fit_high:.3g} cycles/m only"
        )
    index, count = _log_bins(n, fit_low, fit_high, bins_per_decade)
    measured, number = _bin_means(psd, index, count)
    keep = number > 0
    if np.any(measured[keep] <= 0):
        raise ValueError("height has no content in part of the band (a zero PSD bin)")
    used = index >= 0
    relative = n[used] / REFERENCE_SPATIAL_FREQUENCY
    weights = np.sqrt(number[keep])

    def residuals(x):
        model, _ = _bin_means(relative ** -x[1], index[used], count)
        return weights * (np.log(measured[keep]) - x[0] - np.log(model[keep]))

    slope = np.polyfit(np.log(n[index >= 0]), np.log(psd[index >= 0]), 1)[0]
    guess = [np.log(np.interp(0.1, n, psd)) if fit_low <= 0.1 else 0.0, -slope]
    result = scipy.optimize.least_squares(residuals, guess, method="lm")
    gd0, waviness = float(np.exp(result.x[0])), float(result.x[1])
    return RoughnessFit(gd0, waviness, class_of(gd0), (fit_low, fit_high), n, psd)


# --------------------------------------------------------------------------- car model


def _unit_input(f, speed, params, cutoff=0.2, band=ISO_BAND):
    """Wheel-input cross spectrum for Gd(n0) = 1 m^3, shape (F, 4, 4)."""
    return wheel_input_spectrum(f, speed, 1.0, params.wheelbase, cutoff, band)


def _acceleration_psd(f, params, unit_input, dofs):
    """Acceleration PSDs of the DoF `dofs` for Gd(n0) = 1 m^3, shape (F, len(dofs))."""
    H = receptance(f, params)[:, dofs, :]
    psd = np.real(np.einsum("fij,fjk,fik->fi", H, unit_input, np.conj(H)))
    return psd * (2 * np.pi * f[:, None]) ** 4


def synthetic_log(
    params=BAJA,
    road=EXAMPLE_ROAD,
    speed=EXAMPLE_SPEED,
    duration=1200.0,
    fs=100.0,
    channels=None,
    noise=0.05,
    seed=0,
):
    """The log of a car on an ISO 8608 road: steady-state accelerations, with sensor noise.

    Each channel is the exact periodic steady-state acceleration of its DoF to the
    road of :func:`bajanb.road.road_lines` (corrected Eq. 5, rear wheels delayed by
    wheelbase / speed, Eq. 6), H(f) of :func:`bajanb.spectral.receptance`, summed by
    one inverse FFT; plus white Gaussian noise of r.m.s. `noise` times the channel's
    r.m.s. The road band is cut at 0.95 fs / 2 if the logger is slower than it.

    Parameters
    ----------
    params : FullCarParameters, optional
        The car (hidden from whoever reads the log).
    road : str or float, optional
        Class or Gd(n0) in m^3.
    speed : float, optional
        m/s.
    duration : float, optional
        s.
    fs : float, optional
        Sampling rate, Hz.
    channels : dict of str to str, optional
        Channel name to DoF name (:func:`bajanb.simulation.dof_index`);
        :data:`LOG_CHANNELS` by default. A ``"speed"`` channel (m/s) is added.
    noise : float, optional
        Sensor noise r.m.s. relative to each channel's r.m.s.
    seed : int, optional

    Returns
    -------
    Log

    Examples
    --------
    The r.m.s. of the log is the frequency-domain model's (:func:`bajanb.spectral_response`):

    >>> from bajanb.spectral import spectral_response
    >>> log = synthetic_log(duration=300.0, noise=0.0, seed=2)
    >>> model = spectral_response("D", 10.0).acceleration_rms[1]
    >>> bool(abs(np.std(log.channels["body_az"]) / model - 1) < 0.02)
    True
    """
    if not isinstance(params, FullCarParameters):
        raise TypeError(f"params must be a FullCarParameters, got {type(params).__name__}")
    speed, duration, fs = (
        _positive("speed", speed, 1e3, unit="m/s"),
        _positive("duration", duration, unit="s"),
        _positive("fs", fs, unit="Hz"),
    )
    noise = _real("noise", noise, 0.0, 1e3)
    if seed is not None:
        seed = _whole("seed", seed, 0, 2**63 - 2)
    if channels is not None and not isinstance(channels, dict):
        raise TypeError(f"channels must be a dict or None, got {type(channels).__name__}")
    channels = dict(LOG_CHANNELS if channels is None else channels)
    dofs = [_dof(f"channels[{key!r}]", name) for key, name in channels.items()]
    top = min(ISO_BAND[1], 0.95 * fs / (2 * speed))
    steps = _samples("duration * fs", duration * fs)
    if steps < 2:
        raise ValueError(f"duration * fs = {duration * fs:g}: a log needs at least 2 samples")
    duration = steps / fs
    lines = road_lines(road, speed, duration, 1 / fs, seed, band=(ISO_BAND[0], top))
    delay = np.exp(-2j * np.pi * lines.f * params.wheelbase / speed)
    Z = np.stack([lines.right, lines.left, lines.left * delay, lines.right * delay], axis=1)
    H = receptance(lines.f, params)[:, dofs, :]
    A = -((2 * np.pi * lines.f[:, None]) ** 2) * np.einsum("fij,fj->fi", H, Z)
    rng = np.random.default_rng(None if seed is None else seed + 1)
    out = {}
    for p, name in enumerate(channels):
        spectrum = np.zeros(steps // 2 + 1, dtype=complex)
        spectrum[lines.index] = A[:, p] * steps / 2
        signal = np.fft.irfft(spectrum, n=steps)
        out[name] = signal + noise * np.std(signal) * rng.standard_normal(steps)
    out["speed"] = np.full(steps, speed)
    return Log(np.arange(steps) / fs, float(fs), out, "synthetic")


def example_log(duration=1200.0, fs=100.0, seed=13):
    """Notebook 13's logged run: 20 min of a hidden car on class D at 36 km/h, 5 % noise.

    Six vertical accelerations (:data:`LOG_CHANNELS`, m/s^2) and the speed (m/s), from
    :func:`synthetic_log` of Table 2's car with its suspension scaled by hidden factors.

    Parameters
    ----------
    duration : float, optional
        Length of the log in s.
    fs : float, optional
        Sampling rate in Hz.
    seed : int, optional
        Seed of the road and the sensor noise.

    Returns
    -------
    Log
    """
    car = scale_suspension(BAJA, **_EXAMPLE_SCALES)
    return synthetic_log(car, EXAMPLE_ROAD, EXAMPLE_SPEED, duration, fs, seed=seed)


def write_example_log(path, duration=1200.0, fs=100.0, seed=13):
    """Write :func:`example_log` as CSV (:func:`write_log`) and return the path.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file to write.
    duration, fs, seed : float, float, int, optional
        As :func:`example_log`: length in s, sampling rate in Hz, seed.

    Returns
    -------
    str or os.PathLike
        `path`.
    """
    _path("path", path)
    write_log(example_log(duration, fs, seed), path)
    return path


def _noise_floor(f, psd, fs, above):
    """White sensor noise level (m^2 s^-4 / Hz): median PSD from `above` to 0.95 fs/2, or 0."""
    top = (f >= max(above, 0.6 * fs / 2)) & (f <= 0.95 * fs / 2)
    return float(np.median(psd[top])) if top.sum() >= 8 else 0.0


def _default_band(speed, fs):
    return (0.5, min(20.0, 0.8 * ISO_BAND[1] * speed, 0.4 * fs))


# --------------------------------------------------------------------------- roughness


@dataclass(frozen=True)
class RoughnessEstimate:
    """Gd(n0) found from a measured response.

    Attributes
    ----------
    gd_n0 : float
        m^3.
    interval : (float, float)
        95 % confidence interval of Gd(n0), m^3.
    road_class : str
        Class of `gd_n0`.
    classes : tuple of str
        Classes the interval reaches.
    band : (float, float)
        Frequency band fitted, Hz.
    f : ndarray, shape (F,)
        Welch frequencies, Hz.
    psd : ndarray, shape (F,)
        Measured acceleration PSD, (m/s^2)^2/Hz.
    model : ndarray, shape (F,)
        The model's PSD at `gd_n0` plus the noise floor, (m/s^2)^2/Hz.
    """

    gd_n0: float
    interval: tuple
    road_class: str
    classes: tuple
    band: tuple
    f: np.ndarray
    psd: np.ndarray
    model: np.ndarray


def _intervals(result, count, names, log_parameters=True, clusters=1):
    """95 % intervals of the first `count` parameters from the Jacobian J at the optimum.

    With ``clusters == 1``, the textbook s^2 (J^T J)^-1. With the residuals in `clusters`
    consecutive groups per frequency bin (one per channel, the same road under all of
    them), the cluster-robust sandwich (J^T J)^-1 (sum_b J_b^T r_b r_b^T J_b) (J^T J)^-1,
    with the small-sample factor B / (B - p), so correlation between channels in a bin
    widens the interval as it should.
    """
    J, r = result.jac, result.fun
    inverse = np.linalg.pinv(J.T @ J)
    if clusters == 1:
        dof = max(1, J.shape[0] - J.shape[1])
        covariance = inverse * (2 * result.cost / dof)
    else:
        bins = J.shape[0] // clusters
        Jb = J.reshape(bins, clusters, -1)
        score = np.einsum("bcp,bc->bp", Jb, r.reshape(bins, clusters))
        meat = score.T @ score * bins / max(1, bins - J.shape[1])
        covariance = inverse @ meat @ inverse
    se = np.sqrt(np.maximum(np.diag(covariance)[:count], 0.0))
    x = result.x[:count]
    z = 1.959963984540054
    if log_parameters:
        return {
            n: (float(np.exp(v - z * s)), float(np.exp(v + z * s)))
            for n, v, s in zip(names, x, se, strict=True)
        }
    return {n: (float(v - z * s), float(v + z * s)) for n, v, s in zip(names, x, se, strict=True)}


def estimate_roughness(
    acceleration, fs, speed, dof, params=BAJA, band=None, segment=30.0, bins_per_decade=20
):
    """Estimate Gd(n0) of the road from a measured acceleration and the car model.

    The model's acceleration PSD of `dof` is linear in Gd(n0) (:mod:`bajanb.spectral`:
    S = (2 pi f)^4 H S_z H^H, S_z proportional to Gd(n0), Eq. 1). Gd(n0) is the scale that
    matches it, plus a white sensor-noise floor read off the top of the spectrum, to the
    measured Welch PSD in log bins over `band`.

    Parameters
    ----------
    acceleration : array_like, shape (T,)
        Vertical acceleration of the DoF, m/s^2.
    fs : float
        Sampling rate, Hz.
    speed : float
        m/s.
    dof : str
        "seat", "body", "front_left", ... (:func:`bajanb.simulation.dof_index`).
    params : FullCarParameters, optional
        The car (Table 2's by default).
    band : (float, float) or None, optional
        Hz; by default 0.5 Hz to min(20 Hz, 0.8 x 2.83 cycles/m x speed, 0.4 fs).
    segment : float, optional
        Welch segment in s.
    bins_per_decade : int, optional

    Returns
    -------
    RoughnessEstimate

    Examples
    --------
    >>> log = synthetic_log(road="E", duration=300.0, seed=4)
    >>> est = estimate_roughness(log.channels["body_az"], log.fs, 10.0, "body")
    >>> est.road_class, bool(abs(est.gd_n0 / 4096e-6 - 1) < 0.1)
    ('E', True)
    """
    fs, speed = _positive("fs", fs, unit="Hz"), _positive("speed", speed, 1e3, unit="m/s")
    segment = _positive("segment", segment, unit="s")
    bins_per_decade = _whole("bins_per_decade", bins_per_decade, 1, 1000)
    x = _signal("acceleration", acceleration)
    if x.size < 4 * segment * fs:
        raise ValueError(
            f"acceleration holds {x.size} samples, fewer than 4 Welch segments of "
            f"segment={segment:g} s at fs={fs:g} Hz"
        )
    if not isinstance(params, FullCarParameters):
        raise TypeError(f"params must be a FullCarParameters, got {type(params).__name__}")
    index_dof = _dof("dof", dof)
    low, high = _band("band", _default_band(speed, fs) if band is None else band)
    if high >= fs / 2:
        raise ValueError(f"band top {high} Hz must be below the Nyquist frequency {fs / 2} Hz")
    f, psd = _welch(x, fs, segment)
    floor = _noise_floor(f, psd, fs, 1.5 * high)
    index, count = _log_bins(f, low, high, bins_per_decade)
    unit = _acceleration_psd(
        f[index >= 0], params, _unit_input(f[index >= 0], speed, params), [index_dof]
    )[:, 0]
    measured, number = _bin_means(psd[index >= 0], index[index >= 0], count)
    unit_bins, _ = _bin_means(unit, index[index >= 0], count)
    keep = (number > 0) & (unit_bins > 0)
    weights = np.sqrt(number[keep])

    def residuals(p):
        return weights * (np.log(measured[keep]) - np.log(np.exp(p[0]) * unit_bins[keep] + floor))

    guess = np.log(np.sum(measured[keep]) / np.sum(unit_bins[keep]))
    result = scipy.optimize.least_squares(residuals, [guess], method="lm")
    if not result.success:
        raise ConvergenceError(f"estimate_roughness did not converge: {result.message}")
    gd0 = float(np.exp(result.x[0]))
    interval = _intervals(result, 1, ["gd_n0"])["gd_n0"]
    classes = tuple(
        n for n, (lo, hi) in CLASS_BOUNDS.items() if hi > interval[0] and lo <= interval[1]
    )
    model = np.full(f.shape, floor)
    model[index >= 0] += gd0 * unit
    return RoughnessEstimate(gd0, interval, class_of(gd0), classes, (low, high), f, psd, model)


# --------------------------------------------------------------------------- identification


@dataclass(frozen=True)
class SuspensionFit:
    """Suspension (and tire) scales identified from a logged run.

    Attributes
    ----------
    scales : dict of str to float
        "front_stiffness", "rear_stiffness", "front_damping", "rear_damping" (and
        "front_tire_stiffness", "rear_tire_stiffness" if fitted): factors on Table 2's
        k2..k5, c2..c5 (k6..k9), dimensionless.
    intervals : dict of str to (float, float)
        95 % confidence intervals of the same, from the Jacobian.
    params : FullCarParameters
        The starting car with the fitted scales applied.
    channels : dict of str to str
        Log channel to DoF.
    band : (float, float)
        Hz.
    f : ndarray, shape (F,)
        Welch frequencies, Hz.
    psd : dict of str to ndarray, shape (F,)
        Measured PSD per channel, (m/s^2)^2/Hz.
    model : dict of str to ndarray, shape (F,)
        Fitted model PSD plus noise floor per channel (NaN outside the band).
    iterations : int
        Model evaluations the least squares used.
    roughness : float
        Gd(n0) of the road the model was fitted on, m^3: the given one, or the fitted
        one with ``fit_roughness=True`` (or ``road=None``).
    roughness_interval : (float, float) or None
        95 % confidence interval of the fitted Gd(n0), m^3, from the same Jacobian as
        `intervals` (so the scales' intervals include the road's uncertainty); None
        when the road was given.
    """

    scales: dict
    intervals: dict
    params: FullCarParameters
    channels: dict
    band: tuple
    f: np.ndarray
    psd: dict
    model: dict
    iterations: int = 0
    roughness: float = float("nan")
    roughness_interval: tuple | None = None


def _apply_scales(params, scales):
    car = scale_suspension(params, **{n: scales[n] for n in SCALE_NAMES})
    if "front_tire_stiffness" in scales:
        car = dataclasses.replace(
            car,
            front_tire_stiffness=params.front_tire_stiffness * scales["front_tire_stiffness"],
            rear_tire_stiffness=params.rear_tire_stiffness * scales["rear_tire_stiffness"],
        )
    return car


def identify_suspension(
    log,
    speed,
    road,
    params=BAJA,
    channels=None,
    tire=False,
    band=None,
    segment=20.0,
    bins_per_decade=20,
    max_nfev=200,
    cross_spectra=True,
    fit_roughness=False,
):
    """Identify front and rear suspension stiffness and damping from a logged run.

    Least squares (``scipy.optimize.least_squares``) on the log-PSDs of the measured
    channels, in log frequency bins over `band`, against the frequency-domain model
    (:mod:`bajanb.spectral`) of `params` with its suspension scaled, on the known road,
    plus each channel's white noise floor (read off the top of its spectrum). The
    scales are fitted as logarithms (so they stay positive); 95 % confidence
    intervals come from the Jacobian at the optimum.

    Parameters
    ----------
    log : Log
        The logged run at constant speed.
    speed : float or str
        m/s, or the name of a speed channel (m/s) whose mean is used.
    road : str, float or None
        The road's class or Gd(n0) in m^3 (from :func:`classify_profile`, say); with
        `fit_roughness` only the starting value. None fits the roughness, starting
        from the level that matches the auto-spectra of `params` itself.
    params : FullCarParameters, optional
        The car the scales apply to (masses, geometry and tires are taken as known).
    channels : dict of str to str, optional
        Log channel (vertical acceleration, m/s^2) to DoF name, e.g.
        ``{"seat_az": "seat", "body_az": "body", "fl_az": "front_left"}``;
        :data:`LOG_CHANNELS` by default.
    tire : bool, optional
        Also fit the front and rear tire stiffness scales.
    band : (float, float) or None, optional
        Hz; as in :func:`estimate_roughness` by default.
    segment : float, optional
        Welch segment in s.
    bins_per_decade : int, optional
    max_nfev : int, optional
        Most model evaluations before giving up.
    cross_spectra : bool, optional
        Also fit the normalised cross-spectra G_ij / sqrt(G_ii G_jj) of each pair of
        channels (real and imaginary parts): their phases carry the car's transfer
        functions and hardly depend on the road's random realisation.
    fit_roughness : bool, optional
        Fit log Gd(n0) as a fifth parameter together with the scales (implied by
        ``road=None``), for a road known only roughly: the result's
        `roughness` and `roughness_interval`, and intervals of the scales that
        include the road's uncertainty. The level of the auto-spectra is then
        shared between the road and the car; the cross-spectra and the spectral
        shapes separate them.

    Returns
    -------
    SuspensionFit

    Raises
    ------
    bajanb.ConvergenceError
        When the least squares stops without converging, a scale runs into the search
        limit (x10 or /10), or the channels do not determine the scales (a singular
        Jacobian); nothing half-fitted is returned.

    Notes
    -----
    What the default six channels give (:func:`synthetic_log`: 16 random hidden cars
    with scales 0.5 to 2, class D, 10 m/s, 20 min, 5 % noise): largest error 4.5 % on the
    front stiffness (r.m.s. 1.5 %), at most 1.2 % on the other three scales; the 95 %
    intervals covered the truth in 62 of the 64 cases. The front spring is the least
    determined: near the body modes the front damper's force is larger than the
    spring's. Fewer channels give wider intervals; the auto-spectra alone
    (``cross_spectra=False``) gave 2.2 % r.m.s. error on the front stiffness against
    1.5 % with the cross-spectra (10 cars). With the road unknown too
    (``fit_roughness=True`` from class D; 16 such cars on roads of Gd(n0) 256e-6 to
    4096e-6 m^3, drawn log-uniformly): largest scale error 1.9 %, 63 of the 64 scale
    intervals covered the truth; Gd(n0) within 0.7 %, its interval covering the truth
    in 14 of 16.

    Examples
    --------
    >>> hidden = scale_suspension(BAJA, 1.4, 0.7, 0.8, 1.5)
    >>> fit = identify_suspension(synthetic_log(hidden, seed=5), 10.0, "D")
    >>> {name: round(value, 1) for name, value in fit.scales.items()}
    {'front_stiffness': 1.4, 'rear_stiffness': 0.7, 'front_damping': 0.8, 'rear_damping': 1.5}

    The road unknown too (class D: Gd(n0) = 1024e-6 m^3), starting from class C:

    >>> fit = identify_suspension(synthetic_log(hidden, seed=5), 10.0, "C", fit_roughness=True)
    >>> low, high = fit.roughness_interval
    >>> bool(abs(fit.roughness / 1024e-6 - 1) < 0.1 and low < 1024e-6 < high)
    True
    """
    if not isinstance(log, Log):
        raise TypeError(f"log must be a Log, got {type(log).__name__}")
    if not isinstance(params, FullCarParameters):
        raise TypeError(f"params must be a FullCarParameters, got {type(params).__name__}")
    if isinstance(speed, str):
        if speed not in log.channels:
            raise ValueError(
                f"speed names no channel of the log ({', '.join(log.channels)}): {speed!r}"
            )
        speed = float(np.mean(log.channels[speed]))
    speed = _positive("speed", speed, 1e3, unit="m/s")
    bins_per_decade = _whole("bins_per_decade", bins_per_decade, 1, 1000)
    max_nfev = _whole("max_nfev", max_nfev, 1, 10**6)
    if channels is not None and not isinstance(channels, dict):
        raise TypeError(f"channels must be a dict or None, got {type(channels).__name__}")
    fit_roughness = bool(fit_roughness) or road is None
    gd0 = 1e-3 if road is None else roughness_coefficient(road)
    if gd0 < MIN_ROUGHNESS:
        raise ValueError(
            f"road as Gd(n0) must be >= {MIN_ROUGHNESS:g} m^3 (the model's spectra underflow "
            f"below it), got {gd0!r}"
        )
    channels = dict(LOG_CHANNELS if channels is None else channels)
    if not channels:
        raise ValueError("channels must map at least one log channel to a DoF")
    for name in channels:
        if name not in log.channels:
            raise ValueError(
                f"channels: no channel {name!r} in the log ({', '.join(log.channels)})"
            )
    dofs = [_dof(f"channels[{key!r}]", d) for key, d in channels.items()]
    low, high = _band("band", _default_band(speed, log.fs) if band is None else band)
    if high >= log.fs / 2:
        raise ValueError(f"band top {high} Hz must be below the Nyquist frequency {log.fs / 2} Hz")
    segment = _positive("segment", segment, unit="s")
    if segment * log.fs < 16:
        raise ValueError(f"segment={segment:g} s holds fewer than 16 samples at fs={log.fs:g} Hz")
    if log.duration < 4 * segment:
        raise ValueError(
            f"log: {log.duration:g} s is too short for Welch segments of "
            f"segment={segment:g} s (at least 4 are needed)"
        )
    names_list = list(channels)
    signals = np.stack([log.channels[n] - np.mean(log.channels[n]) for n in names_list])
    samples = min(signals.shape[1], int(round(segment * log.fs)))
    f, cross = scipy.signal.csd(
        signals[:, None, :], signals[None, :, :], fs=log.fs, nperseg=samples, detrend="constant"
    )  # (P, P, F): the Welch cross-spectral matrix of the channels
    # scipy gives E[conj(Y_i) Y_j]; the model is E[Y_i conj(Y_j)]
    cross = np.conj(np.moveaxis(cross, -1, 0))
    auto = np.real(np.diagonal(cross, axis1=1, axis2=2))  # (F, P)
    spectra = {n: (f, auto[:, p]) for p, n in enumerate(names_list)}
    index, count = _log_bins(f, low, high, bins_per_decade)
    inside = index >= 0
    fi, ii = f[inside], index[inside]
    unit_input = _unit_input(fi, speed, params) * gd0
    floors = np.array([_noise_floor(f, auto[:, p], log.fs, 1.5 * high) for p in range(len(dofs))])
    pairs = [(i, j) for i in range(len(dofs)) for j in range(i + 1, len(dofs))]
    pairs = pairs if cross_spectra else []
    number = _bin_means(np.ones(fi.size), ii, count)[1]
    keep = number > 0

    def binned(matrix):
        flat = matrix.reshape(matrix.shape[0], -1)
        real = _bin_means(flat.real, ii, count)[0]
        imag = _bin_means(flat.imag, ii, count)[0]
        return (real + 1j * imag).reshape(count, *matrix.shape[1:])[keep]

    def features(matrix):
        """Log auto-spectra, then real and imaginary parts of the normalised cross-spectra."""
        diagonal = np.real(np.diagonal(matrix, axis1=1, axis2=2))
        parts = [np.log(diagonal)]
        for i, j in pairs:
            rho = matrix[:, i, j] / np.sqrt(diagonal[:, i] * diagonal[:, j])
            parts += [rho.real[:, None], rho.imag[:, None]]
        return np.concatenate(parts, axis=1)

    measured = features(binned(cross[inside]))
    weights = np.sqrt(number[keep])[:, None]
    names = SCALE_NAMES + (TIRE_NAMES if tire else ())
    clusters = measured.shape[1]
    scale_names, scale_count = names, len(names)

    def model_matrix(x):
        scales = dict(zip(scale_names, np.exp(x[:scale_count]), strict=True))
        car = _apply_scales(params, scales)
        A = receptance(fi, car)[:, dofs, :] * -((2 * np.pi * fi[:, None, None]) ** 2)
        road_factor = np.exp(x[scale_count]) if fit_roughness else 1.0
        return road_factor * np.einsum("fik,fkl,fjl->fij", A, unit_input, np.conj(A))

    def residuals(x):
        model = binned(model_matrix(x)) + np.diag(floors)
        return (weights * (measured - features(model))).ravel()

    bound = np.log(10.0)
    start = np.zeros(scale_count + (1 if fit_roughness else 0))
    if road is None:
        # the level that matches the auto-spectra of `params` (above the noise floors)
        level = np.real(np.diagonal(binned(model_matrix(start)), axis1=1, axis2=2))
        auto_measured = np.exp(measured[:, : len(dofs)])
        above = np.maximum(auto_measured - floors, 1e-3 * auto_measured)
        gd0 *= float(np.exp(np.median(np.log(above / level))))
        unit_input = unit_input * (gd0 / 1e-3)
    if fit_roughness:
        names = names + ("roughness",)
    result = scipy.optimize.least_squares(
        residuals,
        start,
        bounds=(-bound, bound),
        x_scale=1.0,
        max_nfev=max_nfev,
    )
    if result.status <= 0 or not result.success:
        raise ConvergenceError(
            f"identify_suspension did not converge after {result.nfev} evaluations "
            f"(max_nfev={max_nfev}): {result.message}"
        )
    at_limit = [n for n, v in zip(names, result.x, strict=True) if bound - abs(v) < 1e-3]
    if at_limit:
        raise _NoFit(
            f"identify_suspension ran into the search limit (x10 or /10) on "
            f"{', '.join(at_limit)}: no car in the range fits the log (check road, speed "
            "and channels)"
        )
    rank = np.linalg.matrix_rank(result.jac)
    if rank < len(names):
        raise _NoFit(
            f"identify_suspension: the channels {list(channels)} do not determine all of "
            f"{', '.join(names)} (Jacobian rank {rank} < {len(names)})"
        )
    scales = {n: float(v) for n, v in zip(names, np.exp(result.x), strict=True)}
    intervals = _intervals(result, len(names), names, clusters=clusters)
    roughness, roughness_interval = gd0, None
    if fit_roughness:
        factor = scales.pop("roughness")
        roughness = gd0 * factor
        low_r, high_r = intervals.pop("roughness")
        roughness_interval = (gd0 * low_r, gd0 * high_r)
        unit_input = unit_input * factor
    fitted = _apply_scales(params, scales)
    fitted_psd = _acceleration_psd(fi, fitted, unit_input, dofs)
    model = {}
    for p, name in enumerate(channels):
        full = np.full(f.shape, np.nan)
        full[inside] = fitted_psd[:, p] + floors[p]
        model[name] = full
    psd = {n: spectra[n][1] for n in channels}
    return SuspensionFit(
        scales,
        intervals,
        fitted,
        channels,
        (low, high),
        f,
        psd,
        model,
        int(result.nfev),
        float(roughness),
        roughness_interval,
    )


# --------------------------------------------------------------------------- setup


DEFAULT_LIMITS = {"sag": 0.06, "stroke": 0.05, "tire_load": 1 / 3, "scales": (0.25, 4.0)}
"""Limits of :func:`optimise_setup`: largest static sag (m), stroke that 3 sigma of the
dynamic suspension travel must fit in (m), largest dynamic tire-load r.m.s. over static
load (1/3: a Gaussian tire load goes negative 0.13 % of the time, P(Z < -3)), and the range of
each scale."""


def static_sag(params=BAJA, gravity=GRAVITY):
    """Static compression of each suspension under the car's weight, m, shape (4,) FR, FL, RL, RR.

    From K z_s = -g m (as :func:`bajanb.fullcar.static_wheel_loads`), sag = -(body
    corner - wheel) at rest.

    Parameters
    ----------
    params : FullCarParameters, optional
    gravity : float, optional
        m/s^2.

    Returns
    -------
    ndarray, shape (4,)
        Static sag of the suspensions FR, FL, RL, RR in m (compression positive).

    Examples
    --------
    Front: (front tire load - wheel weight) / k2 (about 3.8 cm for Table 2's car):

    >>> sag = static_sag()
    >>> front = (static_wheel_loads()[0] - 9.72 * GRAVITY) / 14420.0
    >>> bool(abs(sag[0] / front - 1) < 1e-9)
    True
    """
    static_wheel_loads(params, gravity)  # checks params and gravity: a car that can stand
    M, _, K = matrices(params)
    weights = np.zeros(8)
    weights[[0, 1, 4, 5, 6, 7]] = -np.diag(M)[[0, 1, 4, 5, 6, 7]] * gravity
    with np.errstate(all="ignore"):
        sag = -(suspension_rows(params) @ np.linalg.solve(K, weights))
    if not np.all(np.isfinite(sag)):
        raise ValueError("params: the static sag is not finite (K is numerically singular)")
    return sag


def _quadratic(T, S):
    """Diagonal of T S T^H per frequency, real, shape (F, P), for T (F, P, 4) and S (F, 4, 4)."""
    return np.real(np.sum((T @ S) * np.conj(T), axis=-1))


class _RideModel:
    """Seat a_w, travel and tire-load r.m.s. of a car over several speeds (internal, fast)."""

    def __init__(self, road, speeds, params, points):
        self.params = params
        self.gd0 = roughness_coefficient(road)
        self.speeds = speeds
        self.grids = []
        for v in speeds:
            f = np.geomspace(ISO_BAND[0] * v, ISO_BAND[1] * v, points)
            S = wheel_input_spectrum(f, v, self.gd0, params.wheelbase)
            wk = np.abs(weighting_response(f, "Wk")) ** 2
            self.grids.append((f, S, wk))
        self.f = np.concatenate([g[0] for g in self.grids])
        self.evaluations = 0

    def metrics(self, scales):
        """(seat a_w per speed (S,), travel rms (S, 4), tire load rms / static (S, 4), sag (4,))."""
        car = scale_suspension(self.params, *scales)
        self.evaluations += 1
        H_all = receptance(self.f, car)
        rows = suspension_rows(car)
        kt, ct = tire_stiffness(car), tire_damping(car)
        static = static_wheel_loads(car)
        seat, travel, tire = [], [], []
        start = 0
        for f, S, wk in self.grids:
            H = H_all[start : start + f.size]
            start += f.size
            seat_psd = _quadratic(H[:, :1, :], S)[:, 0]
            seat.append(np.sqrt(np.trapezoid(seat_psd * (2 * np.pi * f) ** 4 * wk, f)))
            travel.append(np.sqrt(np.trapezoid(_quadratic(rows @ H, S), f, axis=0)))
            tires = kt + 1j * 2 * np.pi * f[:, None] * ct
            F = tires[:, :, None] * (np.eye(4) - H[:, 4:8, :])
            tire.append(np.sqrt(np.trapezoid(_quadratic(F, S), f, axis=0)) / static)
        return np.array(seat), np.array(travel), np.array(tire), static_sag(car)


@dataclass(frozen=True)
class SetupResult:
    """The setup :func:`optimise_setup` chose, its Pareto front and its time-domain check.

    Attributes
    ----------
    scales : dict of str to float
        The four suspension scales of :data:`SCALE_NAMES`, dimensionless.
    params : FullCarParameters
        The car with them.
    objective : str
    seat_aw : float
        Seat Wk r.m.s. over the speeds (root mean square of the per-speed values), m/s^2.
    seat_aw_per_speed : ndarray, shape (S,)
        m/s^2.
    tire_load_ratio : float
        Largest dynamic tire-load r.m.s. over static load, over wheels and speeds.
    travel_3sigma : float
        Largest 3 sigma suspension travel, m.
    sag : float
        Largest static sag, m.
    binding : tuple of str
        Limits met with equality (within 0.5 %) at the optimum.
    baseline : dict of str to float
        The same metrics for `params` unscaled.
    pareto_seat_aw, pareto_tire_load : ndarray, shape (P,)
        Pareto front: the best seat a_w (m/s^2) for each bound on the tire-load ratio.
    pareto_scales : ndarray, shape (P, 4)
    time_domain_seat_aw : ndarray, shape (S,) or None
        Seat a_w of :func:`bajanb.simulation.simulate` at each speed, m/s^2.
    time_domain_difference : float or None
        Largest relative difference, time against frequency domain.
    evaluations : int
        Model evaluations used.
    """

    scales: dict
    params: FullCarParameters
    objective: str
    speeds: tuple
    seat_aw: float
    seat_aw_per_speed: np.ndarray
    tire_load_ratio: float
    travel_3sigma: float
    sag: float
    binding: tuple
    baseline: dict
    pareto_seat_aw: np.ndarray
    pareto_tire_load: np.ndarray
    pareto_scales: np.ndarray
    time_domain_seat_aw: np.ndarray | None = None
    time_domain_difference: float | None = None
    evaluations: int = 0
    limits: dict = field(default_factory=dict)


def _check_limits(limits):
    merged = dict(DEFAULT_LIMITS)
    if limits is not None:
        if not isinstance(limits, dict):
            raise TypeError(f"limits must be a dict, got {type(limits).__name__}")
        for key in limits:
            if key not in DEFAULT_LIMITS:
                raise ValueError(f"limits: unknown key {key!r}; known: {', '.join(DEFAULT_LIMITS)}")
        merged.update(limits)
    for key in ("sag", "stroke", "tire_load"):
        _positive(f"limits[{key!r}]", merged[key])
    low, high = _band("limits['scales']", merged["scales"])
    merged["scales"] = (low, high)
    return merged


def seat_aw_time_domain(params, road, speed, duration=300.0, dt=1e-3, seed=0):
    """Seat Wk r.m.s. of :func:`bajanb.simulation.simulate` after the first 5 s, m/s^2.

    Parameters
    ----------
    params : FullCarParameters
    road : str or float
        Class or Gd(n0) in m^3.
    speed : float
        m/s.
    duration : float, optional
        s of Newmark, the first 5 s (start from rest) left out.
    dt : float, optional
        Time step, s.
    seed : int, optional
        Road seed.

    Returns
    -------
    float
        a_w of the seat (ISO 2631-1 Wk, 6.1), m/s^2.
    """
    duration = _real("duration (more than the 5 s left out)", duration, 5.0, above=True, unit="s")
    dt = _positive("dt", dt, unit="s")
    if duration - 5.0 < 16 * dt:
        raise ValueError(f"duration={duration!r} s leaves fewer than 16 steps of dt={dt!r} s")
    run = simulate(road, speed=speed, duration=duration, dt=dt, params=params, seed=seed)
    return rms(weight(run.a[:, 0], 1 / run.dt, "Wk")[run.t >= 5.0])


def optimise_setup(
    params,
    road,
    speeds,
    objective="seat_aw",
    limits=None,
    pareto_points=6,
    confirm=True,
    confirm_duration=300.0,
    confirm_dt=2e-3,
    points=300,
):
    """Choose the four suspension scales for comfort (or road holding) under limits.

    On the frequency-domain model (:mod:`bajanb.spectral`), SLSQP on the logarithms of
    the scales minimises `objective` subject to: largest static sag <= limits["sag"]
    (m); 3 sigma of each corner's dynamic travel <= limits["stroke"] (m) at every speed;
    each tire's dynamic load r.m.s. <= limits["tire_load"] times its static load at
    every speed; each scale in limits["scales"]. The Pareto front of comfort against
    road holding follows by the epsilon-constraint method: the best seat a_w for a
    sequence of tighter tire-load bounds down to the least achievable. The chosen
    point is then run in the time domain (:func:`bajanb.simulation.simulate`) at each
    speed.

    Parameters
    ----------
    params : FullCarParameters
        The starting car (scales 1).
    road : str or float
        Class or Gd(n0), m^3.
    speeds : float or sequence of float
        m/s; the time at each speed is taken as equal.
    objective : {"seat_aw", "tire_load"}, optional
        Seat Wk r.m.s. over the speeds (m/s^2), or the largest tire-load ratio.
    limits : dict, optional
        Any of the keys of :data:`DEFAULT_LIMITS`; the rest keep their defaults.
    pareto_points : int, optional
    confirm : bool, optional
        Run the time-domain check.
    confirm_duration : float, optional
        s of Newmark per speed for the check (300 s: the seat a_w of one road record
        scatters by about 3 % at 60 s to 120 s, about 1 % at 300 s).
    confirm_dt : float, optional
        Newmark time step of the check, s (2 ms changes the seat a_w by about 0.02 %
        against 1 ms).
    points : int, optional
        Log-spaced frequencies per speed of the model (300 keeps the seat a_w, travel
        and tire-load r.m.s. within 1e-4 of :func:`bajanb.spectral.spectral_response`
        at 8000 points, for scales 0.25 to 4).

    Returns
    -------
    SetupResult

    Raises
    ------
    ValueError
        When no setup within the scale range meets the limits; the message names
        the limit that binds.
    bajanb.ConvergenceError
        When SLSQP does not converge to the comfort or the road-holding optimum. A
        Pareto point whose solve fails is left out of the front.

    Examples
    --------
    >>> best = optimise_setup(BAJA, "C", [10.0], pareto_points=3, confirm=False)
    >>> bool(best.seat_aw < best.baseline["seat_aw"]), bool(best.tire_load_ratio <= 1 / 3 + 1e-6)
    (True, True)
    """
    if not isinstance(params, FullCarParameters):
        raise TypeError(f"params must be a FullCarParameters, got {type(params).__name__}")
    roughness_coefficient(road)
    speeds = np.atleast_1d(_array("speeds", speeds))
    if speeds.ndim != 1:
        raise ValueError(f"speeds must be a speed or a 1-D sequence of speeds, got {speeds.shape}")
    speeds = tuple(_real(f"speeds[{i}]", v, 1e-3, 1e3, unit="m/s") for i, v in enumerate(speeds))
    if not speeds:
        raise ValueError("speeds must hold at least one speed in m/s")
    if objective not in ("seat_aw", "tire_load"):
        raise ValueError(f"objective must be 'seat_aw' or 'tire_load', got {objective!r}")
    limits = _check_limits(limits)
    pareto_points = _whole("pareto_points", pareto_points, 2, 1000)
    points = _whole("points", points, 8, 10**6)
    if not isinstance(confirm, (bool, np.bool_)):
        raise TypeError(f"confirm must be a bool, got {type(confirm).__name__}")
    if confirm:
        confirm_duration = _real("confirm_duration", confirm_duration, 5.0, above=True, unit="s")
        confirm_dt = _positive("confirm_dt", confirm_dt, unit="s")
    model = _RideModel(road, speeds, params, points)
    lower, upper = np.log(limits["scales"][0]), np.log(limits["scales"][1])
    bounds = [(lower, upper)] * 4
    cache = {}

    def evaluate(x):
        key = tuple(np.round(x, 14))
        if key not in cache:
            cache[key] = model.metrics(np.exp(x))
        return cache[key]

    def margins(x, tire_bound=None):
        seat, travel, tire, sag = evaluate(x)
        tire_bound = limits["tire_load"] if tire_bound is None else tire_bound
        return np.concatenate(
            [
                1 - sag / limits["sag"],
                (1 - 3 * travel / limits["stroke"]).ravel(),
                (1 - tire / tire_bound).ravel(),
            ]
        )

    def comfort(x):
        return float(np.sqrt(np.mean(evaluate(x)[0] ** 2)))

    def holding(x):
        return float(evaluate(x)[2].max())

    def solve(fun, x0, tire_bound=None):
        return scipy.optimize.minimize(
            fun,
            x0,
            method="SLSQP",
            bounds=bounds,
            constraints=[{"type": "ineq", "fun": lambda x: margins(x, tire_bound)}],
            options={"maxiter": 200, "ftol": 1e-10},
        )

    start = np.zeros(4)
    # feasibility first: maximise the smallest margin
    feasible = scipy.optimize.minimize(
        lambda y: -y[4],
        np.r_[start, min(margins(start).min(), 0.0)],
        method="SLSQP",
        bounds=bounds + [(None, 1.0)],
        constraints=[{"type": "ineq", "fun": lambda y: margins(y[:4]) - y[4]}],
        options={"maxiter": 200},
    )
    x_feasible = feasible.x[:4]
    if margins(x_feasible).min() < -1e-6:
        _raise_binding(margins(x_feasible), speeds, limits, evaluate(x_feasible))
    # road holding at its best (the Pareto front's end)
    best_holding = scipy.optimize.minimize(
        lambda y: y[4],
        np.r_[x_feasible, holding(x_feasible)],
        method="SLSQP",
        bounds=bounds + [(1e-6, None)],
        constraints=[
            {"type": "ineq", "fun": lambda y: margins(y[:4])},
            {"type": "ineq", "fun": lambda y: y[4] - evaluate(y[:4])[2].ravel()},
        ],
        options={"maxiter": 200, "ftol": 1e-10},
    )
    x_holding = best_holding.x[:4]
    comfort_best = solve(comfort, x_feasible)
    x_comfort = comfort_best.x
    for name, solution, x in (
        ("comfort", comfort_best, x_comfort),
        ("road-holding", best_holding, x_holding),
    ):
        if not solution.success or margins(x).min() < -1e-6:
            raise ConvergenceError(
                f"optimise_setup: the {name} optimum did not converge ({solution.message}); "
                "no setup is returned"
            )
    # Pareto front: epsilon constraint on the tire-load ratio
    top, bottom = holding(x_comfort), holding(x_holding)
    front_x, front_seat, front_tire = [x_comfort], [comfort(x_comfort)], [top]
    x = x_comfort
    for bound in np.linspace(top, bottom, pareto_points)[1:]:
        step = solve(comfort, x, tire_bound=bound * (1 + 1e-9))
        if margins(step.x, bound * (1 + 1e-6)).min() >= -1e-6:
            x = step.x
            front_x.append(x)
            front_seat.append(comfort(x))
            front_tire.append(holding(x))
    chosen = x_comfort if objective == "seat_aw" else x_holding
    seat, travel, tire, sag = evaluate(chosen)
    m = margins(chosen)
    names = ["sag"] * 4 + ["stroke"] * travel.size + ["tire_load"] * tire.size
    binding = tuple(sorted({n for n, v in zip(names, m, strict=True) if v < 5e-3}))
    b_seat, b_travel, b_tire, b_sag = evaluate(np.zeros(4))
    baseline = {
        "seat_aw": float(np.sqrt(np.mean(b_seat**2))),
        "tire_load_ratio": float(b_tire.max()),
        "travel_3sigma": float(3 * b_travel.max()),
        "sag": float(b_sag.max()),
    }
    scales = {n: float(v) for n, v in zip(SCALE_NAMES, np.exp(chosen), strict=True)}
    car = scale_suspension(params, **scales)
    time_aw = difference = None
    if confirm:
        time_aw = np.array(
            [seat_aw_time_domain(car, road, v, confirm_duration, confirm_dt) for v in speeds]
        )
        difference = float(np.abs(time_aw / seat - 1).max())
    order = np.argsort(front_tire)
    return SetupResult(
        scales,
        car,
        objective,
        speeds,
        float(np.sqrt(np.mean(seat**2))),
        seat,
        float(tire.max()),
        float(3 * travel.max()),
        float(sag.max()),
        binding,
        baseline,
        np.array(front_seat)[order],
        np.array(front_tire)[order],
        np.exp(np.array(front_x))[order],
        time_aw,
        difference,
        model.evaluations,
        limits,
    )


def _raise_binding(margin, speeds, limits, metrics):
    seat, travel, tire, sag = metrics
    parts = {
        "sag": (
            margin[:4].min(),
            f"static sag {sag.max():.4g} m > limits['sag'] = {limits['sag']:.4g} m",
        ),
        "stroke": (
            margin[4 : 4 + travel.size].min(),
            f"3 sigma travel {3 * travel.max():.4g} m"
            f" > limits['stroke'] = {limits['stroke']:.4g} m",
        ),
        "tire_load": (
            margin[4 + travel.size :].min(),
            f"tire-load ratio {tire.max():.4g} > limits['tire_load'] = {limits['tire_load']:.4g}",
        ),
    }
    violated = [text for value, text in parts.values() if value < -1e-6]
    low, high = limits["scales"]
    raise ValueError(
        f"no setup with scales in [{low:g}, {high:g}] meets the limits; at the closest "
        f"setup the binding limit(s): {'; '.join(violated)}"
    )
