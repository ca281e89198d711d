"""Unilateral tires and bump stops: nonlinear Newmark against physics."""

import numpy as np
import pytest

from bajanb import BAJA, newmark, simulate
from bajanb.wheelhop import BumpStops, ConvergenceError, newmark_contact

G, MASS, K_TIRE = 9.80665, 10.0, 4.0e4
DELTA = MASS * G / K_TIRE  # static deflection of the tire, m


def drop(height, steps, dt=1e-4, damping=0.0):
    """A lone wheel on its tire, released `height` above first touch."""
    zeros = np.zeros((steps, 1))
    return newmark_contact(
        np.eye(1) * MASS,
        np.zeros((1, 1)),
        np.zeros((1, 1)),
        dt,
        [0],
        [K_TIRE],
        [damping],
        [MASS * G],
        zeros,
        zeros,
        u0=[DELTA + height],
    )


def test_dropped_wheel_settles_at_its_static_deflection():
    u, v, a, force = drop(0.05, 40_000, damping=150.0)  # 4 s
    assert abs(u[-1, 0]) < 1e-6  # u is measured from static equilibrium
    assert force[-1, 0] == pytest.approx(MASS * G, rel=1e-5)
    assert force.min() >= 0


def test_flight_time_matches_ballistic():
    dt = 1e-4
    u, v, a, force = drop(0.05, 10_000, dt)
    airborne = force[:, 0] == 0
    first_touch = np.argmax(~airborne) * dt
    assert first_touch == pytest.approx(np.sqrt(2 * 0.05 / G), abs=2 * dt)
    # first bounce: takes off, flies 2 v / g (undamped tire gives back all the energy)
    leave = np.flatnonzero(airborne[1:] & ~airborne[:-1])[0] + 1
    land = leave + np.argmax(~airborne[leave:])
    takeoff_speed = v[leave, 0]
    assert (land - leave) * dt == pytest.approx(2 * takeoff_speed / G, abs=3 * dt)
    assert takeoff_speed == pytest.approx(np.sqrt(2 * G * 0.05), rel=1e-2)


def test_energy_does_not_grow_in_an_undamped_bounce():
    u, v, a, force = drop(0.05, 50_000)  # 5 s, about 10 bounces
    compression = np.maximum(DELTA - u[:, 0], 0)
    energy = 0.5 * MASS * v[:, 0] ** 2 + MASS * G * u[:, 0] + 0.5 * K_TIRE * compression**2
    assert energy.max() <= energy[0] * (1 + 1e-3)
    assert energy[-1] == pytest.approx(energy[0], rel=1e-2)


def test_quarter_car_below_lift_off_equals_the_linear_model():
    m_body, m_wheel, k_s, c_s, k_t, c_t = 250.0, 10.0, 15000.0, 1500.0, 40000.0, 150.0
    M = np.diag([m_body, m_wheel])
    C = np.array([[c_s, -c_s], [-c_s, c_s]])
    K = np.array([[k_s, -k_s], [-k_s, k_s]])
    static = (m_body + m_wheel) * G
    t = np.arange(5000) * 1e-3
    z = 0.005 * np.sin(2 * np.pi * 3 * t)[:, None]
    z_rate = 0.005 * 2 * np.pi * 3 * np.cos(2 * np.pi * 3 * t)[:, None]
    u, v, a, force = newmark_contact(M, C, K, 1e-3, [1], [k_t], [c_t], [static], z, z_rate)
    assert force.min() > 0  # below lift-off
    F = np.zeros((t.size, 2))
    F[:, 1] = k_t * z[:, 0] + c_t * z_rate[:, 0]
    u_lin = newmark(M, C + np.diag([0, c_t]), K + np.diag([0, k_t]), F, 1e-3)[0]
    assert np.abs(u - u_lin).max() < 1e-9 * np.abs(u_lin).max()


def test_full_car_without_lift_off_equals_linear():
    lin = simulate("C", speed=10.0, duration=5.0, dt=1e-3)
    non = simulate("C", speed=10.0, duration=5.0, dt=1e-3, tire_contact="unilateral")
    assert non.tire_force.min() > 0
    assert np.abs(non.u - lin.u).max() < 1e-9 * np.abs(lin.u).max()
    assert np.abs(non.tire_force - lin.tire_force).max() < 1e-9 * np.abs(lin.tire_force).max()


def test_class_h_tires_never_pull_and_the_wheels_fly():
    lin = simulate("H", speed=10.0, duration=5.0, dt=1e-3)
    non = simulate("H", speed=10.0, duration=5.0, dt=1e-3, tire_contact="unilateral")
    assert lin.tire_force.min() < 0  # the linear tire pulls
    assert non.tire_force.min() >= 0
    assert np.all(np.mean(non.tire_force == 0, axis=0) > 0.2)


def test_bump_stops_limit_the_travel():
    free = simulate("F", speed=10.0, duration=5.0, dt=1e-3, tire_contact="unilateral")
    stops = BumpStops(compression=0.02, extension=0.02, stiffness=5e5)
    stopped = simulate(
        "F", speed=10.0, duration=5.0, dt=1e-3, tire_contact="unilateral", bump_stops=stops
    )
    travel_free = np.abs(free.suspension_travel).max()
    travel_stopped = np.abs(stopped.suspension_travel).max()
    assert travel_free > 0.03
    assert travel_stopped < travel_free
    assert travel_stopped < 0.02 + 0.02  # a stiff stop lets little past the limit


def test_convergence_failure_names_the_step():
    zeros = np.zeros((10, 1))
    args = (np.eye(1) * MASS, np.zeros((1, 1)), np.zeros((1, 1)), 1e-4, [0], [K_TIRE], [0.0])
    with pytest.raises(ConvergenceError, match=r"step 1 \(t = 0.0001 s\) after 3 iterations"):
        newmark_contact(
            *args, [MASS * G], zeros, zeros, u0=[-0.0123], tolerance=0.0, max_iterations=3
        )


def test_bad_input():
    with pytest.raises(ValueError, match="tire_contact"):
        simulate("C", tire_contact="bouncy")
    with pytest.raises(ValueError, match="bump_stops need"):
        simulate("C", bump_stops=BumpStops())
    with pytest.raises(TypeError, match="bump_stops"):
        simulate("C", tire_contact="unilateral", bump_stops=0.1)
    with pytest.raises(ValueError, match="compression"):
        BumpStops(compression=0.0)
    with pytest.raises(ValueError, match="z and z_rate"):
        newmark_contact(
            np.eye(1),
            np.zeros((1, 1)),
            np.zeros((1, 1)),
            1e-3,
            [0],
            [1.0],
            [0.0],
            [1.0],
            np.zeros((5, 2)),
            np.zeros((5, 2)),
        )
    assert BAJA.wheelbase > 0
