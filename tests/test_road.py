"""ISO 8608 road (Section 2.1, Eqs. 1-6)."""

import numpy as np
import pytest
import scipy.signal

from bajanb.road import (
    CLASS_BOUNDS,
    CLASSES,
    ISO_BAND,
    coherence,
    delay,
    road_lines,
    road_profile,
    road_profile_sum_of_cosines,
    spatial_psd,
    temporal_psd,
    wheel_inputs,
)


def test_classes_are_geometric_means_of_their_bounds():
    assert list(CLASSES) == list("ABCDEFGH")
    assert CLASSES["A"] == 16e-6 and CLASSES["H"] == 262144e-6
    for key in "BCDEFG":
        low, high = CLASS_BOUNDS[key]
        assert np.isclose(np.sqrt(low * high), CLASSES[key], rtol=1e-12)
    for a, b in zip("ABCDEFG", "BCDEFGH", strict=True):
        assert CLASSES[b] == 4 * CLASSES[a]  # one class = a factor 4 in PSD
        assert CLASS_BOUNDS[a][1] == CLASS_BOUNDS[b][0]


def test_spatial_psd_slope_and_reference():
    n = np.array([0.01, 0.1, 1.0])
    assert np.allclose(spatial_psd(n, "D"), 1024e-6 * np.array([100.0, 1.0, 0.01]), rtol=1e-12)
    assert np.allclose(spatial_psd(n, 1024e-6), spatial_psd(n, "d"))


def test_temporal_psd_is_eq1_and_keeps_variance():
    speed, f = 12.5, np.geomspace(0.5, 30.0, 7)
    eq1 = speed ** (2 - 1) * CLASSES["E"] * (0.1 / f) ** 2
    assert np.allclose(temporal_psd(f, speed, "E"), eq1, rtol=1e-12)
    # the same band holds the same variance in n and in f
    n = np.linspace(*ISO_BAND, 200001)
    var_n = np.trapezoid(spatial_psd(n, "E"), n)
    var_f = np.trapezoid(temporal_psd(n * speed, speed, "E"), n * speed)
    assert np.isclose(var_n, var_f, rtol=1e-10)


def test_coherence_eq3():
    assert coherence(0.0, 10.0) == 1.0
    assert np.isclose(coherence(2.0, 10.0), 0.5)
    assert np.isclose(coherence(4.0, 10.0, cutoff=0.1), 0.01 / (0.01 + 0.16))


def test_fft_synthesis_equals_literal_sum_of_cosines():
    kwargs = dict(road_class="G", speed=7.0, duration=8.0, dt=0.005, seed=11)
    fast, slow = road_profile(**kwargs), road_profile_sum_of_cosines(**kwargs)
    for name in ("right", "left", "right_rate", "left_rate"):
        a, b = getattr(fast, name), getattr(slow, name)
        assert np.abs(a - b).max() <= 1e-9 * np.abs(b).max(), name
    assert np.array_equal(fast.t, slow.t)


def test_same_seed_same_road_other_seed_other_road():
    a = road_profile("H", 10.0, 5.0, 1e-3, seed=4)
    b = road_profile("H", 10.0, 5.0, 1e-3, seed=4)
    c = road_profile("H", 10.0, 5.0, 1e-3, seed=5)
    assert np.array_equal(a.left, b.left)
    assert not np.allclose(a.right, c.right)


def test_rates_are_derivatives_of_the_heights():
    p = road_profile("C", 10.0, 20.0, 1e-4, seed=2)
    central = (p.right[2:] - p.right[:-2]) / (2 * p.dt)
    assert np.abs(central - p.right_rate[1:-1]).max() < 1e-4 * np.abs(p.right_rate).max()
    central = (p.left[2:] - p.left[:-2]) / (2 * p.dt)
    assert np.abs(central - p.left_rate[1:-1]).max() < 1e-4 * np.abs(p.left_rate).max()


def test_periodogram_equals_eq1_on_every_line():
    """Fig. 2: the lines sit on the periodogram's bins, so it returns Eq. 1 exactly."""
    speed, duration, dt = 10.0, 50.0, 1e-3
    p = road_profile("H", speed, duration, dt, seed=0)
    f, pxx = scipy.signal.periodogram(p.right, fs=1 / dt, window="boxcar", detrend=False)
    in_band = (f >= ISO_BAND[0] * speed) & (f <= ISO_BAND[1] * speed)
    expected = temporal_psd(f[in_band], speed, "H")
    assert np.allclose(pxx[in_band], expected, rtol=1e-9)
    assert pxx[~in_band].max() < 1e-20  # nothing outside the band
    _, pxx_left = scipy.signal.periodogram(p.left, fs=1 / dt, window="boxcar", detrend=False)
    assert np.median(pxx_left[in_band] / expected) == pytest.approx(1.0, abs=0.1)


def _band_ratio(p, dt, bands):
    f, p_right = scipy.signal.welch(p.right, fs=1 / dt, nperseg=8192)
    _, p_left = scipy.signal.welch(p.left, fs=1 / dt, nperseg=8192)
    _, msc = scipy.signal.coherence(p.right, p.left, fs=1 / dt, nperseg=8192)
    out = []
    for lo, hi in bands:
        m = (f >= lo) & (f < hi)
        gamma = coherence(f[m], p.speed).mean()
        out.append((p_left[m].mean() / p_right[m].mean(), msc[m].mean(), gamma, f[m].mean()))
    return out


BANDS = [(0.5, 1.0), (1.0, 2.0), (2.0, 4.0), (4.0, 8.0), (8.0, 16.0), (16.0, 28.0)]


def test_corrected_eq5_left_psd_equals_right_and_coherence_equals_gamma():
    speed, dt = 10.0, 1e-3
    p = road_profile("D", speed, 600.0, dt, seed=1)
    for ratio, msc, gamma, f_mid in _band_ratio(p, dt, BANDS):
        assert ratio == pytest.approx(1.0, abs=0.08), f"left/right PSD at {f_mid:.1f} Hz"
        # Welch's estimate of a low coherence is biased up, by about 1/(effective averages)
        assert msc == pytest.approx(gamma, abs=0.03), f"coherence at {f_mid:.1f} Hz"


def test_printed_eq5_doubles_the_left_track_at_high_frequency():
    speed, dt = 10.0, 1e-3
    p = road_profile("D", speed, 600.0, dt, seed=1, eq5="printed")
    ratio, msc, gamma, _ = _band_ratio(p, dt, BANDS)[-1]
    assert ratio == pytest.approx(2 - gamma, abs=0.05)  # (2 Gd - Gdc) / Gd
    assert msc == pytest.approx(1 / (2 - gamma), abs=0.02)  # and coherence tends to 1/2, not 0


def test_line_grid():
    lines = road_lines("A", 10.0, 100.0, 1e-3, seed=0)
    assert np.allclose(lines.f, lines.index / 100.0)
    assert lines.f.min() >= ISO_BAND[0] * 10 and lines.f.max() <= ISO_BAND[1] * 10
    # the two left terms hold the right track's power: b^2 + c^2 = a^2
    total = lines.coherent_amplitude**2 + lines.incoherent_amplitude**2
    assert np.allclose(total, lines.right_amplitude**2, rtol=1e-12)


def test_wheel_inputs_order_and_exact_delay():
    speed, dt, wheelbase = 9.0, 1e-3, 1.4033  # lag 0.155922 s: not a whole number of steps
    p = road_profile("H", speed, 6.0, dt, seed=8)
    z, z_rate = wheel_inputs(p, wheelbase)
    assert z.shape == z_rate.shape == (p.t.size, 4)
    assert np.array_equal(z[:, 0], p.right) and np.array_equal(z[:, 1], p.left)
    lag = wheelbase / speed
    before = p.t < lag
    assert np.all(z[before, 2:] == 0) and np.all(z_rate[before, 2:] == 0)
    # literal reference: the sums of cosines evaluated at t - lag
    lines = road_lines("H", speed, 6.0, dt, seed=8)
    tau = p.t[~before] - lag
    phase = 2j * np.pi * np.outer(tau, lines.f)
    right_delayed = (np.exp(phase) @ lines.right).real
    left_delayed = (np.exp(phase) @ lines.left).real
    left_rate_delayed = (np.exp(phase) @ (2j * np.pi * lines.f * lines.left)).real
    scale = np.abs(p.right).max()
    assert np.abs(z[~before, 3] - right_delayed).max() < 1e-9 * scale
    assert np.abs(z[~before, 2] - left_delayed).max() < 1e-9 * scale
    assert np.abs(z_rate[~before, 2] - left_rate_delayed).max() < 1e-9 * np.abs(p.left_rate).max()


def test_delay_by_whole_samples_is_a_shift():
    x = np.random.default_rng(0).standard_normal(64)
    x = np.fft.irfft(np.fft.rfft(x) * (np.arange(33) < 20))  # band-limited
    assert np.allclose(delay(x, 0.5, 1.5)[3:], x[:-3])


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(road_class="Z"), "road_class"),
        (dict(road_class=-1.0), "road_class"),
        (dict(speed=0.0), "speed"),
        (dict(speed=float("nan")), "speed"),
        (dict(duration=-1.0), "duration"),
        (dict(dt=0.0), "dt"),
        (dict(dt=float("inf")), "dt"),
        (dict(duration=0.001, dt=0.001), "dt must be below duration"),
        (dict(duration=1.0005, dt=0.001), "whole number of steps"),
        (dict(dt=0.02), r"use dt < 0\.0176"),
        (dict(eq5="as printed"), "eq5"),
    ],
)
def test_road_profile_bad_input(kwargs, match):
    args = dict(road_class="H", speed=10.0, duration=2.0, dt=0.001) | kwargs
    with pytest.raises(ValueError, match=match):
        road_profile(**args)


def test_bad_input_types_and_functions():
    with pytest.raises(TypeError, match="road_class"):
        road_profile(None, 10.0, 2.0, 0.001)
    with pytest.raises(TypeError, match="speed"):
        road_profile("A", "fast", 2.0, 0.001)
    with pytest.raises(ValueError, match="n must be"):
        spatial_psd([0.0, 0.1], "A")
    with pytest.raises(ValueError, match="f must be"):
        temporal_psd([-1.0], 10.0, "A")
    with pytest.raises(ValueError, match="cutoff"):
        coherence(1.0, 10.0, cutoff=0.0)
    p = road_profile("A", 10.0, 2.0, 0.001)
    with pytest.raises(ValueError, match="wheelbase"):
        wheel_inputs(p, 0.0)
    with pytest.raises(ValueError, match="wheelbase/speed"):
        wheel_inputs(p, 25.0)
    with pytest.raises(TypeError, match="profile"):
        wheel_inputs(p.right, 1.4)
