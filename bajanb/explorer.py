"""The interactive explorer's model: one pure function per slider update.

:func:`seat_response` does all the computing (pytest tests it, a benchmark times
it); :func:`show_seat_response` draws it and prints the readout, and is what
``ipywidgets.interact`` calls in notebook 07.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.signal

from .design import scale_suspension
from .fullcar import BAJA, FullCarParameters
from .simulation import simulate


@dataclass(frozen=True)
class SeatResponse:
    """Seat acceleration for one setting of the explorer's sliders.

    Attributes
    ----------
    t : ndarray, shape (T,)
        Time in s.
    seat_acceleration : ndarray, shape (T,)
        Seat vertical acceleration z1'' in m/s^2.
    f : ndarray, shape (F,)
        Frequencies of the PSD in Hz.
    psd : ndarray, shape (F,)
        Welch PSD of the seat acceleration after the settling time, (m/s^2)^2/Hz.
    seat_rms, body_rms, wheel_rms : float
        RMS accelerations of the seat, the body and the front-left wheel after
        the settling time, m/s^2.
    params : FullCarParameters
        The car after scaling.
    speed : float
        m/s.
    """

    t: np.ndarray
    seat_acceleration: np.ndarray
    f: np.ndarray
    psd: np.ndarray
    seat_rms: float
    body_rms: float
    wheel_rms: float
    params: FullCarParameters
    speed: float


def scaled_suspension(params=BAJA, stiffness_scale=1.0, damping_scale=1.0):
    """Table 2's car with front and rear suspension stiffness and damping scaled alike.

    Parameters
    ----------
    params : FullCarParameters, optional
    stiffness_scale, damping_scale : float, optional
        Factors on k2..k5 and on c2..c5 (dimensionless, > 0).

    Returns
    -------
    FullCarParameters

    Examples
    --------
    >>> scaled_suspension(stiffness_scale=2.0).front_suspension_stiffness
    28840.0
    """
    for name, value in (("stiffness_scale", stiffness_scale), ("damping_scale", damping_scale)):
        if not np.isfinite(value) or value <= 0:
            raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    return scale_suspension(params, stiffness_scale, stiffness_scale, damping_scale, damping_scale)


def seat_response(
    road_class="H",
    speed_kmh=36.0,
    stiffness_scale=1.0,
    damping_scale=1.0,
    duration=20.0,
    dt=1e-3,
    seed=0,
    settle=2.0,
):
    """Simulate the car and summarise the seat's acceleration.

    Parameters
    ----------
    road_class : str or float, optional
        ISO 8608 class "A".."H" or Gd(n0) in m^3.
    speed_kmh : float, optional
        Vehicle speed in km/h.
    stiffness_scale, damping_scale : float, optional
        Factors on the suspension stiffness k2..k5 and damping c2..c5.
    duration : float, optional
        Simulated time in s.
    dt : float, optional
        Time step in s.
    seed : int, optional
        Road seed (fixed, so a slider changes one thing at a time).
    settle : float, optional
        Start-up time in s left out of the RMS values and the PSD (the car starts
        at rest on a road that does not).

    Returns
    -------
    SeatResponse

    Examples
    --------
    A rougher road class is 4 times the PSD, so twice the RMS (a linear model):

    >>> c, d = seat_response("C"), seat_response("D")
    >>> round(d.seat_rms / c.seat_rms, 6)
    2.0
    """
    speed_kmh = float(speed_kmh)
    if not np.isfinite(speed_kmh) or speed_kmh <= 0:
        raise ValueError(f"speed_kmh must be finite and > 0, got {speed_kmh!r}")
    if not 0 <= settle < duration:
        raise ValueError(f"settle must be in [0, duration), got {settle!r}")
    params = scaled_suspension(BAJA, stiffness_scale, damping_scale)
    speed = speed_kmh / 3.6
    result = simulate(road_class, speed, duration, dt, params, seed)
    steady = result.t >= settle
    a = result.a[steady]
    f, psd = scipy.signal.welch(a[:, 0], fs=1.0 / dt, nperseg=min(4096, a.shape[0]))
    rms = np.sqrt(np.mean(a**2, axis=0))
    return SeatResponse(
        result.t, result.a[:, 0], f, psd, float(rms[0]), float(rms[1]), float(rms[5]), params, speed
    )


def readout(response):
    """One line of text with the RMS values of a :class:`SeatResponse`."""
    return (
        f"RMS acceleration: seat {response.seat_rms:.3f} m/s^2, body {response.body_rms:.3f} "
        f"m/s^2, front-left wheel {response.wheel_rms:.3f} m/s^2 "
        f"(wheel/seat {response.wheel_rms / response.seat_rms:.2f})"
    )


def show_seat_response(road_class="H", speed_kmh=36.0, stiffness_scale=1.0, damping_scale=1.0):
    """Plot seat acceleration against time and its PSD, and print the RMS readout.

    The function behind notebook 07's sliders (needs matplotlib). It returns
    nothing, so ``interact`` shows only the figure and the readout.
    """
    import matplotlib.pyplot as plt

    response = seat_response(road_class, speed_kmh, stiffness_scale, damping_scale)
    fig, (ax_time, ax_psd) = plt.subplots(1, 2, figsize=(11, 3.6))
    ax_time.plot(response.t, response.seat_acceleration, lw=0.6)
    ax_time.set(
        xlabel="t (s)",
        ylabel="seat acceleration (m/s$^2$)",
        title=f"class {road_class}, {speed_kmh:g} km/h",
    )
    ax_psd.loglog(response.f[1:], response.psd[1:])
    ax_psd.set(
        xlabel="f (Hz)",
        ylabel="PSD ((m/s$^2$)$^2$/Hz)",
        xlim=(0.2, 100),
        title=f"k x {stiffness_scale:g}, c x {damping_scale:g}",
    )
    ax_psd.set_ylim(response.psd.max() * 1e-6, response.psd.max() * 10)
    ax_psd.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    plt.show()
    print(readout(response))
