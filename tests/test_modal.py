"""Damped modes: closed forms for one DoF, proportional damping, and the Table 2 car."""

import numpy as np
import pytest

from bajanb import BAJA, matrices, modal_analysis
from bajanb.modal import damped_modes


@pytest.mark.parametrize("zeta", [0.05, 0.7, 1.0 + 1e-3, 1.5, 4.0])
def test_one_dof_matches_closed_form(zeta):
    m, k = 3.0, 1200.0
    omega = np.sqrt(k / m)
    modes = damped_modes([[m]], [[2 * zeta * omega * m]], [[k]])
    assert modes.natural_frequencies[0] * 2 * np.pi == pytest.approx(omega, rel=1e-10)
    assert modes.damping_ratios[0] == pytest.approx(zeta, rel=1e-9)
    assert bool(modes.overdamped[0]) == (zeta > 1)
    expected_damped = omega * np.sqrt(1 - zeta**2) if zeta < 1 else 0.0
    assert modes.damped_frequencies[0] * 2 * np.pi == pytest.approx(expected_damped, abs=1e-9)


def test_proportional_damping_keeps_the_undamped_shapes():
    M, _, K = matrices(BAJA)
    alpha, beta = 0.5, 1e-3  # C = alpha M + beta K: zeta_i = alpha / (2 w_i) + beta w_i / 2
    undamped = modal_analysis(M, K)
    modes = damped_modes(M, alpha * M + beta * K, K)
    omega = 2 * np.pi * undamped.frequencies
    np.testing.assert_allclose(modes.natural_frequencies, undamped.frequencies, rtol=1e-9)
    np.testing.assert_allclose(modes.damping_ratios, alpha / (2 * omega) + beta * omega / 2, 1e-8)
    overlap = np.abs(np.sum(np.conj(modes.shapes) * undamped.shapes, axis=0))
    np.testing.assert_allclose(overlap, 1.0, atol=1e-8)


def test_every_mode_solves_the_quadratic_eigenproblem():
    M, C, K = matrices(BAJA)
    modes = damped_modes(M, C, K)
    for lam, shape in zip(modes.eigenvalues[:, 0], modes.shapes.T, strict=True):
        residual = (lam**2 * M + lam * C + K) @ shape
        scale = np.abs(lam**2 * M).max() + np.abs(lam * C).max() + np.abs(K).max()
        assert np.abs(residual).max() < 1e-9 * scale


def test_table2_car_has_four_oscillating_and_four_overdamped_modes():
    modes = damped_modes(*matrices(BAJA))
    oscillating = ~modes.overdamped
    assert oscillating.sum() == 4 and modes.overdamped.sum() == 4
    assert np.all(np.diff(modes.natural_frequencies) >= 0)
    # the four body/seat modes: 1.86 to 5.28 Hz, damping ratios 0.13 to 0.28
    np.testing.assert_allclose(
        modes.natural_frequencies[oscillating], [1.859, 3.691, 4.939, 5.279], atol=5e-3
    )
    assert 0.12 < modes.damping_ratios[oscillating].min() < 0.14
    assert 0.27 < modes.damping_ratios[oscillating].max() < 0.29
    assert np.all(modes.damping_ratios[modes.overdamped] > 1)
    assert np.all(modes.damped_frequencies[modes.overdamped] == 0)
    # the pairs of real roots multiply to omega_n^2
    product = (modes.eigenvalues[:, 0] * modes.eigenvalues[:, 1]).real
    np.testing.assert_allclose(np.sqrt(product) / (2 * np.pi), modes.natural_frequencies, 1e-12)


def test_rejects_negative_damping():
    M, C, K = matrices(BAJA)
    with pytest.raises(ValueError, match="C must be positive semi-definite"):
        damped_modes(M, -C, K)
