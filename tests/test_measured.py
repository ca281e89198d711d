"""From a logged run to the road class, the car's parameters and a setup (bajanb.measured)."""

import dataclasses
import warnings

import numpy as np
import pytest

from bajanb import BAJA, ConvergenceError, spectral_response, static_wheel_loads
from bajanb.comfort import crest_factor, mtvv, rms, vdv, weight
from bajanb.design import coilover_margins, scale_suspension, spring_check
from bajanb.droptest import drop_test
from bajanb.fullcar import suspension_rows, tire_damping, tire_stiffness
from bajanb.measured import (
    LOG_CHANNELS,
    SCALE_NAMES,
    TIRE_NAMES,
    Log,
    RoughnessFit,
    SuspensionFit,
    _RideModel,
    class_of,
    classify_profile,
    estimate_roughness,
    identify_suspension,
    optimise_setup,
    read_log,
    ride_report,
    static_sag,
    synthetic_log,
    synthetic_profile,
    write_log,
)
from bajanb.road import CLASS_BOUNDS, CLASSES, road_profile
from bajanb.setup_optimisation import (
    DEFAULT_LIMITS,
    LANDING_DT,
    _landing_on_four_tires,
    _quadratic,
    _quadratic_on_tracks,
    _SetupProblem,
    _track_factors,
)
from bajanb.spectral import road_transmissibility, wheel_input_spectrum


def write(tmp_path, text, name="log.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


def sine_csv(rows=300, fs=100.0, header="t,seat_az,fl_az"):
    lines = [header]
    for j in range(rows):
        t = j / fs
        lines.append(f"{t:.6f},{np.sin(2 * np.pi * t):.6f},{t:.6f}")
    return lines


# ----------------------------------------------------------------- read_log


def test_write_then_read_gives_the_log_back(tmp_path):
    log = synthetic_log(duration=10.0, fs=100.0, seed=1)
    write_log(log, tmp_path / "run.csv")
    back = read_log(tmp_path / "run.csv")
    assert back.fs == pytest.approx(100.0, rel=1e-9)
    assert set(back.channels) == set(log.channels)
    for name, values in log.channels.items():
        assert np.allclose(back.channels[name], values, rtol=1e-5, atol=1e-9 * np.abs(values).max())


def test_channels_and_units_are_selected_and_converted(tmp_path):
    lines = ["time_ms,seat_g,other"] + [f"{10 * j},{0.5},{j}" for j in range(300)]
    log = read_log(
        write(tmp_path, "\n".join(lines)),
        time="time_ms",
        channels=["seat_g"],
        units={"time_ms": "ms", "seat_g": "g"},
    )
    assert list(log.channels) == ["seat_g"]
    assert log.fs == pytest.approx(100.0)
    assert np.allclose(log.channels["seat_g"], 0.5 * 9.80665)


def test_a_missing_column_names_the_file_and_line_1(tmp_path):
    path = write(tmp_path, "\n".join(sine_csv()))
    with pytest.raises(ValueError, match=r"log.csv, line 1: no column 'rr_az'"):
        read_log(path, channels=["rr_az"])
    with pytest.raises(ValueError, match=r"line 1: no column 'time'"):
        read_log(path, time="time")


def test_text_in_a_number_field_names_line_and_column(tmp_path):
    lines = sine_csv()
    lines[5] = "0.040000,0.25,abc"
    with pytest.raises(ValueError, match=r"log.csv, line 6, column 3 \('fl_az'\): 'abc' is not"):
        read_log(write(tmp_path, "\n".join(lines)))


def test_time_that_does_not_increase_names_the_line(tmp_path):
    lines = sine_csv()
    lines[10] = lines[9]
    with pytest.raises(ValueError, match=r"line 11, column 1 \('t'\): time .* does not increase"):
        read_log(write(tmp_path, "\n".join(lines)))


def test_fewer_than_2_s_is_an_error(tmp_path):
    with pytest.raises(ValueError, match=r"log.csv: 1.99 s of data .* at least 2 s"):
        read_log(write(tmp_path, "\n".join(sine_csv(rows=200))))


def test_a_run_of_11_missing_values_is_an_error_naming_the_lines(tmp_path):
    lines = sine_csv()
    for row in range(20, 31):  # 11 rows: lines 21 to 31
        t, _, fl = lines[row].split(",")
        lines[row] = f"{t},,{fl}"
    with pytest.raises(ValueError, match=r"lines 21 to 31, column 2 \('seat_az'\): 11 missing"):
        read_log(write(tmp_path, "\n".join(lines)))


def test_a_short_missing_run_is_interpolated_with_a_warning_that_counts(tmp_path):
    lines = sine_csv()
    for row in range(40, 50):  # 10 rows of a linear channel
        t, seat, _ = lines[row].split(",")
        lines[row] = f"{t},{seat},nan"
    with pytest.warns(UserWarning, match=r"column 3 \('fl_az'\): interpolated 10 missing"):
        log = read_log(write(tmp_path, "\n".join(lines)))
    assert np.allclose(log.channels["fl_az"], log.t, atol=1e-6)  # the channel is t itself


def test_uneven_sampling_within_1_percent_is_resampled_to_the_mean_rate(tmp_path):
    rng = np.random.default_rng(0)
    t = np.cumsum(0.01 * (1 + 0.008 * rng.uniform(-1, 1, 400)))
    lines = ["t,x"] + [f"{a:.8f},{3 * a:.8f}" for a in t]
    log = read_log(write(tmp_path, "\n".join(lines)))
    assert log.fs == pytest.approx((t.size - 1) / (t[-1] - t[0]), rel=1e-9)
    assert np.allclose(np.diff(log.t), 1 / log.fs)
    assert np.allclose(log.channels["x"], 3 * log.t, atol=1e-6)


def test_uneven_sampling_above_1_percent_is_an_error(tmp_path):
    lines = sine_csv()
    t, seat, fl = lines[100].split(",")
    lines[100] = f"{float(t) + 0.002:.6f},{seat},{fl}"
    with pytest.raises(ValueError, match=r"line 101, column 1 \('t'\): the time step .* % off"):
        read_log(write(tmp_path, "\n".join(lines)))


def test_a_row_with_a_missing_field_names_the_line(tmp_path):
    lines = sine_csv()
    lines[7] = "0.060000,0.3"
    with pytest.raises(ValueError, match=r"log.csv, line 8: 2 fields, the header has 3"):
        read_log(write(tmp_path, "\n".join(lines)))


def test_a_quoted_field_holding_the_delimiter_is_one_field(tmp_path):
    # with a quote in the file the fields are csv's, not the delimiters counted
    lines = sine_csv()
    lines[0] = '"t","seat_az","fl_az"'
    lines[5] = '"0.040000","0,5","0.04"'
    with pytest.raises(ValueError, match=r"line 6, column 2 \('seat_az'\): '0,5' is not"):
        read_log(write(tmp_path, "\n".join(lines)))
    lines[7] = '"0.060000","0.3"'  # a short row is still named, quoted
    with pytest.raises(ValueError, match=r"log.csv, line 8: 2 fields, the header has 3"):
        read_log(write(tmp_path, "\n".join(lines)))


def test_write_log_returns_the_path_it_wrote(tmp_path):
    log = read_log(write(tmp_path, "\n".join(sine_csv())))
    written = write_log(log, str(tmp_path / "again.csv"))
    assert written == tmp_path / "again.csv" and written.is_file()
    assert np.array_equal(read_log(written).channels["fl_az"], log.channels["fl_az"])


def test_unknown_units_name_the_argument(tmp_path):
    path = write(tmp_path, "\n".join(sine_csv()))
    with pytest.raises(ValueError, match=r"units\['seat_az'\]"):
        read_log(path, units={"seat_az": "furlong"})
    with pytest.raises(ValueError, match=r"units\['nope'\]"):
        read_log(path, units={"nope": "g"})


def test_a_comment_line_above_the_header_is_skipped(tmp_path):
    lines = ["# logger 7, firmware 2.1", *sine_csv()]
    lines.insert(50, "# lap 2")  # and one between the rows
    log = read_log(write(tmp_path, "\n".join(lines)), comment="#")
    assert log.t.size == 300 and log.fs == pytest.approx(100.0)
    assert np.allclose(log.channels["fl_az"], log.t, atol=1e-6)
    with pytest.raises(ValueError, match=r"line 2: 3 fields.*pass comment='#'"):  # without it
        read_log(write(tmp_path, "\n".join(lines)))


def test_a_pt_br_export_with_semicolons_and_decimal_commas(tmp_path):
    lines = [line.replace(",", ";").replace(".", ",") for line in sine_csv()]
    assert lines[1] == "0,000000;0,000000;0,000000"
    log = read_log(write(tmp_path, "\n".join(lines)), delimiter=";", decimal=",")
    plain = read_log(write(tmp_path, "\n".join(sine_csv()), "plain.csv"))
    assert log.fs == pytest.approx(100.0)
    for name in ("seat_az", "fl_az"):
        assert np.array_equal(log.channels[name], plain.channels[name])
    lines[9] = "0,080000;0,5;abc"
    with pytest.raises(ValueError, match=r"line 10, column 3 \('fl_az'\): 'abc' is not"):
        read_log(write(tmp_path, "\n".join(lines)), delimiter=";", decimal=",")


def test_a_single_dropped_row_is_filled_with_a_warning_that_says_where(tmp_path):
    lines = sine_csv()
    del lines[101]  # the row at t = 1.00 s
    with pytest.warns(
        UserWarning, match=r"1 dropped row\(s\) .* before line 102 \(1 row\(s\) after 0.99 s"
    ):
        log = read_log(write(tmp_path, "\n".join(lines)))
    assert log.t.size == 300 and log.fs == pytest.approx(100.0)
    assert np.allclose(log.channels["fl_az"], log.t, atol=1e-6)  # a linear channel, exact
    assert log.channels["seat_az"][100] == pytest.approx(np.sin(2 * np.pi), abs=1e-3)


def test_eleven_dropped_rows_are_too_many_and_name_the_lines(tmp_path):
    lines = sine_csv()
    del lines[101:112]
    with pytest.raises(ValueError, match=r"line 102, column 1 \('t'\): time jumps 12 steps"):
        read_log(write(tmp_path, "\n".join(lines)))


def test_a_dataframe_reads_as_its_csv_and_errors_name_the_row():
    pandas = pytest.importorskip("pandas")
    t = np.arange(300) / 100.0
    frame = pandas.DataFrame({"t": t, "seat_az": np.sin(2 * np.pi * t), "fl_az": t})
    log = read_log(frame)
    assert log.source == "DataFrame" and log.fs == pytest.approx(100.0)
    assert np.array_equal(log.channels["seat_az"], np.sin(2 * np.pi * t))
    frame["fl_az"] = frame["fl_az"].astype(object)
    frame.loc[7, "fl_az"] = "abc"
    with pytest.raises(ValueError, match=r"DataFrame, row 8, column 3 \('fl_az'\): 'abc' is"):
        read_log(frame)


def test_offsets_are_in_the_columns_own_unit(tmp_path):
    lines = ["t,az_g"] + [f"{j / 100},{1 + 0.1 * np.sin(j / 10):.6f}" for j in range(300)]
    log = read_log(write(tmp_path, "\n".join(lines)), units={"az_g": "g"}, offsets={"az_g": 1.0})
    expected = 0.1 * np.sin(np.arange(300) / 10) * 9.80665  # the +1 g at rest removed
    assert np.allclose(log.channels["az_g"], expected, atol=1e-5)
    with pytest.raises(ValueError, match=r"offsets\['nope'\]"):
        read_log(write(tmp_path, "\n".join(lines)), offsets={"nope": 1.0})
    with pytest.raises(TypeError, match=r"offsets\['az_g'\]"):
        read_log(write(tmp_path, "\n".join(lines)), offsets={"az_g": True})


# ----------------------------------------------------------------- ride_report


def test_ride_report_is_bajanb_comfort_on_the_seat_channel():
    log = synthetic_log(duration=60.0, fs=200.0, seed=3)
    report = ride_report(log, seat="seat_az", exposure_hours=2.0)
    a_w = weight(log.channels["seat_az"] - log.channels["seat_az"].mean(), 200.0, "Wk")
    assert report.a_w == pytest.approx(rms(a_w))
    assert report.vdv == pytest.approx(vdv(a_w, 200.0))
    assert report.mtvv == pytest.approx(mtvv(a_w, 200.0))
    assert report.crest_factor == pytest.approx(crest_factor(a_w))
    assert report.exposure_vdv == pytest.approx(report.vdv * (2 * 3600 / 60.0) ** 0.25)
    text = str(report)
    for word in ("a_w", "VDV", "MTVV", "crest", "Annex C", "health"):
        assert word in text


def test_ride_report_of_a_stationary_log_agrees_with_the_frequency_domain():
    log = synthetic_log(road="C", duration=300.0, fs=200.0, noise=0.0, seed=4)
    model = spectral_response("C", 10.0, curve="Wk").weighted_acceleration_rms[0]
    assert ride_report(log).a_w == pytest.approx(model, rel=0.02)


def test_ride_report_errors_name_the_argument():
    log = synthetic_log(duration=10.0, seed=0)
    with pytest.raises(ValueError, match="seat must name a channel"):
        ride_report(log, seat="driver")
    with pytest.raises(ValueError, match="exposure_hours"):
        ride_report(log, exposure_hours=-1.0)
    with pytest.raises(TypeError, match="log must be a Log"):
        ride_report({"seat_az": [0.0]})


# ----------------------------------------------------------------- classify_profile


@pytest.mark.parametrize("waviness", [1.8, 2.0, 2.2])
@pytest.mark.parametrize("road_class", list(CLASSES))
def test_profile_classification_is_exact_for_every_class_and_waviness(road_class, waviness):
    height = synthetic_profile(road_class, 1000.0, 0.05, waviness=waviness, seed=ord(road_class))
    fit = classify_profile(height, 0.05)
    assert isinstance(fit, RoughnessFit)
    assert fit.road_class == road_class
    assert abs(fit.gd_n0 / CLASSES[road_class] - 1) < 0.10
    assert abs(fit.waviness - waviness) < 0.05


def test_the_package_road_sampled_in_space_is_classified_too():
    profile = road_profile("F", speed=1.0, duration=1000.0, dt=0.05, seed=8)  # x = t at 1 m/s
    fit = classify_profile(profile.left, 0.05)
    assert fit.road_class == "F"
    assert abs(fit.gd_n0 / CLASSES["F"] - 1) < 0.10 and abs(fit.waviness - 2) < 0.05
    assert fit.band[0] >= 0.011 and fit.band[1] <= 2.83
    assert np.allclose(fit.model([0.1]), fit.gd_n0)


def test_class_of_uses_the_iso_bounds():
    for name, (low, high) in CLASS_BOUNDS.items():
        assert class_of(low * 1.0001 if low else 1e-9) == name
        assert class_of(min(high, 1e3) * 0.9999) == name


def test_classify_profile_errors_name_the_argument():
    with pytest.raises(ValueError, match="dx"):
        classify_profile(np.zeros(1000), -0.05)
    with pytest.raises(ValueError, match="height"):
        classify_profile(np.r_[np.zeros(999), np.nan], 0.05)
    with pytest.raises(ValueError, match="too short"):
        classify_profile(np.random.default_rng(0).standard_normal(200), 0.05)


# ----------------------------------------------------------------- estimate_roughness


@pytest.mark.parametrize(
    ("road_class", "channel"),
    [("B", "body_az"), ("D", "fl_az"), ("F", "body_az"), ("H", "rr_az"), ("E", "seat_az")],
)
def test_roughness_from_5_min_of_response_with_5_percent_noise(road_class, channel):
    log = synthetic_log(road=road_class, duration=300.0, noise=0.05, seed=ord(road_class))
    estimate = estimate_roughness(log.channels[channel], log.fs, 10.0, LOG_CHANNELS[channel])
    truth = CLASSES[road_class]
    assert abs(estimate.gd_n0 / truth - 1) < 0.10
    assert estimate.road_class == road_class
    assert estimate.interval[0] <= truth <= estimate.interval[1]
    assert road_class in estimate.classes


@pytest.mark.parametrize("speed", [14.0, 16.0])
def test_roughness_from_the_upright_above_the_road_band_reaching_30_hz(speed):
    # 2.83 cycles/m x speed > 30 Hz: the noise floor was read on road content (0.63 and
    # 0.60 of the truth at 14 and 16 m/s before it was read above the road band's top)
    log = synthetic_log(road="D", speed=speed, duration=300.0, noise=0.05, seed=3)
    estimate = estimate_roughness(log.channels["fl_az"], log.fs, speed, "front_left")
    truth = CLASSES["D"]
    assert abs(estimate.gd_n0 / truth - 1) < 0.10
    assert estimate.interval[0] <= truth <= estimate.interval[1]


def test_estimate_roughness_errors_name_the_argument():
    x = np.random.default_rng(0).standard_normal(30000)
    with pytest.raises(ValueError, match="name must be one of"):
        estimate_roughness(x, 100.0, 10.0, "bonnet")
    with pytest.raises(ValueError, match="speed"):
        estimate_roughness(x, 100.0, 0.0, "body")
    with pytest.raises(ValueError, match="band top"):
        estimate_roughness(x, 100.0, 10.0, "body", band=(1.0, 60.0))
    with pytest.raises(ValueError, match="acceleration"):
        estimate_roughness(x[:100], 100.0, 10.0, "body")


# ----------------------------------------------------------------- identify_suspension

HIDDEN_CARS = [
    dict(front_stiffness=1.6, rear_stiffness=0.6, front_damping=0.7, rear_damping=1.8),
    dict(front_stiffness=0.55, rear_stiffness=1.9, front_damping=1.4, rear_damping=0.5),
    dict(front_stiffness=1.2, rear_stiffness=1.3, front_damping=0.5, rear_damping=2.0),
]


@pytest.mark.parametrize("case", range(len(HIDDEN_CARS)))
def test_identification_of_a_hidden_car_from_20_min_with_5_percent_noise(case):
    truth = HIDDEN_CARS[case]
    hidden = scale_suspension(BAJA, **truth)
    log = synthetic_log(hidden, road="D", duration=1200.0, noise=0.05, seed=100 + case)
    fit = identify_suspension(log, 10.0, "D")
    assert isinstance(fit, SuspensionFit)
    assert tuple(fit.scales) == SCALE_NAMES == tuple(fit.intervals)
    for name, value in truth.items():
        assert abs(fit.scales[name] / value - 1) < 0.05, name
        low, high = fit.intervals[name]
        assert low <= value <= high, name
    assert fit.params.front_suspension_stiffness == pytest.approx(
        BAJA.front_suspension_stiffness * fit.scales["front_stiffness"]
    )


ROUGHNESS_CASES = [  # hidden car, the road's Gd(n0) in m^3, where the fit starts
    (
        dict(front_stiffness=1.6, rear_stiffness=0.6, front_damping=0.7, rear_damping=1.8),
        2500e-6,
        "D",
    ),
    (
        dict(front_stiffness=0.7, rear_stiffness=1.5, front_damping=1.3, rear_damping=0.6),
        700e-6,
        None,
    ),
    (
        dict(front_stiffness=1.25, rear_stiffness=0.8, front_damping=0.75, rear_damping=1.4),
        1500e-6,
        "estimate",
    ),
]


@pytest.mark.parametrize("case", range(len(ROUGHNESS_CASES)))
def test_identification_with_the_road_unknown_too(case):
    truth, gd_n0, start = ROUGHNESS_CASES[case]
    log = synthetic_log(
        scale_suspension(BAJA, **truth), road=gd_n0, duration=1200.0, seed=40 + case
    )
    if start == "estimate":  # the section-3 way: Table 2's car, the body channel
        start = estimate_roughness(log.channels["body_az"], log.fs, 10.0, "body").gd_n0
    fit = identify_suspension(log, 10.0, start, fit_roughness=True)
    assert tuple(fit.scales) == SCALE_NAMES == tuple(fit.intervals)
    for name, value in truth.items():
        assert abs(fit.scales[name] / value - 1) < 0.05, name
        low, high = fit.intervals[name]
        assert low <= value <= high, name
    assert abs(fit.roughness / gd_n0 - 1) < 0.1
    low, high = fit.roughness_interval
    assert low <= gd_n0 <= high


def test_a_known_road_is_kept_and_has_no_interval():
    log = synthetic_log(scale_suspension(BAJA, 1.4, 0.7, 0.8, 1.5), duration=600.0, seed=5)
    fit = identify_suspension(log, 10.0, 900e-6)
    assert fit.roughness == 900e-6 and fit.roughness_interval is None


def test_identification_on_a_speed_channel_and_fewer_channels():
    hidden = scale_suspension(BAJA, 0.8, 1.25, 1.3, 0.75)
    log = synthetic_log(hidden, road="E", duration=1200.0, seed=7)
    channels = {"body_az": "body", "fl_az": "front_left", "rl_az": "rear_left"}
    fit = identify_suspension(log, "speed", "E", channels=channels)
    for name, value in zip(SCALE_NAMES, (0.8, 1.25, 1.3, 0.75), strict=True):
        low, high = fit.intervals[name]
        assert low <= value <= high, name


def test_identification_with_the_tire_stiffness_too():
    hidden = dataclasses.replace(
        scale_suspension(BAJA, 1.4, 0.7, 0.8, 1.5),
        front_tire_stiffness=1.15 * BAJA.front_tire_stiffness,
        rear_tire_stiffness=0.9 * BAJA.rear_tire_stiffness,
    )
    log = synthetic_log(hidden, road="D", duration=1200.0, seed=1)
    fit = identify_suspension(log, 10.0, "D", tire=True)
    truth = dict(zip(SCALE_NAMES + TIRE_NAMES, (1.4, 0.7, 0.8, 1.5, 1.15, 0.9), strict=True))
    assert set(fit.scales) == set(truth)
    for name, value in truth.items():
        assert abs(fit.scales[name] / value - 1) < 0.05, name
    assert fit.params.rear_tire_stiffness == pytest.approx(
        BAJA.rear_tire_stiffness * fit.scales["rear_tire_stiffness"]
    )


def test_auto_spectra_alone_identify_less_precisely():
    hidden = scale_suspension(BAJA, **HIDDEN_CARS[0])
    log = synthetic_log(hidden, road="D", duration=1200.0, seed=100)
    auto = identify_suspension(log, 10.0, "D", cross_spectra=False)
    both = identify_suspension(log, 10.0, "D")
    for name, value in HIDDEN_CARS[0].items():
        assert abs(auto.scales[name] / value - 1) < 0.10, name
    widths = [
        np.log(f.intervals["front_stiffness"][1] / f.intervals["front_stiffness"][0])
        for f in (auto, both)
    ]
    assert widths[0] > widths[1]  # the cross-spectra carry information of their own


def test_a_run_that_does_not_converge_says_so_and_returns_nothing():
    log = synthetic_log(scale_suspension(BAJA, 1.5, 0.7, 0.8, 1.3), duration=300.0, seed=2)
    message = r"did not converge after \d+ evaluations \(max_nfev=2\)"
    with pytest.raises(ConvergenceError, match=message):
        identify_suspension(log, 10.0, "D", max_nfev=2)


def test_a_car_outside_the_search_range_is_refused_not_half_fitted():
    log = synthetic_log(scale_suspension(BAJA, 1.0, 1.0, 30.0, 1.0), duration=300.0, seed=2)
    message = r"ran into the search limit \(x10 or /10\) on .*no car in the range"
    with pytest.raises(ConvergenceError, match=message):
        identify_suspension(log, 10.0, "D")


def test_fewer_channels_give_wider_intervals_that_still_cover_the_truth():
    log = synthetic_log(duration=300.0, seed=2)
    seat_only = identify_suspension(log, 10.0, "D", channels={"seat_az": "seat"})
    all_six = identify_suspension(log, 10.0, "D")
    for name in SCALE_NAMES:
        width = np.log(np.divide(*seat_only.intervals[name][::-1]))
        assert width > np.log(np.divide(*all_six.intervals[name][::-1])), name
        assert seat_only.intervals[name][0] <= 1.0 <= seat_only.intervals[name][1], name


def test_identify_errors_name_the_argument():
    log = synthetic_log(duration=300.0, seed=2)
    with pytest.raises(ValueError, match="channels: no channel 'x_az'"):
        identify_suspension(log, 10.0, "D", channels={"x_az": "body"})
    with pytest.raises(ValueError, match="road_class"):
        identify_suspension(log, 10.0, "Z")
    with pytest.raises(ValueError, match="speed names no channel"):
        identify_suspension(log, "gps", "D")
    with pytest.raises(ValueError, match="segment"):
        identify_suspension(log, 10.0, "D", segment=200.0)


# ----------------------------------------------------------------- optimise_setup


def test_the_fast_ride_model_is_spectral_response():
    model = _RideModel("C", [5.0, 12.0], BAJA, 300)
    seat, travel, tire, sag = model.metrics(np.ones(4))
    for k, speed in enumerate([5.0, 12.0]):
        reference = spectral_response("C", speed, curve="Wk", points=8000)
        assert seat[k] == pytest.approx(reference.weighted_acceleration_rms[0], rel=1e-4)
        assert np.allclose(travel[k], reference.suspension_travel_rms, rtol=1e-4)
        assert np.allclose(tire[k], reference.tire_load_rms / static_wheel_loads(), rtol=1e-4)
    assert np.allclose(sag, static_sag(BAJA))


def _metrics_by_solving(model, scales):
    """_RideModel.metrics the direct way: road_transmissibility's solve at each frequency."""
    car = scale_suspension(model.params, *scales)
    H_all = road_transmissibility(model.f, car)
    kt, ct = tire_stiffness(car), tire_damping(car)
    seat, travel, tire, start = [], [], [], 0
    for f, S, wk in model.grids:
        H = H_all[start : start + f.size]
        start += f.size
        seat_psd = _quadratic(H[:, :1, :], S)[:, 0]
        seat.append(np.sqrt(np.trapezoid(seat_psd * (2 * np.pi * f) ** 4 * wk, f)))
        travel.append(np.sqrt(np.trapezoid(_quadratic(suspension_rows(car) @ H, S), f, axis=0)))
        F = (kt + 2j * np.pi * f[:, None] * ct)[:, :, None] * (np.eye(4) - H[:, 4:8, :])
        tire.append(np.sqrt(np.trapezoid(_quadratic(F, S), f, axis=0)) / static_wheel_loads(car))
    return np.array(seat), np.array(travel), np.array(tire), static_sag(car)


@pytest.mark.parametrize(
    "scales",
    [
        (1, 1, 1, 1),
        (0.25, 0.25, 4, 4),
        (4, 4, 0.25, 0.25),
        (4, 0.25, 0.25, 4),
        (1.3, 0.8, 0.7, 1.2),
    ],
)
def test_the_modal_ride_model_is_the_solved_transmissibility_to_1e_11(scales):
    model = _RideModel("D", [4.0, 12.0], BAJA, 300)
    fast = model.metrics(np.array(scales, dtype=float))
    for got, expected in zip(fast, _metrics_by_solving(model, scales), strict=True):
        assert np.allclose(got, expected, rtol=1e-11, atol=0.0)


@pytest.mark.parametrize("wheelbase", [1.4, 0.0])
def test_the_quadratic_on_the_two_tracks_is_the_one_on_the_wheel_spectrum(wheelbase):
    f = np.geomspace(0.01, 80.0, 400)  # beyond the road band too (gd = 0 there)
    S = wheel_input_spectrum(f, 9.0, "D", wheelbase)
    rng = np.random.default_rng(2)
    T = rng.standard_normal((f.size, 9, 4)) + 1j * rng.standard_normal((f.size, 9, 4))
    expected = _quadratic(T, S)
    got = _quadratic_on_tracks(T, _track_factors(S))
    assert np.allclose(got, expected, rtol=1e-12, atol=1e-15 * np.abs(expected).max())
    assert np.all(got[f > 2.83 * 9.0] == 0.0)  # above the ISO band: no road


def test_the_closed_form_landing_is_drop_tests_while_the_tires_push():
    rng = np.random.default_rng(11)
    kept = left = 0
    for k, scales in enumerate(np.exp(rng.uniform(np.log(0.25), np.log(1.5), (40, 4)))):
        car = scale_suspension(BAJA, *scales)
        height = (0.6, 0.3, 0.0, 1.2)[k % 4]
        duration = np.sqrt(2 * height / 9.80665) + 0.4
        fast = _landing_on_four_tires(car, height, duration, LANDING_DT)
        run = drop_test(car, height, duration, LANDING_DT)
        after = run.t > run.first_contact + LANDING_DT
        if fast is None:  # a tire leaves the ground (or the step holds no consistent set)
            left += 1
            assert np.any(run.tire_force[after] == 0.0)
            continue
        kept += 1
        peak = run.compression.max(axis=0)
        assert np.all(run.tire_force[after] > 0)
        assert np.allclose(fast, peak, rtol=0.0, atol=1e-9 * max(np.abs(peak).max(), 1e-3))
    assert kept >= 10 and left >= 5


def test_static_sag_carries_the_sprung_weight():
    for car in (BAJA, scale_suspension(BAJA, 2.0, 0.5)):
        springs = np.r_[[car.front_suspension_stiffness] * 2, [car.rear_suspension_stiffness] * 2]
        sprung_weight = (car.seat_mass + car.body_mass) * 9.80665
        assert np.sum(springs * static_sag(car)) == pytest.approx(sprung_weight, rel=1e-9)


@pytest.fixture(scope="module")
def setup():
    return optimise_setup(BAJA, "C", [5.0, 10.0, 15.0])


def _meets_the_coilover_limits(result, road, speeds):
    """Recompute every limit of `result` from its car, preload and the drop test."""
    limits, car = result.limits, result.params
    check = spring_check(car, result.preload)
    travel = np.repeat(limits["travel"], 2)
    sigma3 = 3 * _RideModel(road, speeds, car, 300).metrics(np.ones(4))[1].max(axis=0)
    assert np.allclose(check.sag + result.bump_travel, travel)  # droop + bump = the travel
    assert np.all(check.sag >= sigma3 * (1 - 1e-6)), "the wheel tops out"
    assert np.all(result.bump_travel >= sigma3 * (1 - 1e-6)), "bump travel"
    assert np.all(result.preload >= 0)
    rates = np.repeat([car.front_suspension_stiffness, car.rear_suspension_stiffness], 2)
    assert np.all(result.preload / rates + travel <= np.repeat(limits["coil_bind"], 2) + 1e-9)
    assert result.bottom_out_height >= limits["drop_height"] * (1 - 1e-2)
    assert np.allclose(result.ride_frequency, check.ride_frequency)


@pytest.mark.slow
def test_the_optimum_is_better_than_the_baseline_and_meets_every_limit(setup):
    limits = setup.limits
    assert setup.seat_aw < setup.baseline["seat_aw"]
    _meets_the_coilover_limits(setup, "C", [5.0, 10.0, 15.0])
    assert set(setup.scales) == set(SCALE_NAMES)
    low, high = limits["scales"]
    assert all(low * 0.999 <= v <= high * 1.001 for v in setup.scales.values())
    model = _RideModel("C", [5.0, 10.0, 15.0], BAJA, 300)
    seat = model.metrics(np.array([setup.scales[n] for n in SCALE_NAMES]))[0]
    assert setup.seat_aw == pytest.approx(np.sqrt(np.mean(seat**2)), rel=1e-9)


def test_table_2_on_class_e_at_30_kmh_has_a_setup_under_the_default_limits():
    best = optimise_setup(BAJA, "E", [30 / 3.6], confirm=False, pareto_points=2)
    _meets_the_coilover_limits(best, "E", [30 / 3.6])
    assert best.bottom_out_height >= DEFAULT_LIMITS["drop_height"] == 0.6
    assert best.preload.shape == (4,) and best.seat_aw < best.baseline["seat_aw"]


@pytest.mark.slow
def test_no_feasible_neighbour_improves_on_the_optimum(setup):
    problem = _SetupProblem(_RideModel("C", [5.0, 10.0, 15.0], BAJA, 300), setup.limits)
    x = np.log([setup.scales[n] for n in SCALE_NAMES])
    rng = np.random.default_rng(0)
    tried = 0
    for _ in range(30):
        y = np.clip(x + rng.normal(0, 0.03, 4), *np.log(setup.limits["scales"]))
        if problem.margin(y).min() >= 0:
            tried += 1
            assert problem.comfort(y) >= setup.seat_aw * (1 - 1e-3)
    assert tried > 0


@pytest.mark.slow
def test_the_pareto_front_trades_comfort_for_road_holding(setup):
    seat, tire = setup.pareto_seat_aw, setup.pareto_tire_load
    assert seat.size >= 4 and np.all(np.diff(tire) > 0)
    assert np.all(np.diff(seat) < 0)  # a tighter tire-load bound costs comfort
    assert seat[-1] == pytest.approx(setup.seat_aw, rel=1e-6)


@pytest.mark.slow
def test_the_chosen_point_is_confirmed_in_the_time_domain_within_2_percent(setup):
    assert setup.time_domain_difference < 0.02
    assert np.allclose(setup.time_domain_seat_aw, setup.seat_aw_per_speed, rtol=0.02)


def test_limits_that_no_setup_meets_name_the_binding_limit():
    with pytest.raises(ValueError, match=r"limits\['tire_load'\]"):
        optimise_setup(BAJA, "E", [30 / 3.6], limits={"tire_load": 1 / 3}, confirm=False)
    with pytest.raises(ValueError, match=r"limits\['travel'\]"):
        optimise_setup(
            BAJA, "C", [10.0], limits={"travel": 0.01, "scales": (0.8, 1.25)}, confirm=False
        )
    with pytest.raises(ValueError, match=r"limits\['drop_height'\]"):
        limits = {"drop_height": 1.5, "travel": 0.1, "scales": (0.8, 1.25)}
        optimise_setup(BAJA, "C", [10.0], limits=limits, confirm=False, pareto_points=2)


def test_spring_check_is_the_spreadsheet():
    # hand numbers, Table 2's front right: 638.06 N on the tire, 9.72 kg of wheel
    sprung = 638.06118 - 9.72 * 9.80665  # N on the spring
    check = spring_check(BAJA, preload=[100.0, 0.0, 0.0, 0.0])
    assert check.corner_mass[0] == pytest.approx(sprung / 9.80665, rel=1e-6)  # 55.34 kg
    assert check.ride_frequency[0] == pytest.approx(2.5696, abs=1e-3)  # sqrt(14420 / 55.34) / 2 pi
    assert check.free_sag[0] == pytest.approx(0.037638, abs=1e-6)  # 542.74 N / 14420 N/m
    assert check.sag[0] == pytest.approx((sprung - 100.0) / 14420.0, rel=1e-6)  # 30.7 mm
    assert np.allclose(check.free_sag, static_sag(BAJA))
    assert spring_check(BAJA, preload=1e4).sag.max() == 0.0  # topped out


def test_coilover_margins_bracket_the_ride_height():
    margins, sag = coilover_margins([0.1] * 4, [0.03] * 4, [0.08] * 4, [0.25] * 4, [0.3] * 4)
    # sag in [max(0.03, 0.1 + 0.25 - 0.3), min(0.25 - 0.08, 0.1)] = [0.05, 0.1]
    assert np.allclose(sag, 0.075)
    assert np.allclose(margins["droop"], (0.1 - 0.03) / 0.25)
    stiff, _ = coilover_margins([0.02] * 4, [0.03] * 4, [0.08] * 4, [0.25] * 4, [0.3] * 4)
    assert stiff["droop"].max() < 0  # too stiff to sag 3 sigma even with no preload


def test_optimise_setup_errors_name_the_argument():
    with pytest.raises(ValueError, match="objective"):
        optimise_setup(BAJA, "C", [10.0], objective="lap_time")
    with pytest.raises(ValueError, match="limits: unknown key 'stroke'"):
        optimise_setup(BAJA, "C", [10.0], limits={"stroke": 0.1})
    with pytest.raises(ValueError, match="speeds"):
        optimise_setup(BAJA, "C", [-1.0])
    with pytest.raises(ValueError, match=r"limits\['travel'\]"):
        optimise_setup(BAJA, "C", [10.0], limits={"travel": -0.1})
    with pytest.raises(ValueError, match=r"limits\['coil_bind'\]"):
        optimise_setup(BAJA, "C", [10.0], limits={"coil_bind": 0.1})


def test_the_optimum_at_ftol_1e_7_is_the_one_at_1e_10_to_what_the_notebooks_print(monkeypatch):
    """OPTIMUM_FTOL (1e-7, and the last Pareto point started from the road-holding optimum)
    against the former 1e-10: notebook 09's call, whose scales, a_w, preloads and bump
    travels the notebook prints to 2 figures, N and mm."""
    from bajanb import setup_optimisation

    def run():
        return optimise_setup(
            BAJA,
            "D",
            [10.0],
            limits={"tire_load": 1 / 3},
            pareto_points=2,
            confirm=False,
            points=200,
        )

    fast = run()
    monkeypatch.setattr(setup_optimisation, "OPTIMUM_FTOL", 1e-10)
    strict = run()
    assert fast.evaluations < strict.evaluations
    for name, value in strict.scales.items():
        assert fast.scales[name] == pytest.approx(value, rel=1e-3), name
    assert fast.seat_aw == pytest.approx(strict.seat_aw, rel=1e-5)
    assert fast.tire_load_ratio == pytest.approx(strict.tire_load_ratio, rel=1e-5)
    assert np.allclose(fast.pareto_seat_aw, strict.pareto_seat_aw, rtol=1e-4)
    assert np.allclose(fast.pareto_tire_load, strict.pareto_tire_load, rtol=1e-4)
    assert np.allclose(fast.preload, strict.preload, atol=0.5)  # N, printed rounded to 1 N
    assert np.allclose(fast.bump_travel, strict.bump_travel, atol=5e-4)  # m, printed in mm
    assert fast.binding == strict.binding
    assert abs(fast.bottom_out_height - strict.bottom_out_height) < 0.005


def test_the_road_holding_objective_gives_the_other_end_of_the_front():
    best = optimise_setup(BAJA, "C", [10.0], objective="tire_load", confirm=False, pareto_points=2)
    comfort = optimise_setup(BAJA, "C", [10.0], confirm=False, pareto_points=2)
    assert best.tire_load_ratio <= comfort.tire_load_ratio
    assert best.tire_load_ratio == pytest.approx(comfort.pareto_tire_load[0], rel=1e-3)


def test_log_validates_its_fields():
    with pytest.raises(ValueError, match=r"channels\['x'\]"):
        Log(np.arange(10.0), 1.0, {"x": np.zeros(3)})
    with pytest.raises(ValueError, match="fs"):
        Log(np.arange(10.0), 0.0, {})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(KeyError, match="no channel 'y'"):
            Log(np.arange(10.0), 1.0, {"x": np.zeros(10)}).channel("y")


def test_example_scales_are_the_hidden_car_of_the_example_log():
    from bajanb.design import scale_suspension
    from bajanb.measured import (
        EXAMPLE_ROAD,
        EXAMPLE_SCALES,
        EXAMPLE_SPEED,
        example_log,
        synthetic_log,
    )

    assert set(EXAMPLE_SCALES) == {
        "front_stiffness",
        "rear_stiffness",
        "front_damping",
        "rear_damping",
    }
    car = scale_suspension(BAJA, **EXAMPLE_SCALES)
    log = example_log(duration=20.0, seed=5)
    again = synthetic_log(car, EXAMPLE_ROAD, EXAMPLE_SPEED, 20.0, 100.0, seed=5)
    for name in log.channels:
        np.testing.assert_array_equal(log.channels[name], again.channels[name])
    # and not Table 2's car: the hidden car differs
    table_2 = synthetic_log(BAJA, EXAMPLE_ROAD, EXAMPLE_SPEED, 20.0, seed=5)
    assert not np.allclose(log.channels["body_az"], table_2.channels["body_az"])
