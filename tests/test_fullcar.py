"""Full-car model (Section 2.2) against Tables 4 and 5."""

import dataclasses

import numpy as np
import pytest

from bajanb import BAJA, matrices, modal_analysis, road_forces
from bajanb.fullcar import GRAVITY, static_wheel_loads

TABLE_4 = np.array([1.7452, 3.2094, 3.3004, 3.6689, 11.9282, 11.9953, 14.2103, 14.2121])

# Table 5: rows z1..z8, columns C1..C8
TABLE_5 = np.array(
    [
        [0.9291, -0.5170, 0.0928, 0.0165, 0.0000, -0.0007, 0.0006, 0.0000],
        [0.3151, 0.6445, -0.1123, -0.0141, -0.0000, 0.0209, -0.0230, -0.0006],
        [0.0041, -0.3441, -0.9022, -0.0025, -0.0000, -0.0582, -0.0462, -0.0012],
        [0.0098, -0.0611, 0.0143, -0.9180, -0.0596, 0.0001, 0.0020, -0.0753],
        [0.0872, 0.2581, 0.1895, -0.1832, 0.7039, -0.7060, -0.0103, 0.0300],
        [0.0836, 0.2814, 0.1840, 0.1761, -0.7047, -0.7052, -0.0087, -0.0304],
        [0.1043, 0.1706, -0.2211, 0.2091, 0.0465, -0.0147, 0.7249, -0.6852],
        [0.1086, 0.1425, -0.2145, -0.2201, -0.0466, -0.0146, 0.6868, 0.7232],
    ]
)


def test_table_2_values():
    p = BAJA
    assert (p.seat_mass, p.body_mass, p.front_wheel_mass, p.rear_wheel_mass) == (
        82.4,
        191.7,
        9.72,
        9.16,
    )
    assert (p.pitch_inertia, p.roll_inertia) == (56.4, 41.6)
    assert (p.seat_stiffness, p.front_suspension_stiffness, p.rear_suspension_stiffness) == (
        15000,
        14420,
        23560,
    )
    assert (p.front_tire_stiffness, p.rear_tire_stiffness) == (39372, 47820)
    assert p.front_suspension_damping == p.rear_suspension_damping == 1520.73
    assert p.seat_damping == p.front_tire_damping == p.rear_tire_damping == 150
    assert (p.seat_x, p.seat_y, p.front_axle_distance, p.rear_axle_distance) == (
        -0.0159,
        -0.019,
        0.8367,
        0.5666,
    )
    assert p.left_half_track == p.right_half_track == 0.66
    assert p.wheelbase == pytest.approx(1.4033)


def test_table_4_natural_frequencies_to_every_printed_digit():
    M, _, K = matrices()
    frequencies, _ = modal_analysis(M, K)
    assert np.abs(frequencies - TABLE_4).max() < 1e-4
    assert np.array_equal(np.round(frequencies, 4), TABLE_4)


def test_table_5_mode_shapes_up_to_sign():
    M, _, K = matrices()
    _, shapes = modal_analysis(M, K)
    signs = np.sign(np.sum(shapes * TABLE_5, axis=0))
    assert np.abs(shapes * signs - TABLE_5).max() < 5e-4


def test_mirrored_seat_would_not_match_table_5():
    """The roll convention matters: a seat on the other side swaps FR/FL in Table 5."""
    M, _, K = matrices(dataclasses.replace(BAJA, seat_y=+0.019))
    frequencies, shapes = modal_analysis(M, K)
    assert np.abs(frequencies - TABLE_4).max() < 1e-4  # same frequencies (mirror image)
    signs = np.sign(np.sum(shapes * TABLE_5, axis=0))
    assert np.abs(shapes * signs - TABLE_5).max() > 0.1


def test_matrices_are_symmetric_and_definite():
    M, C, K = matrices()
    for matrix in (M, C, K):
        assert matrix.shape == (8, 8)
        assert np.allclose(matrix, matrix.T)
    assert np.linalg.eigvalsh(K).min() > 0
    assert np.linalg.eigvalsh(C).min() > 0
    assert np.allclose(M, np.diag(np.diag(M)))


def test_car_lifted_by_the_road_rises_without_rotating():
    """Raise all four tire contacts by 1 cm statically: every point rises 1 cm."""
    M, C, K = matrices()
    F = road_forces(BAJA, np.full((1, 4), 0.01), np.zeros((1, 4)))[0]
    u = np.linalg.solve(K, F)
    assert np.allclose(u[[0, 1, 4, 5, 6, 7]], 0.01, rtol=1e-12)
    assert np.allclose(u[[2, 3]], 0.0, atol=1e-14)
    # a uniform rate moves nothing in C either
    assert np.allclose(C @ np.array([1, 1, 0, 0, 1, 1, 1, 1.0]), np.r_[0, 0, 0, 0, [150] * 4])


def test_pitch_and_roll_signs():
    """Positive pitch lowers the nose; positive roll raises the right side."""
    M, C, K = matrices()
    u = np.zeros(8)
    u[2] = 0.01  # pitch only: suspension forces on the wheels
    wheel_force = -(K @ u)[4:]  # force on wheel from a stretched/compressed spring
    assert wheel_force[0] < 0 and wheel_force[1] < 0  # nose went down: front wheels pushed down
    assert wheel_force[2] > 0 and wheel_force[3] > 0
    u[:] = 0
    u[3] = 0.01
    wheel_force = -(K @ u)[4:]
    assert wheel_force[0] > 0 and wheel_force[3] > 0  # right side rose, pulls right wheels up
    assert wheel_force[1] < 0 and wheel_force[2] < 0


def test_road_forces():
    z = np.array([[0.01, 0.02, 0.03, 0.04]])
    z_rate = np.array([[1.0, 0.0, 0.0, -1.0]])
    F = road_forces(BAJA, z, z_rate)
    assert F.shape == (1, 8)
    assert np.allclose(F[0, :4], 0)
    assert np.allclose(F[0, 4:], [393.72 + 150, 787.44, 1434.6, 1912.8 - 150])


def test_static_wheel_loads_balance_weight_and_moments():
    loads = static_wheel_loads()
    p = BAJA
    sprung = (p.seat_mass + p.body_mass) * GRAVITY
    total = sprung + 2 * (p.front_wheel_mass + p.rear_wheel_mass) * GRAVITY
    assert loads.sum() == pytest.approx(total, rel=1e-12)
    # moments about the centre of mass: the seat weight acts at l_s, the body at 0
    x = np.array([p.front_axle_distance] * 2 + [-p.rear_axle_distance] * 2)
    sprung_share = loads - np.array([p.front_wheel_mass] * 2 + [p.rear_wheel_mass] * 2) * GRAVITY
    assert np.sum(sprung_share * x) == pytest.approx(p.seat_mass * GRAVITY * p.seat_x, abs=1e-9)
    front = sprung_share[:2].sum() / sprung
    assert front == pytest.approx(p.rear_axle_distance / p.wheelbase, abs=0.01)


@pytest.mark.parametrize(
    "field, value, error",
    [
        ("seat_mass", 0.0, ValueError),
        ("body_mass", -1.0, ValueError),
        ("pitch_inertia", 0.0, ValueError),
        ("front_tire_stiffness", -5.0, ValueError),
        ("rear_suspension_damping", -1.0, ValueError),
        ("front_axle_distance", 0.0, ValueError),
        ("left_half_track", -0.1, ValueError),
        ("seat_stiffness", float("nan"), ValueError),
        ("seat_mass", "heavy", TypeError),
    ],
)
def test_bad_parameters(field, value, error):
    with pytest.raises(error, match=field):
        dataclasses.replace(BAJA, **{field: value})


def test_bad_road_forces_input():
    with pytest.raises(ValueError, match="z must have shape"):
        road_forces(BAJA, np.zeros((3, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="z_rate must be finite"):
        road_forces(BAJA, np.zeros((3, 4)), np.full((3, 4), np.nan))
    with pytest.raises(TypeError, match="params"):
        matrices("BAJA")


def test_parameters_are_frozen_and_wheelbase_is_derived():
    with pytest.raises(dataclasses.FrozenInstanceError):
        BAJA.seat_mass = 90.0
    assert BAJA.wheelbase == pytest.approx(0.8367 + 0.5666, abs=1e-12)  # l_f + l_r, Table 2
    longer = dataclasses.replace(BAJA, rear_axle_distance=0.7)
    assert longer.wheelbase == pytest.approx(0.8367 + 0.7, abs=1e-12)
