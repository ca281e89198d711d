"""Newmark integration: textbook loop, fast path, accuracy, stability."""

import numpy as np
import pytest

from bajanb import free_vibration, matrices, newmark, newmark_textbook
from bajanb.integration import newmark_recurrence

CHAIN_M = np.diag([2.0, 1.5, 1.0, 0.5])
CHAIN_K = 10.0 * np.array(
    [  # natural frequencies 1.31 to 5.99 rad/s
        [3.0, -1.0, 0.0, 0.0],
        [-1.0, 2.0, -1.0, 0.0],
        [0.0, -1.0, 2.0, -1.0],
        [0.0, 0.0, -1.0, 1.0],
    ]
)


def relative_error(x, reference):
    return np.abs(x - reference).max(axis=0) / np.abs(reference).max(axis=0)


@pytest.mark.parametrize("beta", [1 / 4, 1 / 6])
def test_fast_path_equals_textbook_loop_on_the_baja_car(beta, class_h):
    case = class_h()
    M, C, K, F = case.M, case.C, case.K, case.F
    u0 = np.linspace(-0.01, 0.01, 8)
    v0 = np.linspace(0.1, -0.1, 8)
    fast = newmark(M, C, K, F, 1e-3, u0, v0, beta=beta)
    slow = newmark_textbook(M, C, K, F, 1e-3, u0, v0, beta=beta)
    for x, reference in zip(fast, slow, strict=True):
        assert relative_error(x, reference).max() < 1e-9


def test_fast_path_with_gamma_above_one_half(class_h):
    case = class_h(duration=2.0)
    M, C, K, F = case.M, case.C, case.K, case.F
    fast = newmark(M, C, K, F, 1e-3, beta=0.3025, gamma=0.6)
    slow = newmark(M, C, K, F, 1e-3, beta=0.3025, gamma=0.6, method="textbook")
    assert relative_error(fast[0], slow[0]).max() < 1e-9


def test_initial_acceleration_from_equilibrium_and_equilibrium_every_step(class_h):
    case = class_h(duration=1.0)
    M, C, K, F = case.M, case.C, case.K, case.F
    u0 = np.full(8, 0.002)
    u, v, a = newmark(M, C, K, F, 1e-3, u0=u0)
    assert np.allclose(a[0], np.linalg.solve(M, F[0] - K @ u0))
    residual = a @ M + v @ C + u @ K - F
    assert np.abs(residual).max() < 1e-9 * np.abs(F).max()


def test_table_3_style_four_dof_against_modal_superposition():
    """Paper's Table 3: 4-DoF displacements at t = 5 s, analytical against Newmark."""
    u0 = np.array([1.0, 0.0, -0.5, 0.0])
    v0 = np.array([0.0, 2.0, 0.0, -1.0])
    dt = 1e-3
    steps = 5001
    u, _, _ = newmark(CHAIN_M, np.zeros((4, 4)), CHAIN_K, np.zeros((steps, 4)), dt, u0, v0)
    exact = free_vibration(CHAIN_M, CHAIN_K, u0, v0, [5.0])[0]
    difference_percent = 100 * np.abs(u[-1] - exact) / np.abs(exact)
    assert np.abs(exact).min() > 0.05  # no near-zero entry to inflate a percentage
    assert difference_percent.max() < 0.02  # Table 3 reports 0.0063 % to 0.019 %


def test_second_order_convergence():
    u0 = np.array([1.0, 0.0, -0.5, 0.0])
    v0 = np.zeros(4)
    errors = []
    for dt in (4e-3, 2e-3, 1e-3):
        steps = round(2.0 / dt) + 1
        u, _, _ = newmark(CHAIN_M, np.zeros((4, 4)), CHAIN_K, np.zeros((steps, 4)), dt, u0, v0)
        exact = free_vibration(CHAIN_M, CHAIN_K, u0, v0, [2.0])[0]
        errors.append(np.abs(u[-1] - exact).max())
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - 2) < 0.1), orders


def test_average_acceleration_conserves_energy_undamped():
    u0 = np.array([0.0, 0.0, 0.0, 1.0])
    u, v, _ = newmark(CHAIN_M, np.zeros((4, 4)), CHAIN_K, np.zeros((20001, 4)), 0.01, u0)
    energy = 0.5 * np.einsum("ti,ij,tj->t", v, CHAIN_M, v) + 0.5 * np.einsum(
        "ti,ij,tj->t", u, CHAIN_K, u
    )
    assert np.abs(energy / energy[0] - 1).max() < 1e-9


def test_linear_acceleration_is_unstable_at_a_large_step_average_is_not():
    M, C, K = matrices()
    dt = 0.05  # wheel hop at 14.2 Hz: omega dt = 4.5 > 2 sqrt(3), the undamped limit for beta=1/6
    radius = {
        beta: np.abs(np.linalg.eigvals(newmark_recurrence(M, C, K, dt, beta)[0])).max()
        for beta in (1 / 4, 1 / 6)
    }
    assert radius[1 / 4] < 1
    assert radius[1 / 6] > 1
    F = np.zeros((400, 8))
    grow = newmark(M, C, K, F, dt, u0=np.full(8, 1e-3), beta=1 / 6)[0]
    stay = newmark(M, C, K, F, dt, u0=np.full(8, 1e-3), beta=1 / 4)[0]
    assert np.abs(grow[-1]).max() > 1e3 * 1e-3
    assert np.abs(stay[-1]).max() < 1e-3


def test_static_load():
    M, C, K = np.eye(1), 2.0 * np.eye(1), 100.0 * np.eye(1)
    u, _, _ = newmark(M, C, K, np.full((20001, 1), 5.0), dt=1e-3)
    assert u[-1, 0] == pytest.approx(0.05, rel=1e-8)  # transient left: e^-20


def test_single_step_record():
    u, v, a = newmark(np.eye(2), np.zeros((2, 2)), np.eye(2), np.ones((1, 2)), 0.1)
    assert u.shape == (1, 2) and np.allclose(a, 1.0)


M2, C2, K2 = np.eye(2), 0.1 * np.eye(2), np.array([[2.0, -1.0], [-1.0, 2.0]])


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(M=np.ones((2, 3))), "M must be a square"),
        (dict(C=np.eye(3)), "C must have shape"),
        (dict(K=np.array([[2.0, -1.0], [0.0, 2.0]])), "K must be symmetric"),
        (dict(M=-np.eye(2)), "M must be positive definite"),
        (dict(K=-np.eye(2)), "K must be positive semi-definite"),
        (dict(F=np.zeros((10, 3))), "F must have shape"),
        (dict(F=np.full((10, 2), np.nan)), "F must be finite"),
        (dict(dt=0.0), "dt must be"),
        (dict(dt=float("nan")), "dt must be"),
        (dict(u0=np.zeros(3)), "u0 must have shape"),
        (dict(v0=np.zeros((2, 1))), "v0 must have shape"),
        (dict(beta=0.0), "beta"),
        (dict(gamma=0.4), "gamma"),
        (dict(method="euler"), "method"),
        (dict(K=np.full((2, 2), np.inf)), "K must be finite"),
    ],
)
@pytest.mark.parametrize("method", ["fast", "textbook"])
def test_bad_input(kwargs, match, method):
    args = dict(M=M2, C=C2, K=K2, F=np.zeros((10, 2)), dt=0.01, method=method) | kwargs
    with pytest.raises(ValueError, match=match):
        newmark(**args)


def test_dt_type():
    with pytest.raises(TypeError, match="dt"):
        newmark(M2, C2, K2, np.zeros((10, 2)), "0.01")


def test_fast_path_does_not_depend_on_block_size(class_h):
    case = class_h(duration=3.0)
    M, C, K, F = case.M, case.C, case.K, case.F
    reference = newmark(M, C, K, F, 1e-3)[0]
    for block in (1, 7, 1000, 10**6):
        assert np.abs(newmark(M, C, K, F, 1e-3, block=block)[0] - reference).max() < 1e-12
    with pytest.raises(ValueError, match="block"):
        newmark(M, C, K, F, 1e-3, block=0)


def test_critically_damped_oscillator_falls_back_and_stays_exact():
    """Exact critical damping makes the step matrix defective: the loop takes over."""
    M, K = np.eye(1), 4 * np.pi**2 * np.eye(1)
    C = 2 * np.sqrt(K * M)  # zeta = 1
    F = np.zeros((2001, 1))
    fast = newmark(M, C, K, F, 1e-3, u0=[1.0])[0]
    slow = newmark_textbook(M, C, K, F, 1e-3, u0=[1.0])[0]
    assert np.array_equal(fast, slow)  # the very same loop ran
    t = np.arange(2001) * 1e-3
    omega = 2 * np.pi
    assert np.abs(fast[:, 0] - (1 + omega * t) * np.exp(-omega * t)).max() < 1e-5
