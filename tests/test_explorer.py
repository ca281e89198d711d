"""The explorer's pure function (notebook 07's sliders call it)."""

import numpy as np
import pytest

from bajanb import BAJA
from bajanb.explorer import readout, scaled_suspension, seat_response


def test_seat_response_contents():
    r = seat_response("H", 36.0)
    assert r.t.shape == r.seat_acceleration.shape == (20000,)
    assert r.speed == pytest.approx(10.0)
    steady = r.t >= 2.0
    assert r.seat_rms == pytest.approx(np.sqrt(np.mean(r.seat_acceleration[steady] ** 2)))
    assert r.wheel_rms > 3 * r.seat_rms  # the suspension attenuates
    # Parseval: the PSD integrates to the mean square (Welch, Hann window, minus the mean)
    df = r.f[1] - r.f[0]
    assert np.sum(r.psd) * df == pytest.approx(r.seat_rms**2, rel=0.05)
    assert "seat 36.8" in readout(r) or "seat 36.9" in readout(r)


def test_sliders_act_as_physics_says():
    base = seat_response("E", 36.0)
    assert seat_response("F", 36.0).seat_rms == pytest.approx(2 * base.seat_rms, rel=1e-9)
    assert seat_response("E", 72.0).seat_rms > base.seat_rms
    soft = seat_response("E", 36.0, damping_scale=0.5)
    peak = (base.f > 1.5) & (base.f < 4)
    assert soft.psd[peak].max() > base.psd[peak].max()
    assert seat_response("E", 36.0, stiffness_scale=2.0).seat_rms != base.seat_rms


def test_scaled_suspension():
    p = scaled_suspension(BAJA, 2.0, 0.5)
    assert p.front_suspension_stiffness == 2 * BAJA.front_suspension_stiffness
    assert p.rear_suspension_stiffness == 2 * BAJA.rear_suspension_stiffness
    assert p.front_suspension_damping == 0.5 * BAJA.front_suspension_damping
    assert p.rear_suspension_damping == 0.5 * BAJA.rear_suspension_damping
    assert p.front_tire_stiffness == BAJA.front_tire_stiffness


def test_bad_input():
    with pytest.raises(ValueError, match="stiffness_scale"):
        scaled_suspension(stiffness_scale=0.0)
    with pytest.raises(ValueError, match="damping_scale"):
        scaled_suspension(damping_scale=float("nan"))
    with pytest.raises(ValueError, match="speed_kmh"):
        seat_response("H", -5.0)
    with pytest.raises(ValueError, match="settle"):
        seat_response("H", 36.0, duration=2.0, settle=3.0)
    with pytest.raises(ValueError, match="road_class"):
        seat_response("I", 36.0)
