"""ISO 2631-1 weightings and evaluation methods."""

import numpy as np
import pytest

from bajanb.comfort import (
    HEALTH_ZONE_VDV,
    comfort_reaction,
    crest_factor,
    digital_response,
    equivalent_rms,
    exposure_vdv,
    health_guidance,
    mtvv,
    rms,
    running_rms,
    vdv,
    weight,
    weighting_filter,
    weighting_response,
)

# ISO 2631-1:1997 Table 3, weighting factors x 1000 (band limiting included)
TABLE_3 = {
    "Wk": {
        1.0: 482,
        2.0: 531,
        6.3: 1054,
        8.0: 1036,
        10.0: 988,
        12.5: 902,
        20.0: 636,
        31.5: 405,
        50.0: 246,
        80.0: 132,
    },
    "Wd": {0.5: 853, 1.0: 1011, 2.0: 890, 4.0: 512, 8.0: 253, 16.0: 125},
    "Wf": {0.1: 695, 0.125: 895, 0.16: 1006, 0.2: 992, 0.25: 854, 0.315: 619, 0.4: 384},
}


@pytest.mark.parametrize("curve", list(TABLE_3))
def test_weightings_reproduce_table_3(curve):
    f = np.array(list(TABLE_3[curve]))
    expected = np.array(list(TABLE_3[curve].values()))
    assert np.abs(np.abs(weighting_response(f, curve)) * 1000 - expected).max() <= 1.0


def test_weighting_factors_by_definition():
    # Wk: product of the four factors; check each limit
    f = np.array([1e-4, 1e4])
    low, high = np.abs(weighting_response(f, "Wk"))
    assert low < 1e-6 and high < 1e-3  # band-limited at both ends
    # Wd has no upward step: its plateau below 2 Hz is about 1
    assert np.abs(weighting_response(1.0, "Wd")) == pytest.approx(1.0, abs=0.02)


@pytest.mark.parametrize("curve", ["Wk", "Wd", "Wf"])
@pytest.mark.parametrize("fs", [200.0, 1000.0, 4096.0])
def test_digital_weighting_matches_analog_within_1_percent_to_fs_over_4(curve, fs):
    design = weighting_filter(fs, curve)
    f = np.geomspace(0.02, fs / 4, 600)
    analog = np.abs(weighting_response(f, curve))
    digital = np.abs(digital_response(f, design))
    assert np.abs(digital / analog - 1).max() < 0.01


@pytest.mark.parametrize("f0", [0.5, 4.0, 16.0, 63.0, 200.0])
def test_weight_of_a_sine_has_the_weighting_gain(f0):
    fs = 1000.0
    t = np.arange(60_000) / fs
    out = weight(np.sin(2 * np.pi * f0 * t), fs, "Wk")
    gain = np.sqrt(2) * rms(out[30_000:])
    assert gain == pytest.approx(np.abs(weighting_response(f0, "Wk")), rel=0.01)


def test_weight_of_white_noise_has_the_band_integral_power():
    fs = 1000.0
    x = np.random.default_rng(0).standard_normal(400_000)
    out = weight(x, fs, "Wk")
    f = np.linspace(0, fs / 2, 20001)
    expected = np.trapezoid(np.abs(weighting_response(f, "Wk")) ** 2, f) * 2 / fs
    assert rms(out[20_000:]) ** 2 == pytest.approx(expected, rel=0.02)


def test_evaluation_methods():
    fs = 100.0
    x = np.r_[np.zeros(100), 2.0 * np.ones(100)]
    assert rms(x) == pytest.approx(np.sqrt(2.0))
    assert running_rms(x, fs, 1.0).shape == (101,)
    assert mtvv(x, fs) == pytest.approx(2.0)
    assert vdv(x, fs) == pytest.approx((16.0 * 1.0) ** 0.25)
    assert crest_factor(x) == pytest.approx(2.0 / np.sqrt(2.0))
    # a sine's VDV: (3/8 A^4 T)^(1/4)
    t = np.arange(10_000) / 1000.0
    assert vdv(3.0 * np.sin(2 * np.pi * 5 * t), 1000.0) == pytest.approx(
        (3 / 8 * 81 * 10.0) ** 0.25, rel=1e-6
    )


def test_comfort_bands_overlap():
    assert comfort_reaction(0.2) == ("not uncomfortable",)
    assert comfort_reaction(0.315) == ("a little uncomfortable",)
    assert comfort_reaction(0.55) == ("a little uncomfortable", "fairly uncomfortable")
    assert comfort_reaction(1.3) == ("uncomfortable", "very uncomfortable")
    assert comfort_reaction(2.2) == ("very uncomfortable", "extremely uncomfortable")
    assert comfort_reaction(30.0) == ("extremely uncomfortable",)


def test_exposure_time_dependence():
    assert equivalent_rms(1.0, 2 * 3600, 8 * 3600) == pytest.approx(0.5)
    assert equivalent_rms(1.0, 2 * 3600, 8 * 3600, rule="B.2") == pytest.approx(0.5**0.5)
    assert exposure_vdv(1.0, 3600, 4 * 3600) == pytest.approx(4**0.25)
    assert health_guidance(a_w=0.3, duration=8 * 3600) == "below the caution zone"
    assert health_guidance(a_w=0.6, duration=8 * 3600) == "within the caution zone"
    assert health_guidance(a_w=1.0, duration=8 * 3600) == "above the caution zone"
    # 4 h: the zone moves up by sqrt(2) (Eq. B.1)
    assert health_guidance(a_w=1.0, duration=4 * 3600) == "within the caution zone"
    assert health_guidance(vdv_value=HEALTH_ZONE_VDV[0] - 0.1) == "below the caution zone"
    assert health_guidance(vdv_value=10.0) == "within the caution zone"


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: weighting_response(1.0, "Wb"), "curve"),
        (lambda: weight(np.ones(10), 100.0, "Wx"), "curve"),
        (lambda: weight(np.ones(10), 0.0), "fs"),
        (lambda: weight(np.ones(10), -5.0), "fs"),
        (lambda: weight(np.array([]), 100.0), "acceleration"),
        (lambda: weight(np.ones((10, 2, 2)), 100.0), "acceleration must be 1-D"),
        (lambda: weight(np.ones((0, 2)), 100.0), "acceleration"),
        (lambda: weight(np.r_[1.0, np.nan], 100.0), "acceleration must be finite"),
        (lambda: rms([]), "x must have"),
        (lambda: vdv(np.ones(3), fs=float("nan")), "fs"),
        (lambda: running_rms(np.ones(10), 10.0, window=2.0), "window"),
        (lambda: mtvv(np.ones(10), 10.0, window=0.0), "window"),
        (lambda: comfort_reaction(-0.1), "a_w"),
        (lambda: comfort_reaction(float("nan")), "a_w"),
        (lambda: equivalent_rms(1.0, 10.0, rule="B.3"), "rule"),
        (lambda: health_guidance(), "either"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_weight_works_along_axis_0_of_a_2d_array():
    rng = np.random.default_rng(3)
    signals = rng.standard_normal((3000, 3))
    together = weight(signals, 500.0, "Wd")
    for column in range(3):
        np.testing.assert_array_equal(together[:, column], weight(signals[:, column], 500.0, "Wd"))


def test_weighting_filter_warns_when_no_factor_meets_the_tolerance():
    with pytest.warns(RuntimeWarning, match="tolerance"):
        design = weighting_filter(1000.0, "Wk", tolerance=1e-9)
    assert design.factor == 64


def test_weighting_filter_is_cached_but_returns_copies():
    reference = weighting_filter(800.0, "Wk").sos.copy()
    weighting_filter(800.0, "Wk").sos[:] = 0.0  # a caller spoils its own copy
    np.testing.assert_array_equal(weighting_filter(800.0, "Wk").sos, reference)
