"""Quarter car: closed forms against Lyapunov, numeric integration and the full car."""

import dataclasses
import importlib.util
import math
import sys

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
import scipy.optimize

from bajanb import BAJA, GRAVITY, quartercar, static_wheel_loads
from bajanb.quartercar import (
    BAJA_FRONT,
    BAJA_REAR,
    ISO_8608_CLASSES,
    QuarterCarParameters,
    optimum_damping,
    response_variances,
    road_velocity_psd,
    state_space,
    transmissibility,
)
from bajanb.road import CLASSES, temporal_psd

CARS = [BAJA_FRONT, BAJA_REAR, QuarterCarParameters(300.0, 40.0, 20e3, 1500.0, 200e3)]


def lyapunov_variances(params, road_class, speed):
    """Variances from the EOM in matrix form, written here independently of the module.

    M x'' + C x' + K x = [0, k_t z_r]; since K [1, 1] = [0, k_t] this is
    M x'' + C x' + K (x - z_r) = 0, with states y = x - z_r (stationary) and x'.
    """
    p = params
    ks, cs, kt = p.suspension_stiffness, p.suspension_damping, p.tire_stiffness
    M = np.diag([p.sprung_mass, p.unsprung_mass])
    C = cs * np.array([[1.0, -1.0], [-1.0, 1.0]])
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    B = np.array([[-1.0], [-1.0], [0.0], [0.0]])
    one_sided = (2 * np.pi * 0.1) ** 2 * CLASSES[road_class] * speed
    P = scipy.linalg.solve_continuous_lyapunov(A, -(one_sided / 2) * B @ B.T)
    acceleration = A[2:3]
    travel = np.array([[1.0, -1.0, 0.0, 0.0]])
    tire = np.array([[0.0, -kt, 0.0, 0.0]])
    return [(row @ P @ row.T).item() for row in (acceleration, travel, tire)]


@pytest.mark.parametrize("params", CARS)
@pytest.mark.parametrize(("road_class", "speed"), [("A", 5.0), ("H", 20.0)])
def test_closed_form_agrees_with_lyapunov_to_1e_10(params, road_class, speed):
    closed = response_variances(params, road_class, speed)
    expected = lyapunov_variances(params, road_class, speed)
    got = [closed.body_acceleration, closed.suspension_travel, closed.tire_load]
    np.testing.assert_allclose(got, expected, rtol=1e-10)


def test_module_state_space_gives_the_same_lyapunov_solution():
    A, B, rows = state_space(BAJA_REAR)
    S = road_velocity_psd("D", 12.0)
    P = scipy.linalg.solve_continuous_lyapunov(A, -(S / 2) * B @ B.T)
    closed = response_variances(BAJA_REAR, "D", 12.0)
    for name, row in rows.items():
        assert (row @ P @ row.T).item() == pytest.approx(getattr(closed, name), rel=1e-10)


@pytest.mark.parametrize("params", CARS)
def test_closed_form_agrees_with_integral_of_transfer_squared_times_road_psd(params):
    speed, road_class = 10.0, "C"
    f = np.geomspace(1e-4, 1e8, 600_001)  # tire-load tail ~ 1/f_max: 1e-8 relative
    T = transmissibility(f, params)
    body, wheel = T[:, 0], T[:, 1]
    road = temporal_psd(f, speed, road_class)  # height PSD of the package's road module
    omega = 2 * np.pi * f
    integrals = [
        scipy.integrate.trapezoid(np.abs(transfer) ** 2 * road, f)
        for transfer in (
            -(omega**2) * body,
            body - wheel,
            params.tire_stiffness * (1 - wheel),
        )
    ]
    closed = response_variances(params, road_class, speed)
    got = [closed.body_acceleration, closed.suspension_travel, closed.tire_load]
    np.testing.assert_allclose(got, integrals, rtol=1e-7)  # seen: 2e-8 (tail, grid)


def test_transmissibility_is_one_at_zero_frequency_and_falls_above_wheel_hop():
    T = transmissibility([0.0, 1e-6, 200.0], BAJA_FRONT)
    np.testing.assert_allclose(T[:2], 1.0, atol=1e-9)
    assert np.abs(T[2, 0]) < 1e-4 and np.abs(T[2, 1]) < 0.05


def test_transmissibility_satisfies_both_equations_of_motion():
    p = BAJA_REAR
    f = np.linspace(0.1, 30.0, 50)
    omega = 2 * np.pi * f
    body, wheel = transmissibility(f, p).T
    link = p.suspension_stiffness + 1j * omega * p.suspension_damping
    body_force = -(omega**2) * p.sprung_mass * body + link * (body - wheel)
    wheel_force = -(omega**2) * p.unsprung_mass * wheel - link * (body - wheel)
    wheel_force += p.tire_stiffness * (wheel - 1.0)
    assert np.abs(body_force).max() < 1e-9 * p.tire_stiffness
    assert np.abs(wheel_force).max() < 1e-9 * p.tire_stiffness


def test_body_transmissibility_peaks_near_body_bounce_and_the_wheel_near_wheel_hop():
    p = dataclasses.replace(BAJA_FRONT, suspension_damping=200.0)  # light damping: sharp peaks
    f = np.linspace(0.2, 30.0, 30001)
    body, wheel = np.abs(transmissibility(f, p)).T
    assert f[np.argmax(body)] == pytest.approx(p.body_frequency, rel=0.05)
    high = f > 6.0
    assert f[high][np.argmax(wheel[high])] == pytest.approx(p.wheel_hop_frequency, rel=0.05)


@pytest.mark.parametrize("params", CARS)
@pytest.mark.parametrize(
    ("criterion", "name"), [("comfort", "body_acceleration"), ("road_holding", "tire_load")]
)
def test_optimum_damping_minimises_its_variance(params, criterion, name):
    def variance(damping):
        car = dataclasses.replace(params, suspension_damping=damping)
        return getattr(response_variances(car, "C", 10.0), name)

    best = scipy.optimize.minimize_scalar(
        variance, bounds=(10.0, 20e3), method="bounded", options={"xatol": 1e-6}
    )
    assert optimum_damping(params, criterion) == pytest.approx(best.x, rel=1e-5)


def test_suspension_travel_only_falls_with_damping():
    travel = [
        response_variances(
            dataclasses.replace(BAJA_FRONT, suspension_damping=c), "C", 10.0
        ).suspension_travel
        for c in (100.0, 1000.0, 10000.0)
    ]
    assert travel[0] > travel[1] > travel[2]
    assert travel[0] / travel[1] == pytest.approx(10.0, rel=1e-12)  # S M / (4 c)


def test_variances_scale_with_speed_and_roughness():
    a = response_variances(BAJA_FRONT, "A", 5.0)
    b = response_variances(BAJA_FRONT, 4 * ISO_8608_CLASSES["A"], 15.0)
    for name in ("body_acceleration", "suspension_travel", "tire_load"):
        assert getattr(b, name) / getattr(a, name) == pytest.approx(12.0, rel=1e-12)


def test_sprung_masses_are_the_full_cars_static_share_per_corner():
    """Lever rule in the module == full-car static tire loads / g minus the wheel mass."""
    loads = static_wheel_loads(BAJA, GRAVITY)
    front = loads[:2].mean() / GRAVITY - BAJA.front_wheel_mass
    rear = loads[2:].mean() / GRAVITY - BAJA.rear_wheel_mass
    assert BAJA_FRONT.sprung_mass == pytest.approx(front, rel=1e-9)
    assert BAJA_REAR.sprung_mass == pytest.approx(rear, rel=1e-9)
    total = 2 * (BAJA_FRONT.sprung_mass + BAJA_REAR.sprung_mass)
    assert total == pytest.approx(BAJA.seat_mass + BAJA.body_mass, rel=1e-12)


def test_table_2_numbers_are_the_full_cars():
    p = BAJA
    assert BAJA_FRONT.unsprung_mass == p.front_wheel_mass
    assert BAJA_REAR.unsprung_mass == p.rear_wheel_mass
    assert BAJA_FRONT.suspension_stiffness == p.front_suspension_stiffness
    assert BAJA_REAR.suspension_stiffness == p.rear_suspension_stiffness
    assert BAJA_FRONT.suspension_damping == p.front_suspension_damping
    assert BAJA_REAR.suspension_damping == p.rear_suspension_damping
    assert BAJA_FRONT.tire_stiffness == p.front_tire_stiffness
    assert BAJA_REAR.tire_stiffness == p.rear_tire_stiffness
    assert ISO_8608_CLASSES == CLASSES
    assert quartercar.GRAVITY == GRAVITY


def test_road_velocity_psd_is_the_height_psd_times_omega_squared():
    f = np.array([0.5, 3.0, 20.0])
    expected = (2 * np.pi * f) ** 2 * temporal_psd(f, 8.0, "E")
    np.testing.assert_allclose(road_velocity_psd("E", 8.0), expected, rtol=1e-12)


def test_module_works_when_copied_alone(tmp_path):
    import bajanb.quartercar as module

    source = open(module.__file__).read()
    assert "from ." not in source and "import bajanb" not in source
    copy = tmp_path / "quartercar_copy.py"
    copy.write_text(source)
    spec = importlib.util.spec_from_file_location("quartercar_copy", copy)
    alone = importlib.util.module_from_spec(spec)
    sys.modules["quartercar_copy"] = alone  # dataclasses look their module up there
    try:
        spec.loader.exec_module(alone)
    finally:
        del sys.modules["quartercar_copy"]
    got = alone.response_variances(alone.BAJA_FRONT, "C", 10.0)
    expected = response_variances(BAJA_FRONT, "C", 10.0)
    assert dataclasses.astuple(got) == dataclasses.astuple(expected)


def test_errors_name_the_argument():
    with pytest.raises(ValueError, match="sprung_mass"):
        QuarterCarParameters(0.0, 10.0, 1e4, 1e3, 1e5)
    with pytest.raises(TypeError, match="suspension_damping"):
        QuarterCarParameters(100.0, 10.0, 1e4, "1e3", 1e5)
    with pytest.raises(ValueError, match="road_class"):
        response_variances(BAJA_FRONT, "Z", 10.0)
    with pytest.raises(ValueError, match="speed"):
        response_variances(BAJA_FRONT, "C", -1.0)
    with pytest.raises(TypeError, match="params"):
        transmissibility([1.0], BAJA)
    with pytest.raises(ValueError, match="criterion"):
        optimum_damping(BAJA_FRONT, "travel")
    with pytest.raises(ValueError, match="f must"):
        transmissibility([-1.0])


def test_body_frequency_is_close_to_the_exact_lower_natural_frequency():
    p = BAJA_FRONT
    M = np.diag([p.sprung_mass, p.unsprung_mass])
    ks, kt = p.suspension_stiffness, p.tire_stiffness
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    exact = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True)) / (2 * math.pi)
    assert p.body_frequency == pytest.approx(exact[0], rel=0.02)
    assert p.wheel_hop_frequency == pytest.approx(exact[1], rel=0.05)
