"""The whole routine: road -> full car -> Newmark."""

import dataclasses

import numpy as np
import pytest

from bajanb import BAJA, DOF_NAMES, dof_index, simulate
from bajanb.fullcar import matrices, road_forces
from bajanb.integration import newmark
from bajanb.road import wheel_inputs


def test_result_shapes_and_dof_by_name():
    r = simulate("E", speed=8.0, duration=4.0, dt=1e-3, seed=3)
    assert r.t.shape == (4000,)
    for x in (r.u, r.v, r.a):
        assert x.shape == (4000, 8)
    assert r.z.shape == r.z_rate.shape == (4000, 4)
    assert r.dof_names == DOF_NAMES
    seat = r.dof("seat")
    assert np.array_equal(seat.u, r.u[:, 0]) and np.array_equal(seat.a, r.a[:, 0])
    assert np.array_equal(r.dof("front_left").v, r.v[:, 5])
    assert np.array_equal(r.dof("RR").u, r.u[:, 7])
    with pytest.raises(ValueError, match="name must be one of"):
        r.dof("driver")


def test_simulate_is_the_paper_routine(class_h):
    r = simulate("H", speed=10.0, duration=3.0, dt=1e-3, seed=0)
    case = class_h(3.0)
    u, v, a = newmark(case.M, case.C, case.K, case.F, 1e-3, method="textbook")
    assert np.abs(r.u - u).max() < 1e-9 * np.abs(u).max()
    assert np.abs(r.a - a).max() < 1e-9 * np.abs(a).max()


def test_long_waves_carry_the_whole_car():
    """Far below the first mode (1.75 Hz) the car follows the road: seat ~ mean of wheels."""
    from bajanb.road import road_profile as rp

    profile = rp("H", 2.0, 400.0, 1e-2, seed=1, band=(0.011, 0.05))  # f <= 0.1 Hz
    z, z_rate = wheel_inputs(profile, BAJA.wheelbase)
    M, C, K = matrices()
    u, _, _ = newmark(M, C, K, road_forces(BAJA, z, z_rate), 1e-2)
    late = profile.t > 50
    # seat sits near the body point above it: a weighted mean of the four corners
    mean_road = z[late].mean(axis=1)
    assert np.abs(u[late, 0] - mean_road).max() < 0.05 * np.abs(mean_road).max()


def test_suspension_attenuates_acceleration_from_wheel_to_seat():
    r = simulate("H", speed=10.0, duration=20.0, dt=1e-3)
    steady = r.t > 2.0
    rms = np.sqrt(np.mean(r.a[steady] ** 2, axis=0))
    assert rms[dof_index("front_left")] > 3 * rms[dof_index("seat")]


def test_bad_input():
    with pytest.raises(TypeError, match="params"):
        simulate(params={"seat_mass": 80})
    with pytest.raises(ValueError, match="road_class"):
        simulate("X")
    with pytest.raises(ValueError, match="use dt <"):
        simulate(dt=0.05)
    with pytest.raises(ValueError, match="speed"):
        simulate(speed=-1.0)


def test_result_is_frozen():
    r = simulate("C", speed=5.0, duration=1.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.u = None
