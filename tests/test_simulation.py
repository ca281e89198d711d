"""The whole routine: road -> full car -> Newmark."""

import dataclasses

import numpy as np
import pytest

import bajanb
from bajanb import BAJA, DOF_NAMES, dof_index, simulate
from bajanb.fullcar import matrices, road_forces
from bajanb.integration import newmark
from bajanb.road import road_profile, wheel_inputs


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


def test_rest_start_is_the_default_and_the_paper_routine_bit_for_bit():
    """start="rest" is the default and runs exactly the paper's pipeline (Eq. 6's step)."""
    default = simulate("H", speed=10.0, duration=3.0, dt=1e-3, seed=0)
    rest = simulate("H", speed=10.0, duration=3.0, dt=1e-3, seed=0, start="rest")
    profile = road_profile("H", 10.0, 3.0, 1e-3, seed=0)
    z, z_rate = wheel_inputs(profile, BAJA.wheelbase)
    M, C, K = matrices()
    u, v, a = newmark(M, C, K, road_forces(BAJA, z, z_rate), 1e-3)
    for x, y in ((default.u, u), (default.v, v), (default.a, a), (default.z, z)):
        assert np.array_equal(x, y)
    for name in ("u", "v", "a", "z", "z_rate", "tire_force"):
        assert np.array_equal(getattr(default, name), getattr(rest, name))
    assert np.all(rest.u[0] == 0) and np.all(rest.z[rest.t < BAJA.wheelbase / 10.0, 2:] == 0)
    assert default.start == rest.start == "rest"


def _start_peak_in_sigmas(result):
    """Largest |a| over the first 0.1 s, per DoF, in units of the RMS after 2 s."""
    sigma = np.sqrt(np.mean(result.a[result.t >= 2.0] ** 2, axis=0))
    return np.abs(result.a[result.t < 0.1]).max(axis=0) / sigma


@pytest.mark.parametrize("seed", [0, 1, 4])
@pytest.mark.parametrize("speed", [5.0, 10.0, 20.0])
def test_equilibrium_start_has_no_start_up_spike(seed, speed):
    """The first 0.1 s stay within 4 sigma of the steady record on every DoF."""
    calm = simulate("H", speed, duration=8.0, seed=seed, start="equilibrium")
    assert _start_peak_in_sigmas(calm).max() < 4.0


def test_rest_start_has_the_spike_the_equilibrium_start_removes():
    """Seed 0 at 10 m/s, 20 s (notebook 05's case): the paper's start kicks the front wheels."""
    rest = simulate("H", 10.0, duration=20.0, seed=0)
    assert _start_peak_in_sigmas(rest)[dof_index("FR")] > 6.0


def test_equilibrium_start_is_static_equilibrium_on_the_initial_road():
    """Held at its initial heights the road keeps the car at rest: a(t) = 0 to rounding."""
    r = simulate("H", 10.0, duration=2.0, seed=3, start="equilibrium")
    assert r.start == "equilibrium"
    M, C, K = matrices()
    held = np.repeat(r.z[:1], 200, axis=0)
    forces = road_forces(BAJA, held, np.zeros_like(held))
    assert np.abs(K @ r.u[0] - forces[0]).max() < 1e-9 * np.abs(forces[0]).max()
    assert np.all(r.v[0] == 0)
    u, v, a = newmark(M, C, K, forces, 1e-3, r.u[0], np.zeros(8))
    assert np.abs(a).max() < 1e-8  # m/s^2 against about 1e3 on the wheels at a rest start
    assert np.abs(u - r.u[0]).max() < 1e-12
    # with the road moving only the tire dampers see its rate at t = 0
    expected = np.zeros(8)
    expected[4:] = 150.0 * r.z_rate[0] / np.diag(M)[4:]
    assert np.allclose(r.a[0], expected, rtol=1e-9, atol=1e-9)


def test_equilibrium_start_reads_the_road_behind_the_start():
    r = simulate("H", 10.0, duration=4.0, seed=2, start="equilibrium")
    rest = simulate("H", 10.0, duration=4.0, seed=2)
    lag = BAJA.wheelbase / 10.0
    before = r.t < lag
    assert np.all(np.abs(r.z[before, 2:]) > 0)
    assert np.array_equal(r.z[~before], rest.z[~before])
    assert np.array_equal(r.z[:, :2], rest.z[:, :2])
    # the road is a loop: behind the start lies the record's end, read by the front wheels
    front_end = road_profile("H", 10.0, 4.0, 1e-3, seed=2)
    expected = bajanb.road.delay(front_end.right, 1e-3, lag, causal=False)
    assert np.allclose(r.z[before, 3], expected[before], rtol=0, atol=1e-12)
    # long after the start both starts give the same car (the transient has decayed)
    assert np.abs(r.u[-1] - rest.u[-1]).max() < 0.05 * np.abs(rest.u).max()


def test_equilibrium_start_unilateral_matches_linear_while_the_tires_stay_down():
    linear = simulate("C", 8.0, duration=3.0, seed=1, start="equilibrium")
    contact = simulate(
        "C", 8.0, duration=3.0, seed=1, start="equilibrium", tire_contact="unilateral"
    )
    assert linear.tire_force.min() > 0
    assert np.abs(contact.u - linear.u).max() < 1e-8


def test_start_must_be_named():
    with pytest.raises(ValueError, match="start must be"):
        simulate("C", 8.0, duration=1.0, start="moving")


def test_validity_records_the_share_of_time_past_the_small_angle_limit():
    import warnings

    from bajanb.simulation import ANGLE_LIMIT

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        wild = simulate("H", speed=100 / 3.6, duration=5.0, tire_contact="unilateral")
    past = np.maximum(np.abs(wild.u[:, 2]), np.abs(wild.u[:, 3])) > ANGLE_LIMIT
    assert wild.validity.fraction_beyond == pytest.approx(past.mean(), abs=1e-15)
    assert 0.0 < wild.validity.fraction_beyond < 1.0
    calm = simulate("A", speed=10.0, duration=2.0)
    assert calm.validity.fraction_beyond == 0.0
