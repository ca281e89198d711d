"""Unilateral tires and bump stops: nonlinear Newmark against physics."""

import numpy as np
import pytest

from bajanb import BAJA, newmark, simulate
from bajanb.wheelhop import BumpStops, ConvergenceError, newmark_contact

G, MASS, K_TIRE = 9.80665, 10.0, 4.0e4
DELTA = MASS * G / K_TIRE  # static deflection of the tire, m

# the textbook Newton loop is the slow reference: marked slow, still in the README's command
BOTH_METHODS = ["fast", pytest.param("textbook", marks=pytest.mark.slow)]


def drop(height, steps, dt=1e-4, damping=0.0, **options):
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
        **options,
    )


@pytest.mark.parametrize("method", BOTH_METHODS)
def test_dropped_wheel_settles_at_its_static_deflection(method):
    u, v, a, force = drop(0.05, 40_000, damping=150.0, method=method)  # 4 s
    assert abs(u[-1, 0]) < 1e-6  # u is measured from static equilibrium
    assert force[-1, 0] == pytest.approx(MASS * G, rel=1e-5)
    assert force.min() >= 0


@pytest.mark.parametrize("method", BOTH_METHODS)
def test_flight_time_matches_ballistic(method):
    dt = 1e-4
    u, v, a, force = drop(0.05, 10_000, dt, method=method)
    airborne = force[:, 0] == 0
    first_touch = np.argmax(~airborne) * dt
    assert first_touch == pytest.approx(np.sqrt(2 * 0.05 / G), abs=2 * dt)
    # first bounce: takes off, flies 2 v / g (undamped tire gives back all the energy)
    leave = np.flatnonzero(airborne[1:] & ~airborne[:-1])[0] + 1
    land = leave + np.argmax(~airborne[leave:])
    takeoff_speed = v[leave, 0]
    assert (land - leave) * dt == pytest.approx(2 * takeoff_speed / G, abs=3 * dt)
    assert takeoff_speed == pytest.approx(np.sqrt(2 * G * 0.05), rel=1e-2)


@pytest.mark.parametrize("method", BOTH_METHODS)
def test_energy_does_not_grow_in_an_undamped_bounce(method):
    u, v, a, force = drop(0.05, 50_000, method=method)  # 5 s, about 10 bounces
    compression = np.maximum(DELTA - u[:, 0], 0)
    energy = 0.5 * MASS * v[:, 0] ** 2 + MASS * G * u[:, 0] + 0.5 * K_TIRE * compression**2
    assert energy.max() <= energy[0] * (1 + 1e-3)
    assert energy[-1] == pytest.approx(energy[0], rel=1e-2)


@pytest.mark.parametrize("method", BOTH_METHODS)
def test_quarter_car_below_lift_off_equals_the_linear_model(method):
    m_body, m_wheel, k_s, c_s, k_t, c_t = 250.0, 10.0, 15000.0, 1500.0, 40000.0, 150.0
    M = np.diag([m_body, m_wheel])
    C = np.array([[c_s, -c_s], [-c_s, c_s]])
    K = np.array([[k_s, -k_s], [-k_s, k_s]])
    static = (m_body + m_wheel) * G
    t = np.arange(5000) * 1e-3
    z = 0.005 * np.sin(2 * np.pi * 3 * t)[:, None]
    z_rate = 0.005 * 2 * np.pi * 3 * np.cos(2 * np.pi * 3 * t)[:, None]
    u, v, a, force = newmark_contact(
        M, C, K, 1e-3, [1], [k_t], [c_t], [static], z, z_rate, method=method
    )
    assert force.min() > 0  # below lift-off
    F = np.zeros((t.size, 2))
    F[:, 1] = k_t * z[:, 0] + c_t * z_rate[:, 0]
    u_lin = newmark(M, C + np.diag([0, c_t]), K + np.diag([0, k_t]), F, 1e-3)[0]
    assert np.abs(u - u_lin).max() < 1e-9 * np.abs(u_lin).max()


@pytest.mark.parametrize("method", BOTH_METHODS)
def test_full_car_without_lift_off_equals_linear(method):
    lin = simulate("C", speed=10.0, duration=5.0, dt=1e-3)
    non = simulate("C", speed=10.0, duration=5.0, dt=1e-3, tire_contact="unilateral", method=method)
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


@pytest.mark.parametrize("method", BOTH_METHODS)
def test_convergence_failure_names_the_step(method):
    # tolerance 0 cannot be met: the fast path's check fails and hands the step to Newton
    zeros = np.zeros((10, 1))
    args = (np.eye(1) * MASS, np.zeros((1, 1)), np.zeros((1, 1)), 1e-4, [0], [K_TIRE], [0.0])
    with pytest.raises(ConvergenceError, match=r"step 1 \(t = 0.0001 s\) after 3 iterations"):
        newmark_contact(
            *args,
            [MASS * G],
            zeros,
            zeros,
            u0=[-0.0123],
            tolerance=0.0,
            max_iterations=3,
            method=method,
        )


@pytest.mark.parametrize("method", BOTH_METHODS)
def test_one_iteration_cannot_change_the_contact_set(method):
    # with a single Newton iteration the first touchdown (step 1010 at dt = 1e-4) fails
    with pytest.raises(ConvergenceError, match=r"step 1010 \(t = 0.101 s\) after 1 iterations"):
        drop(0.05, 2000, max_iterations=1, method=method)


def relative_difference(first, second):
    return max(np.abs(x - y).max() / np.abs(y).max() for x, y in zip(first, second, strict=True))


@pytest.mark.parametrize(
    "road_class, duration, stops",
    [
        ("H", 0.5, None),  # 15 contact changes, wheels airborne 80 % of the time
        ("H", 0.5, BumpStops(compression=0.03, extension=0.03, stiffness=2e5)),
        ("E", 10.0, None),  # milder: about 330 contact changes
        ("F", 1.0, BumpStops(compression=0.02, extension=0.02, stiffness=5e5)),
    ],
)
def test_fast_path_takes_the_same_steps_as_textbook_newton(road_class, duration, stops):
    # Short runs on the rough roads: wheel hop amplifies rounding (a 1e-15 change of the
    # road moves the textbook result by 1e-6 within 13 s on class H), so after a few
    # seconds two correct solvers part; measured here 1e-11 to 7e-11 on these windows
    fast, textbook = (
        simulate(
            road_class,
            speed=10.0,
            duration=duration,
            dt=1e-3,
            tire_contact="unilateral",
            bump_stops=stops,
            method=method,
        )
        for method in ("fast", "textbook")
    )
    assert np.count_nonzero(np.diff(fast.tire_force == 0, axis=0)) >= 10  # the sets change
    if stops is not None:
        engaged = np.abs(fast.suspension_travel) > stops.compression
        assert np.count_nonzero(np.diff(engaged, axis=0)) >= 10
    fields = ("u", "v", "a", "tire_force")
    first, second = ([getattr(r, name) for name in fields] for r in (fast, textbook))
    assert relative_difference(first, second) < 1e-9


def test_dropped_wheel_bounces_alike_in_both_methods():
    # 0.5 s: lands, takes off, lands and takes off again. Over longer runs the bounces
    # amplify rounding: a 1e-15 change of the drop height alone moves the textbook
    # result by 7e-10 after 3 s (16 bounces), so 1e-9 is a test for short runs only
    results = [drop(0.05, 5_000, damping=20.0, method=method) for method in ("fast", "textbook")]
    assert np.count_nonzero(np.diff(results[0][3][:, 0] == 0)) == 4
    assert relative_difference(*results) < 1e-9


def test_a_step_the_first_two_sets_do_not_settle_goes_to_the_textbook_loop(monkeypatch):
    # the whole car thrown at the ground (dt = 5 ms, stiff stops): at step 2 neither the
    # last set nor the one its forces point to holds, so Newton needs a third iterate
    import bajanb.wheelhop as wheelhop
    from bajanb.fullcar import _links, matrices, static_wheel_loads, tire_damping, tire_stiffness

    M, C, K = matrices(BAJA)
    kt, ct = tire_stiffness(BAJA), tire_damping(BAJA)
    wheels = np.arange(4, 8)
    C[wheels, wheels] -= ct
    K[wheels, wheels] -= kt
    u0 = [-0.018, 0.016, -0.017, -0.003, 0.012, -0.037, 0.034, -0.023]
    v0 = [-0.87, 0.08, 0.45, -0.23, -0.86, 0.62, -1.76, -1.03]
    road = np.zeros((400, 4))
    args = (M, C, K, 5e-3, wheels, kt, ct, static_wheel_loads(BAJA), road, road, u0, v0)
    stops = dict(stop_rows=_links(BAJA)[0][1:], stops=BumpStops(0.03, 0.03, 5e5))
    handed = []
    newton = wheelhop._newton

    def spy(p, state, force, start, contact, stop_state, end=None):
        handed.append((start, end))
        return newton(p, state, force, start, contact, stop_state, end)

    monkeypatch.setattr(wheelhop, "_newton", spy)
    fast = newmark_contact(*args, **stops)
    assert handed == [(1, 2)]  # one step by the textbook loop, then blocks again
    textbook = newmark_contact(*args, **stops, method="textbook")
    assert relative_difference(fast, textbook) < 1e-9


def test_long_class_h_runs_agree_in_their_statistics():
    # Over 20 s single trajectories part (rounding grows e-fold every 0.4-0.8 s, for
    # either method), but the physics they report must not
    fast, textbook = (
        simulate("H", 10.0, 20.0, 1e-3, tire_contact="unilateral", method=method)
        for method in ("fast", "textbook")
    )
    assert (
        np.abs(np.mean(fast.tire_force == 0, 0) - np.mean(textbook.tire_force == 0, 0)).max() < 0.01
    )
    seat = [np.sqrt(np.mean(r.dof("seat").a ** 2)) for r in (fast, textbook)]
    assert seat[0] == pytest.approx(seat[1], rel=0.01)


def test_bad_input():
    with pytest.raises(ValueError, match="tire_contact"):
        simulate("C", tire_contact="bouncy")
    with pytest.raises(ValueError, match="bump_stops need"):
        simulate("C", bump_stops=BumpStops())
    with pytest.raises(TypeError, match="bump_stops"):
        simulate("C", tire_contact="unilateral", bump_stops=0.1)
    with pytest.raises(ValueError, match="compression"):
        BumpStops(compression=0.0)
    with pytest.raises(ValueError, match=r"z must have shape \(T, 1\), got \(5, 2\)"):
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
