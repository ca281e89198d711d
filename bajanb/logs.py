"""Logged runs: read a logger's CSV, write one, and evaluate its seat channel per ISO 2631-1.

* :func:`read_log` reads a logger's CSV into a :class:`Log` (time in s, named channels in
  SI units, :data:`UNITS`); :func:`write_log` writes one back;
* :func:`ride_report` evaluates a measured seat signal per ISO 2631-1 (clause 6, Annexes B,
  C) as a :class:`RideReport`.

A data log here, not the log obstacle of :class:`bajanb.obstacles.LogObstacle`. The other
modules of the measured-data chain (notebook 13), each importing this one:
:mod:`bajanb.roughness` (the road's roughness from a profile or an acceleration, and the
synthetic logs with a known answer), :mod:`bajanb.identification` (the suspension's stiffness
and damping from a log) and :mod:`bajanb.setup_optimisation` (a suspension setup under
limits). :mod:`bajanb.measured` re-exports all four. The argument checks those modules share
are at the end of this one.

Public functions import only numpy and scipy, but :func:`read_log`, which parses with pandas
(a dependency of the package, imported when read_log is called).
"""

from __future__ import annotations

import csv
import io
import math
import os
import pathlib
import warnings
from dataclasses import dataclass, replace

import numpy as np

from .comfort import (
    comfort_reaction,
    crest_factor,
    exposure_vdv,
    health_guidance,
    mtvv,
    rms,
    vdv,
    weight,
)
from .fullcar import GRAVITY
from .road import MAX_SAMPLES, _array, _real, _whole
from .simulation import dof_index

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
"""Units :func:`~bajanb.logs.read_log` converts to SI, with their factors."""


MAX_NAN_RUN = 10
"""Longest run of missing samples :func:`~bajanb.logs.read_log` interpolates."""

UNEVEN_TOLERANCE = 0.01
"""Largest relative deviation of a time step from the mean step that
:func:`~bajanb.logs.read_log` resamples."""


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


@dataclass(frozen=True)
class _Table:
    """A log's table as read, before any check: where each row came from, for the errors."""

    label: str  # the file's name, or "DataFrame"
    noun: str  # "line" (of the file) or "row" (of the DataFrame, 1-based)
    header: list  # column names, stripped
    frame: object  # the pandas.DataFrame, one row per data line
    numbers: np.ndarray  # line (or row) number of each row of `frame`


def _data_lines(text, comment):
    """1-based numbers of a CSV text's lines that are not blank once comments are cut."""
    lines = text.splitlines()
    if comment is None:
        numbers = [number for number, line in enumerate(lines, start=1) if line.strip()]
    else:
        numbers = [
            number
            for number, line in enumerate(lines, start=1)
            if line.split(comment, 1)[0].strip()
        ]
    return numbers, lines


def _field_counts(text, rows, delimiter):
    """Fields in each of `rows` (lines of `text`): the delimiters counted, or csv's reader.

    Without a quote (or NUL) in the text a field never holds the delimiter, and the count
    is exactly csv's; otherwise csv.reader parses the rows.
    """
    if '"' in text or "\0" in text:
        return [len(row) for row in csv.reader(rows, delimiter=delimiter)]
    return [row.count(delimiter) + 1 for row in rows]


def _read_table(source, comment, delimiter, decimal, encoding):
    """Step 1 of read_log: the file (through pandas.read_csv) or the DataFrame as a _Table."""
    import pandas

    if isinstance(source, pandas.DataFrame):
        header = [str(name).strip() for name in source.columns]
        frame = source.set_axis(header, axis=1).reset_index(drop=True)
        return _Table("DataFrame", "row", header, frame, np.arange(1, len(frame) + 1))
    label = os.path.basename(os.fspath(source))
    with open(source, encoding=encoding, newline="") as handle:
        text = handle.read()
    numbers, lines = _data_lines(text, comment)
    if not numbers:
        raise ValueError(f"{label}, line 1: the file is empty (a header is needed)")
    fields = _field_counts(text, [lines[n - 1] for n in numbers], delimiter)
    for number, count in zip(numbers[1:], fields[1:], strict=True):
        if count != fields[0]:
            first = lines[numbers[0] - 1].lstrip()[:1]
            hint = f" (is line 1 a comment? pass comment={first!r})" if first in "#;%/!" else ""
            raise ValueError(
                f"{label}, line {number}: {count} fields, the header has {fields[0]}{hint}"
            )
    frame = pandas.read_csv(
        io.StringIO(text), sep=delimiter, decimal=decimal, comment=comment,
        na_values=["", "nan", "NaN", "NAN"], keep_default_na=False, skipinitialspace=True,
    )  # fmt: skip
    header = [str(name).strip() for name in frame.columns]
    return _Table(label, "line", header, frame.set_axis(header, axis=1), np.array(numbers[1:]))


def _number_column(table, name, decimal):
    """Step 2: one column as floats ('' and 'nan' missing), an error naming text in it."""
    import pandas

    column = table.frame[name]
    if pandas.api.types.is_numeric_dtype(column) and not pandas.api.types.is_bool_dtype(column):
        return column.to_numpy(dtype=float)
    text = column.astype(str).str.strip()
    missing = text.str.lower().isin(["", "nan", "none", "<na>"]) | column.isna().to_numpy()
    values = pandas.to_numeric(text.str.replace(decimal, ".", regex=False), errors="coerce")
    values = values.to_numpy(dtype=float)
    bad = np.flatnonzero(~missing.to_numpy() & ~np.isfinite(values))
    if bad.size:
        j = int(bad[0])
        raise ValueError(
            f"{table.label}, {table.noun} {table.numbers[j]}, column "
            f"{table.header.index(name) + 1} ({name!r}): {column.iloc[j]!r} is not a number"
        )
    return np.where(missing.to_numpy(), np.nan, values)


def _columns(table, time, channels, units, offsets, decimal):
    """Step 2: the time column and the channels as an array (rows, 1 + channels) in SI."""
    place = "line 1" if table.noun == "line" else "columns"
    wanted = [n for n in table.header if n != time] if channels is None else list(channels)
    for name in [time, *wanted]:
        if not isinstance(name, str) or name not in table.header:
            raise ValueError(
                f"{table.label}, {place}: no column {name!r}; the header has "
                f"{', '.join(table.header)}"
            )
    for option, given in (("units", units), ("offsets", offsets)):
        for name in given:
            if name not in [time, *wanted]:
                raise ValueError(f"{option}[{name!r}]: no such column among {time}, {wanted}")
    data = np.column_stack([_number_column(table, name, decimal) for name in [time, *wanted]])
    shift = [_offset(n, offsets[n]) if n in offsets else 0.0 for n in [time, *wanted]]
    factors = [_unit_factor(n, units[n]) if n in units else 1.0 for n in [time, *wanted]]
    return wanted, (data.reshape(-1, len(factors)) - shift) * factors


def _offset(name, offset):
    return _real(f"offsets[{name!r}]", offset, unit="(the column's unit)")


def _where(table, j, name):
    column = table.header.index(name) + 1
    return f"{table.label}, {table.noun} {table.numbers[j]}, column {column} ({name!r})"


def _time_steps(table, t, time):
    """Step 3: refuse missing or non-increasing time, and fewer than 2 s."""
    if t.size and np.isnan(t).any():
        raise ValueError(f"{_where(table, np.flatnonzero(np.isnan(t))[0], time)}: time is missing")
    steps = np.diff(t)
    if np.any(steps <= 0):
        j = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise ValueError(
            f"{_where(table, j, time)}: time {t[j]:g} s does not increase (the "
            f"{table.noun} before has {t[j - 1]:g} s)"
        )
    duration = t[-1] - t[0] if t.size > 1 else 0.0
    if t.size < 2 or duration < 2.0:
        raise ValueError(
            f"{table.label}: {duration:g} s of data in {t.size} {table.noun}(s); at least 2 s "
            "are needed"
        )
    return steps


def _dropped_rows(table, data, time):
    """Step 4: a time gap of k whole steps (2 <= k <= MAX_NAN_RUN + 1) is k - 1 dropped rows.

    The rows are put back as missing samples (time on the step, channels NaN, to be
    interpolated), with a warning that says where; the numbers of the rows put back are the
    line after the gap, for later errors. Returns the table's numbers and the data.
    """
    t = data[:, 0]
    steps = _time_steps(table, t, time)
    step = float(np.median(steps))
    whole = np.round(steps / step)
    on_steps = (whole >= 2) & (np.abs(steps / (whole * step) - 1) <= UNEVEN_TOLERANCE)
    if np.any(on_steps & (whole > MAX_NAN_RUN + 1)):
        j = int(np.flatnonzero(on_steps & (whole > MAX_NAN_RUN + 1))[0])
        raise ValueError(
            f"{_where(table, j + 1, time)}: time jumps {whole[j]:.0f} steps of {step:.6g} s "
            f"after {t[j]:g} s, {whole[j] - 1:.0f} missing values in a row (at most "
            f"{MAX_NAN_RUN} are interpolated)"
        )
    gaps = np.flatnonzero(on_steps)
    if gaps.size == 0:
        return table.numbers, data, np.zeros(t.size, dtype=bool)
    missing = (whole[gaps] - 1).astype(int)
    where = ", ".join(
        f"{table.noun} {table.numbers[j + 1]} ({m} row(s) after {t[j]:g} s)"
        for j, m in zip(gaps[:5], missing[:5], strict=False)
    )
    more = f" and {gaps.size - 5} more gaps" if gaps.size > 5 else ""
    warnings.warn(
        f"{table.label}: {int(missing.sum())} dropped row(s) filled as missing samples, before "
        f"{where}{more}",
        stacklevel=3,
    )
    rows = np.repeat(gaps + 1, missing)
    filler = np.full((rows.size, data.shape[1]), np.nan)
    filler[:, 0] = np.concatenate(
        [t[j] + step * np.arange(1, m + 1) for j, m in zip(gaps, missing, strict=True)]
    )
    dropped = np.insert(np.zeros(t.size, dtype=bool), rows, True)
    numbers = np.insert(table.numbers, rows, table.numbers[rows])
    return numbers, np.insert(data, rows, filler, 0), dropped


def _even_time(table, t, time):
    """Step 5: the mean step, refusing a spread beyond UNEVEN_TOLERANCE; and the deviation."""
    steps = _time_steps(table, t, time)
    mean_step = (t[-1] - t[0]) / (t.size - 1)
    deviation = np.abs(steps / mean_step - 1)
    if deviation.max() > UNEVEN_TOLERANCE:
        j = int(np.argmax(deviation)) + 1
        raise ValueError(
            f"{_where(table, j, time)}: the time step {steps[j - 1]:.6g} s is "
            f"{100 * deviation[j - 1]:.3g} % off the mean step {mean_step:.6g} s (at most 1 % "
            "is resampled)"
        )
    return mean_step, deviation.max()


def _fill_missing(table, t, values, name, dropped):
    """Step 6: interpolate a channel's runs of at most MAX_NAN_RUN missing samples.

    The warning counts the missing values of the file, not the `dropped` rows put back
    (:func:`_dropped_rows` warned of those).
    """
    runs = _nan_runs(values)
    if not runs:
        return values
    column = f"column {table.header.index(name) + 1} ({name!r})"
    start, stop = max(runs, key=lambda r: r[1] - r[0])
    if stop - start > MAX_NAN_RUN:
        raise ValueError(
            f"{table.label}, {table.noun}s {table.numbers[start]} to {table.numbers[stop - 1]}, "
            f"{column}: {stop - start} missing values in a row (at most {MAX_NAN_RUN} are "
            "interpolated)"
        )
    good = ~np.isnan(values)
    if not good.any():
        raise ValueError(f"{table.label}, {column}: no values")
    if np.any(~good & ~dropped):
        warnings.warn(
            f"{table.label}, {column}: interpolated {int((~good & ~dropped).sum())} missing "
            "value(s)",
            stacklevel=3,
        )
    return np.interp(t, t[good], values[good])


def read_log(
    source,
    time="t",
    channels=None,
    units=None,
    offsets=None,
    comment=None,
    delimiter=",",
    decimal=".",
    encoding="utf-8",
):
    """Read a logger's CSV file (or a pandas DataFrame) into a Log, in SI units.

    The file is parsed by ``pandas.read_csv`` (its ``comment``, ``sep`` and ``decimal`` are
    the options of the same names here): a header row of column names, one time
    column and named channels, fields split at `delimiter`, decimals marked by `decimal`
    (``delimiter=";", decimal=","`` reads a pt-BR spreadsheet export), lines starting with
    `comment` skipped anywhere, above the header too. Each value becomes
    ``(value - offsets[name]) * units[name]`` in SI.

    Empty fields and ``nan`` are missing samples: a run of at most 10 is interpolated
    linearly in time (with a warning that says how many). A time gap of k whole steps
    (2 <= k <= 11) is k - 1 dropped rows: they are put back as missing samples, with a
    warning that says where. Time steps within 1 % of the mean step are resampled to the
    mean rate (linear interpolation); a larger spread is an error.

    Parameters
    ----------
    source : str, os.PathLike or pandas.DataFrame
        The CSV file, or a table already read (its columns are the header; its errors
        count rows from 1).
    time : str, optional
        Name of the time column (s, or as `units` says).
    channels : sequence of str or None, optional
        Columns to keep; all but the time column by default.
    units : dict of str to str or float, optional
        Unit of a column (``"g"``, ``"mm"``, ``"km/h"``, ``"ms"``, ... see :data:`UNITS`) or
        the factor that takes it to SI; SI is assumed for the others.
    offsets : dict of str to float, optional
        A column's zero, in the column's own unit, subtracted before the unit's factor:
        ``offsets={"seat_az": 1.0}, units={"seat_az": "g"}`` removes the 1 g a vertical
        accelerometer reads at rest. Zero for the others.
    comment : str or None, optional
        One character that starts a comment (the rest of its line is skipped).
    delimiter : str, optional
        Field separator, ``","`` by default.
    decimal : str, optional
        Decimal mark, ``"."`` by default.
    encoding : str, optional
        Text encoding of the file (``"utf-8"``, ``"latin-1"``, ...).

    Returns
    -------
    Log

    Raises
    ------
    ValueError
        Naming the file, line and column (for a DataFrame, the row and column): a missing
        column, text in a number field, a line with another number of fields than the
        header, time that does not increase, uneven sampling, fewer than 2 s of data, a run
        of more than 10 missing samples.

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

    A pt-BR export, with a comment above the header and the accelerometer's 1 g:

    >>> rows = ["# logger 7", "t;az"] + [f"{j / 100:.2f};1,5".replace(".", ",")
    ...                                  for j in range(300)]
    >>> _ = (folder / "br.csv").write_text("\\n".join(rows))
    >>> log = read_log(folder / "br.csv", comment="#", delimiter=";", decimal=",",
    ...                units={"az": "g"}, offsets={"az": 1.0})
    >>> float(log.channels["az"][0])  # 0.5 g
    4.903325
    """
    options = _read_options(source, time, comment, delimiter, decimal, encoding)
    units, offsets = _mapping("units", units), _mapping("offsets", offsets)
    table = _read_table(*options)
    wanted, data = _columns(table, time, channels, units, offsets, decimal)
    numbers, data, dropped = _dropped_rows(table, data, time)
    table = replace(table, numbers=numbers)
    t = data[:, 0]
    mean_step, deviation = _even_time(table, t, time)
    out = {}
    for k, name in enumerate(wanted, start=1):
        out[name] = _fill_missing(table, t, data[:, k], name, dropped)
    even = t[0] + np.arange(t.size) * mean_step
    if deviation > 1e-9:
        out = {name: np.interp(even, t, values) for name, values in out.items()}
    source = "DataFrame" if table.noun == "row" else os.fspath(source)
    return Log(even, float(1.0 / mean_step), out, source)


def _mapping(name, value):
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise TypeError(f"{name} must be a dict of column name to value, got {value!r:.60}")
    return dict(value)


def _read_options(source, time, comment, delimiter, decimal, encoding):
    """Check read_log's options; returns them in _read_table's order."""
    import pandas

    if not isinstance(source, (str, os.PathLike, pandas.DataFrame)):
        raise TypeError(
            f"source must be a str, a path or a pandas.DataFrame, got {type(source).__name__}"
        )
    if not isinstance(time, str):
        raise TypeError(f"time must be a column name (str), got {type(time).__name__}")
    for name, value, allow_none in (
        ("comment", comment, True),
        ("delimiter", delimiter, False),
        ("decimal", decimal, False),
    ):
        if not (value is None and allow_none) and not (isinstance(value, str) and len(value) == 1):
            raise ValueError(f"{name} must be one character, got {value!r}")
    if delimiter == decimal:
        raise ValueError(f"delimiter and decimal must differ, both are {delimiter!r}")
    if not isinstance(encoding, str):
        raise TypeError(f"encoding must be a str, got {type(encoding).__name__}")
    return source, comment, delimiter, decimal, encoding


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
    return pathlib.Path(path)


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
    A steady 1 m/s^2 sine at 6.3 Hz (abs(Wk) = 1.054, Table 3) on the seat:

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


# --------------------------------------------------------------------------- argument checks
# Shared by bajanb.roughness, bajanb.identification and bajanb.setup_optimisation: road's
# _real and _array (the common checks of every public function), with the bounds these
# modules need.


def _signal(name, x, minimum=16):
    """A 1-D finite real signal of at least `minimum` samples, as floats."""
    x = _array(name, x, shape=("T",))
    if x.size < minimum:
        raise ValueError(f"{name} must be 1-D with at least {minimum} samples, got {x.shape}")
    return x


def _positive(name, value, high=math.inf, unit=""):
    """A finite real number > 0 (and <= high) as a float; numpy scalars pass, bools do not."""
    return _real(name, value, 0.0, high, above=True, unit=unit)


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
