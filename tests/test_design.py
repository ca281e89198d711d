"""Suspension design sweep (frequency domain) and its time-domain check."""

import numpy as np
import pytest

from bajanb import BAJA, simulate, static_wheel_loads
from bajanb.comfort import rms, weight
from bajanb.design import ride_metrics, scale_suspension, sweep


def test_scale_suspension_axles():
    car = scale_suspension(BAJA, front_stiffness=2.0, rear_damping=0.5)
    assert car.front_suspension_stiffness == 2 * BAJA.front_suspension_stiffness
    assert car.rear_suspension_stiffness == BAJA.rear_suspension_stiffness
    assert car.rear_suspension_damping == 0.5 * BAJA.rear_suspension_damping
    assert car.front_suspension_damping == BAJA.front_suspension_damping
    with pytest.raises(ValueError, match="rear_damping"):
        scale_suspension(rear_damping=0.0)


def test_classic_trade_offs():
    scales = [0.5, 1.0, 2.0]
    r = sweep("D", 10.0, scales, scales)
    # more damping: less suspension travel at any stiffness
    assert np.all(np.diff(r["suspension_travel_rms"], axis=1) < 0)
    # softer springs with Table 2's damping: a more comfortable seat
    assert np.all(np.diff(r["seat_weighted_rms"][:, 1]) > 0)
    # heavy damping costs road holding
    assert np.all(np.diff(r["tire_load_ratio"][:, 1:], axis=1) > 0)


def test_sweep_checked_in_the_time_domain():
    car = scale_suspension(BAJA, 0.5, 0.5, 1.5, 1.5)
    metrics = ride_metrics("D", 10.0, car)
    run = simulate("D", speed=10.0, duration=300.0, dt=1e-3, params=car, seed=3)
    steady = run.t > 5
    seat = rms(weight(run.a[:, 0], 1000.0, "Wk")[steady])
    travel = np.sqrt(np.mean(run.suspension_travel[steady] ** 2, axis=0)).max()
    tire = np.sqrt(np.mean((run.tire_force[steady] - static_wheel_loads(car)) ** 2, axis=0))
    assert metrics.seat_weighted_rms == pytest.approx(seat, rel=0.05)
    assert metrics.suspension_travel_rms == pytest.approx(travel, rel=0.05)
    assert metrics.tire_load_ratio == pytest.approx(
        (tire / static_wheel_loads(car)).max(), rel=0.05
    )


def test_bad_axle():
    with pytest.raises(ValueError, match="axle"):
        sweep("D", 10.0, [1.0], [1.0], axle="middle")
