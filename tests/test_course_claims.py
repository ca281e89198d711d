"""The course's claims, recomputed from bajanb.

Each notebook's prose reads numbers. Those it prints are compared by nbval; every other
reading it makes (a range over seeds, a trend, a share, a comparison) is recomputed here from
the package, for the notebook's default parameters, so that the text cannot drift from the
physics. One section per notebook, in course order.
"""

import dataclasses
import functools
from functools import cache
from pathlib import Path

import numpy as np
import pytest
import scipy.stats
import sympy

import bajanb as bb
from bajanb.paper import TABLE_3

ROOT = Path(__file__).resolve().parents[1]


# --- notebook 00 ---


def test_00_class_h_at_36_kmh_gives_almost_4_g_at_the_seat():
    """ "On class H at 10 m/s that is almost 4 g r.m.s." (the first run, its defaults)."""
    import bajanb as bb

    result = bb.simulate("H", speed=10.0, duration=10.0, dt=1e-3, seed=0)
    steady = result.t > 2.0
    seat_g = np.sqrt(np.mean(result.dof("seat").a[steady] ** 2)) / bb.GRAVITY
    assert 3.5 < seat_g < 4.0, seat_g


def test_00_class_h_at_36_kmh_is_past_the_linear_small_angle_model():
    """ "Tires would leave the ground, pitch or roll past 0.2 rad" on class H at 10 m/s."""
    import bajanb as bb

    result = bb.simulate("H", speed=10.0, duration=10.0, dt=1e-3, seed=0)
    validity = result.validity
    assert not validity.small_angles and validity.max_pitch > 0.2 and validity.max_roll > 0.2
    assert 0.385 <= validity.fraction_beyond < 0.395, validity  # "39 % of the time"
    pulling = (result.tire_force < 0).mean(axis=0)  # "40 to 44 % of the time", every tire
    assert np.all((pulling > 0.395) & (pulling < 0.445)), pulling
    assert np.all(bb.lift_off_probability("H", 10.0) > 0.2)  # a tire pulls over 20 % of the time


def test_00_exercise_2_antiphase_frequency_is_half_the_inverse_delay():
    """Exercise 00.2: the rear input is in antiphase with the front at f = v / (2 l)."""
    import bajanb as bb
    from bajanb.exercises import ANSWERS

    delay = bb.BAJA.wheelbase / 10.0
    assert np.isclose(ANSWERS["00.2"].compute(), 1 / (2 * delay), rtol=1e-12)
    assert round(1 / (2 * delay), 2) == 3.56
    t = np.linspace(0.0, 2.0, 2001)
    front = np.cos(2 * np.pi / (2 * delay) * t)
    rear = np.cos(2 * np.pi / (2 * delay) * (t - delay))
    assert np.allclose(rear, -front)


def test_00_the_rear_wheels_follow_140_ms_later_at_36_kmh():
    import bajanb as bb

    assert round(1000 * bb.BAJA.wheelbase / 10.0, 1) == 140.3


def test_00_class_d_gives_a_first_run_the_model_holds():
    """ "Set road_class = "D" for a run the model holds (angles below 0.05 rad, each tire
    pulling under 2.5 % of the time)" (10 m/s, 10 s, seed 0)."""
    result = bb.simulate("D", speed=10.0, duration=10.0, dt=1e-3, seed=0)
    validity = result.validity
    assert validity.small_angles and max(validity.max_pitch, validity.max_roll) < 0.05
    pulling = (result.tire_force < 0).mean(axis=0)
    assert np.all(pulling < 0.025), pulling
    assert np.all(bb.lift_off_probability("D", 10.0) < 0.025)


def test_00_the_summary_table_4_to_its_digits_table_5_within_3e_4():
    """ "Table 4 to its printed digits, Table 5 within 3 units of its fourth decimal"."""
    from bajanb.paper import TABLE_4, TABLE_5

    frequencies, shapes, _ = _baja_modes()  # notebook 03's normalisation and signs
    assert np.abs(shapes - TABLE_5).max() < 3e-4
    assert np.array_equal(np.round(frequencies, 4), TABLE_4), frequencies  # 4 decimals printed


def test_00_exercise_2_antiphase_frequency_is_near_the_undamped_pitch_mode():
    """Solution 00.2: "3.56 Hz, near the undamped pitch mode, 3.30 Hz"."""
    modes = bb.modal_analysis(*bb.matrices(bb.BAJA)[::2])
    pitch = modes.frequencies[np.argmax(np.abs(modes.shapes[2, :4]))]
    assert round(pitch, 2) == 3.30 and abs(10.0 / (2 * bb.BAJA.wheelbase) / pitch - 1) < 0.1


# (end of notebook 00)

# --- notebook 01 ---


def _welch_bands(profile, speed, dt):
    """Left/right PSD ratio and coherence of a road, in notebook 01's bands (cycles/m)."""
    import scipy.signal

    f, p_right = scipy.signal.welch(profile.right, fs=1 / dt, nperseg=2**12)
    _, p_left = scipy.signal.welch(profile.left, fs=1 / dt, nperseg=2**12)
    _, coh = scipy.signal.coherence(profile.right, profile.left, fs=1 / dt, nperseg=2**12)
    bands = [(0.05, 0.1), (0.1, 0.2), (0.2, 0.4), (0.4, 0.8), (0.8, 1.6), (1.6, 2.8)]
    for lo, hi in bands:
        m = (f >= lo * speed) & (f < hi * speed)
        yield f[m], p_left[m].mean() / p_right[m].mean(), coh[m].mean()


def test_01_corrected_eq5_keeps_the_psd_and_follows_gamma_in_every_band():
    """ "The corrected form keeps the ratio near 1 and the coherence on gamma in every band,
    within the scatter of one 100 s record" (3 seeds, class H, 10 m/s)."""
    import bajanb as bb

    for seed in range(3):
        profile = bb.road_profile("H", 10.0, 100.0, 1e-3, seed=seed)
        for f, ratio, coh in _welch_bands(profile, 10.0, 1e-3):
            assert abs(ratio - 1) < 0.2, (seed, f[0], ratio)
            assert abs(coh - bb.coherence(f, 10.0).mean()) < 0.06, (seed, f[0], coh)


def test_01_where_gamma_is_small_the_welch_coherence_sits_about_1_over_k_high():
    """ "On waves under 1 m the estimate sits on average 0.045 above Eq. 3, about the bias
    1/23; single bins scatter about it by some 0.05" (class H, 10 m/s, 100 s; seeds 0-2)."""
    import scipy.signal

    import bajanb as bb

    for seed in range(3):
        profile = bb.road_profile("H", 10.0, 100.0, 1e-3, seed=seed)
        f, msc = scipy.signal.coherence(profile.right, profile.left, fs=1e3, nperseg=2**13)
        short = (f > 10.0) & (f < 28.3)
        excess = msc[short] - bb.coherence(f[short], 10.0)
        assert 0.5 / 23 < excess.mean() < 1.5 / 23, (seed, excess.mean())
        assert 0.03 < excess.std() < 0.07, (seed, excess.std())
        if seed == 0:
            assert round(excess.mean(), 3) == 0.045 and round(excess.std(), 2) == 0.05


def test_01_printed_eq5_nearly_doubles_the_left_psd_at_high_frequency():
    """ "As printed, the left track carries about twice the right track's PSD and keeps a
    coherence near one half" (the top band, seed 0)."""
    import bajanb as bb

    printed = bb.road_profile("H", 10.0, 100.0, 1e-3, seed=0, eq5="printed")
    *_, (_, ratio, coh) = _welch_bands(printed, 10.0, 1e-3)
    assert 1.8 < ratio < 2.2 and 0.4 < coh < 0.6, (ratio, coh)


def _seat_aw_and_roll(v, cross_is_gamma_gd):
    import bajanb as bb
    from bajanb.spectral import road_transmissibility, wheel_input_spectrum

    across = np.array([[0, 1, 1, 0], [1, 0, 0, 1], [1, 0, 0, 1], [0, 1, 1, 0]], bool)
    f = np.geomspace(bb.ISO_BAND[0] * v, bb.ISO_BAND[1] * v, 4000)
    S = wheel_input_spectrum(f, v, "H", bb.BAJA.wheelbase)
    if cross_is_gamma_gd:
        S = np.where(across, S * np.sqrt(bb.coherence(f, v))[:, None, None], S)
    H = road_transmissibility(f)
    psd = np.real(np.einsum("fij,fjk,fik->fi", H, S, H.conj()))
    acc = psd * (2 * np.pi * f[:, None]) ** 4
    wk = np.abs(bb.comfort.weighting_response(f, "Wk")) ** 2
    return np.sqrt(np.trapezoid([acc[:, 0] * wk, psd[:, 3], acc[:, 3]], f, axis=1))


def test_01_the_other_reading_of_eq2_lowers_the_seat_and_raises_the_roll():
    """ "At 10 m/s: seat a_w about -6.5 %, roll angle about +28 %, roll acceleration about
    +13 %; from 5 to 20 m/s the seat drops by 3 to 8 %, the roll acceleration rises 8 to 18 %."""
    change = {
        v: 100 * (_seat_aw_and_roll(v, True) / _seat_aw_and_roll(v, False) - 1)
        for v in (5.0, 10.0, 20.0)
    }
    seat, roll, roll_acc = change[10.0]
    assert -7.0 < seat < -6.0 and 26.0 < roll < 30.0 and 12.0 < roll_acc < 14.0, change[10.0]
    for v, (seat, _, roll_acc) in change.items():
        assert -8.5 < seat < -3.0 and 8.0 < roll_acc < 18.0, (v, change[v])


def test_01_the_rear_step_and_the_start_from_rest_on_the_default_road():
    """ "The step is almost half a metre, and the start from rest throws the front wheels at
    about 1900 and 1600 m/s^2" (class H, 10 m/s, 100 s, seed 0)."""
    import bajanb as bb

    profile = bb.road_profile("H", 10.0, 100.0, 1e-3, seed=0)
    z, z_rate = bb.wheel_inputs(profile, bb.BAJA.wheelbase)
    step = z[profile.t >= bb.BAJA.wheelbase / 10.0][0, 3]
    assert 0.4 < step < 0.5, step
    p = bb.BAJA
    kick = (p.front_tire_stiffness * z[0, :2] + p.front_tire_damping * z_rate[0, :2]) / (
        p.front_wheel_mass
    )
    assert 1800 < kick[0] < 2000 and 1500 < kick[1] < 1700, kick


def test_01_class_h_roads_are_half_a_metre_rms_and_classes_double_in_height():
    """The class table: class A 3.8 mm, each class twice the one before (a factor 4 in Gd)."""
    import bajanb as bb

    low, high = bb.ISO_BAND
    rms = [np.sqrt(g * 0.1**2 * (1 / low - 1 / high)) for g in bb.CLASSES.values()]
    assert np.allclose(np.diff(np.log2(rms)), 1.0) and round(1e3 * rms[0], 1) == 3.8


def test_01_class_h_at_10_m_s_is_past_the_linear_small_angle_model():
    """ "Tires leave the ground, pitch passes 0.2 rad" for this car on class H at 10 m/s."""
    import bajanb as bb

    assert np.all(bb.lift_off_probability("H", 10.0) > 0.2)
    validity = bb.simulate("H", speed=10.0, duration=10.0, dt=1e-3, seed=0).validity
    assert validity.max_pitch > 0.2 and not validity.small_angles


def test_01_the_line_sum_over_estimates_eq1_at_the_band_edge_by_5_percent_in_variance():
    """ "0.499 m above the band integral 0.487 m ... about 5 % in variance. The right track's
    RMS is this sum, the same for every seed; the left track's moves with the seed (0.50 to
    0.51 m over seeds 0 to 4)"; and Exercise 01.1's height ratio 0.99 at 20 m/s."""
    import bajanb as bb

    low, high = bb.ISO_BAND
    n = np.linspace(low, high, 200001)
    integral = np.trapezoid(bb.spatial_psd(n, "H"), n)
    lines = bb.road.road_lines("H", 10.0, 100.0, 1e-3, seed=0)
    line_sum = np.sum(lines.right_amplitude**2 / 2)
    assert 1.04 < line_sum / integral < 1.06, line_sum / integral
    assert round(np.sqrt(line_sum), 3) == 0.499 and round(np.sqrt(integral), 3) == 0.487
    left = []
    for seed in range(5):
        profile = bb.road_profile("H", 10.0, 100.0, 1e-3, seed=seed)
        assert np.isclose(np.std(profile.right), np.sqrt(line_sum), rtol=1e-9), seed
        left.append(np.std(profile.left))
    assert 0.50 <= min(left) and max(left) < 0.51 and np.ptp(left) > 1e-3, left
    fast = bb.road.road_lines("H", 20.0, 100.0, 1e-3, seed=0)
    ratio = np.sqrt(np.sum(fast.right_amplitude**2 / 2) / line_sum)
    assert round(ratio, 2) == 0.99, ratio
    slow_e = bb.road_profile("E", 10.0, 100.0, 1e-3, seed=1)
    fast_e = bb.road_profile("E", 20.0, 100.0, 1e-3, seed=1)
    assert np.isclose(np.std(fast_e.right) / np.std(slow_e.right), ratio, rtol=1e-9)


def test_01_the_first_200_m_swing_about_3_m_in_swells_tens_of_metres_long():
    """ "The height sits in swells tens of metres long": most of the variance lies in
    wavelengths over 10 m (class H, 10 m/s, seed 0)."""
    import bajanb as bb

    lines = bb.road.road_lines("H", 10.0, 100.0, 1e-3, seed=0)
    power = lines.right_amplitude**2
    long_waves = power[lines.f / 10.0 < 0.1].sum() / power.sum()
    assert long_waves > 0.8, long_waves


# (end of notebook 01)

# --- notebook 02 ---


def _quarter_poles(corner):
    import numpy as np

    from bajanb.quartercar import state_space

    poles = np.linalg.eigvals(state_space(corner)[0])
    pairs = poles[poles.imag > 1e-9]
    real = np.sort(poles[np.abs(poles.imag) <= 1e-9].real)
    return pairs, real


def test_02_natural_frequency_estimates_hold_to_one_percent():
    """Body bounce near 2.2 Hz, wheel hop near 12 (front) and 14 Hz (rear), within 1 %."""
    import numpy as np
    import scipy.linalg

    from bajanb import BAJA_FRONT, BAJA_REAR, matrices, modal_analysis

    full_car = modal_analysis(*matrices()[::2]).frequencies
    for corner, hop in ((BAJA_FRONT, 12.0), (BAJA_REAR, 14.0)):
        m = np.diag([corner.sprung_mass, corner.unsprung_mass])
        ks, kt = corner.suspension_stiffness, corner.tire_stiffness
        k = np.array([[ks, -ks], [-ks, ks + kt]])
        exact = np.sqrt(scipy.linalg.eigh(k, m, eigvals_only=True)) / (2 * np.pi)
        assert np.isclose(corner.body_frequency, exact[0], rtol=0.01)
        assert np.isclose(corner.wheel_hop_frequency, exact[1], rtol=0.01)
        assert abs(corner.body_frequency - 2.2) < 0.05 and abs(exact[1] - hop) < 0.2
        assert np.abs(full_car - exact[1]).min() < 0.01 * exact[1]  # close to a full-car mode


def test_02_the_front_corner_has_one_oscillating_mode_damped_half_the_nominal_ratio():
    """3.23 Hz, zeta 0.41 against the nominal 0.85; real poles -150 (6.7 ms) and -17 1/s."""
    import numpy as np

    from bajanb import BAJA_FRONT

    pairs, real = _quarter_poles(BAJA_FRONT)
    assert len(pairs) == 1 and len(real) == 2
    zeta = -pairs[0].real / abs(pairs[0])
    assert abs(abs(pairs[0]) / (2 * np.pi) - 3.23) < 0.005 and abs(zeta - 0.41) < 0.005
    assert abs(BAJA_FRONT.damping_ratio - 0.85) < 0.005 and zeta < 0.6 * BAJA_FRONT.damping_ratio
    assert np.allclose(np.round(real), [-150, -17]) and abs(-1000 / real[0] - 6.7) < 0.05


def test_02_front_body_transmissibility_readings():
    """Peak 1.9 at 2.8 Hz; at 10 Hz body 0.18, wheel 0.42; locked suspension at 3.9 Hz."""
    import numpy as np

    from bajanb import BAJA_FRONT
    from bajanb.quartercar import transmissibility

    f = np.geomspace(0.1, 40.0, 2000)
    body = np.abs(transmissibility(f, BAJA_FRONT))[:, 0]
    assert abs(body.max() - 1.93) < 0.005 and abs(f[body.argmax()] - 2.81) < 0.01
    at_10 = np.abs(transmissibility([10.0], BAJA_FRONT))[0]
    assert np.allclose(at_10, [0.18, 0.42], atol=0.005)
    c = BAJA_FRONT
    locked = np.sqrt(c.tire_stiffness / (c.sprung_mass + c.unsprung_mass)) / (2 * np.pi)
    assert abs(locked - 3.93) < 0.005 and f[body.argmax()] > c.body_frequency


def test_02_damping_sharpens_or_locks_the_peak_and_costs_isolation_at_20_hz():
    import dataclasses

    import numpy as np

    from bajanb import BAJA_FRONT
    from bajanb.quartercar import transmissibility

    f = np.geomspace(0.1, 40.0, 2000)
    peaks, at_20, where = [], [], []
    for scale in (0.25, 0.5, 1.0, 2.0):
        corner = dataclasses.replace(
            BAJA_FRONT, suspension_damping=scale * BAJA_FRONT.suspension_damping
        )
        body = np.abs(transmissibility(f, corner))[:, 0]
        peaks.append(body.max())
        where.append(f[body.argmax()])
        at_20.append(np.abs(transmissibility([20.0], corner))[0, 0])
    assert peaks[0] > peaks[1] > peaks[2] < peaks[3]
    assert where[2] < where[3] < 3.93  # toward the locked suspension
    assert np.all(np.diff(at_20) > 0)


def test_02_each_output_psd_has_one_peak_near_3_hz_and_the_tire_load_falls_least():
    import numpy as np

    from bajanb import BAJA_FRONT
    from bajanb.quartercar import transmissibility

    f = np.geomspace(0.1, 40.0, 2000)
    t, w = transmissibility(f, BAJA_FRONT), 2 * np.pi * f
    transfers = {
        "body": 1j * w * t[:, 0],
        "travel": (t[:, 0] - t[:, 1]) / (1j * w),
        "tire": BAJA_FRONT.tire_stiffness * (1 - t[:, 1]) / (1j * w),
    }
    tails = {}
    for name, h in transfers.items():
        psd = np.abs(h) ** 2
        humps = np.flatnonzero((psd[1:-1] > psd[:-2]) & (psd[1:-1] > psd[2:]))
        assert len(humps) == 1 and 2.8 < f[1 + humps[0]] < 3.5, name
        tails[name] = psd[-1] / psd.max()
    assert tails["tire"] > tails["body"] > tails["travel"]


def test_02_class_c_36_kmh_variances_and_band_shares():
    """2.4 m/s^2, 3.28 mm, 156 N (a quarter of 633 N); band shares > 98 % and about 94 %."""
    import numpy as np
    import scipy.integrate

    from bajanb import BAJA_FRONT, GRAVITY, ISO_BAND
    from bajanb.quartercar import response_variances, road_velocity_psd, transmissibility

    v = response_variances(BAJA_FRONT, "C", 10.0)
    rms = np.sqrt([v.body_acceleration, v.suspension_travel, v.tire_load])
    assert np.allclose(rms, [2.40, 3.28e-3, 156.0], rtol=0.005)
    static = (BAJA_FRONT.sprung_mass + BAJA_FRONT.unsprung_mass) * GRAVITY
    assert abs(static - 633) < 0.5 and abs(rms[2] / static - 0.25) < 0.005
    band = np.geomspace(ISO_BAND[0] * 10.0, ISO_BAND[1] * 10.0, 20001)
    t, w = transmissibility(band, BAJA_FRONT), 2 * np.pi * band
    s = road_velocity_psd("C", 10.0)
    body = scipy.integrate.trapezoid(np.abs(1j * w * t[:, 0]) ** 2 * s, band)
    tire = scipy.integrate.trapezoid(
        np.abs(BAJA_FRONT.tire_stiffness * (1 - t[:, 1]) / (1j * w)) ** 2 * s, band
    )
    assert body / v.body_acceleration > 0.98 and 0.93 < tire / v.tire_load < 0.95
    assert abs(ISO_BAND[1] * 10.0 - 28.3) < 0.05


def test_02_the_optima_gains_and_their_closeness():
    """Front comfort: 584 N s/m (< 40 %), 18 % less acceleration, 17 % less tire load, 61 %
    more travel; rear about 4 %; optima within 6 %; front comfort zeta 0.33."""
    import dataclasses

    import numpy as np

    from bajanb import BAJA_FRONT, BAJA_REAR
    from bajanb.quartercar import optimum_damping, response_variances

    def rms(corner, c):
        v = response_variances(dataclasses.replace(corner, suspension_damping=c), "C", 10.0)
        return np.sqrt([v.body_acceleration, v.suspension_travel, v.tire_load])

    front = optimum_damping(BAJA_FRONT, "comfort")
    gain = rms(BAJA_FRONT, front) / rms(BAJA_FRONT, BAJA_FRONT.suspension_damping)
    assert np.allclose(gain, [0.82, 1.61, 0.83], atol=0.005)
    assert front < 0.4 * BAJA_FRONT.suspension_damping and abs(front - 584) < 0.5
    for criterion in ("comfort", "road_holding"):
        rear = rms(BAJA_REAR, optimum_damping(BAJA_REAR, criterion))
        rear_gain = rear / rms(BAJA_REAR, BAJA_REAR.suspension_damping)
        assert 0.95 < rear_gain[0] < 0.97 and 0.95 < rear_gain[2] < 0.97
    for corner in (BAJA_FRONT, BAJA_REAR):
        assert np.isclose(
            optimum_damping(corner, "comfort"), optimum_damping(corner, "road_holding"), rtol=0.06
        )
    rear_optima = [optimum_damping(BAJA_REAR, c) for c in ("comfort", "road_holding")]
    assert np.isclose(*rear_optima, rtol=0.02)  # the rear optima within 2 %
    zeta = front / (2 * np.sqrt(BAJA_FRONT.suspension_stiffness * BAJA_FRONT.sprung_mass))
    assert abs(zeta - 0.33) < 0.005


def test_02_a_four_times_softer_spring_gains_six_percent():
    """The damper term is 87 % of the variance; tire load flat (within 0.2 %) between 0.25 and
    0.5 k_s, lowest at 0.35 k_s."""
    import dataclasses

    import numpy as np

    from bajanb import BAJA_FRONT
    from bajanb.quartercar import response_variances

    c = BAJA_FRONT
    damper = c.tire_stiffness * c.suspension_damping
    spring = c.suspension_stiffness**2 * (c.sprung_mass + c.unsprung_mass) / c.suspension_damping
    assert abs(damper / (damper + spring) - 0.87) < 0.005
    scales = np.geomspace(0.25, 4.0, 9)
    table = []
    for scale in scales:
        corner = dataclasses.replace(c, suspension_stiffness=scale * c.suspension_stiffness)
        v = response_variances(corner, "C", 10.0)
        table.append(np.sqrt([v.body_acceleration, v.tire_load]))
    table = np.array(table)
    assert abs(1 - table[0, 0] / table[4, 0] - 0.06) < 0.005
    assert table[:, 1].argmin() == 1 and abs(scales[1] - 0.35) < 0.01
    flat = table[:3, 1]
    assert flat.max() / flat.min() - 1 < 0.002 < table[3, 1] / flat.min() - 1


def test_02_build_it_a_right_transmissibility_passes_and_a_wrong_one_does_not(capsys):
    import numpy as np

    from bajanb.exercises import check_function

    def solved(
        f, sprung_mass, unsprung_mass, suspension_stiffness, suspension_damping, tire_stiffness
    ):
        out = []
        for omega in 2 * np.pi * np.asarray(f):
            link = suspension_stiffness + 1j * omega * suspension_damping
            a = np.array(
                [
                    [link - omega**2 * sprung_mass, -link],
                    [-link, link + tire_stiffness - omega**2 * unsprung_mass],
                ]
            )
            out.append(np.linalg.solve(a, [0.0, tire_stiffness])[1])  # the wheel
        return np.array(out)

    check_function("02.1", solved)
    assert "right on 20 random cases" in capsys.readouterr().out
    check_function("02.1", lambda **kw: solved(**kw).conj())  # the sign of i w: wrong
    assert "not yet" in capsys.readouterr().out


def test_02_the_fast_real_pole_is_near_c_s_over_m_u():
    """The fast real pole (-150 1/s) lies near c_s / m_u = 156 1/s; k_s / c_s (9.5 1/s) does
    not match the slow one (-17 1/s)."""
    from bajanb import BAJA_FRONT

    _, real = _quarter_poles(BAJA_FRONT)
    rate = BAJA_FRONT.suspension_damping / BAJA_FRONT.unsprung_mass
    assert round(rate) == 156 and abs(-real[0] / rate - 1) < 0.05
    assert abs(-real[1] / (BAJA_FRONT.suspension_stiffness / BAJA_FRONT.suspension_damping)) > 1.5


def test_02_at_the_comfort_optimum_a_softer_spring_costs_travel():
    """Class C, 36 km/h, front corner: at fixed c_s the travel has no k_s; at the comfort
    optimum (c* proportional to k_s) the travel is 3.7, 5.3 and 7.5 mm at 2, 1, 0.5 k_s."""
    import dataclasses

    import numpy as np

    from bajanb import BAJA_FRONT
    from bajanb.quartercar import optimum_damping, response_variances

    travel, dampers = [], []
    for scale in (2.0, 1.0, 0.5):
        corner = dataclasses.replace(
            BAJA_FRONT, suspension_stiffness=scale * BAJA_FRONT.suspension_stiffness
        )
        c_best = optimum_damping(corner, "comfort")
        dampers.append(c_best)
        best = dataclasses.replace(corner, suspension_damping=c_best)
        travel.append(1e3 * np.sqrt(response_variances(best, "C", 10.0).suspension_travel))
    assert np.allclose(np.round(travel, 1), [3.7, 5.3, 7.5])
    assert np.allclose(np.array(dampers) / dampers[1], [2.0, 1.0, 0.5])


def test_02_straight_line_joins_cost_a_tenth_of_a_percent_at_2_ms_and_2_percent_at_10():
    """Class C, 10 m/s, seed 3, 20 s: against the band closed form the simulated RMS loses at
    most about 0.1 % at dt = 2 ms and 2 % of the tire load at 10 ms; against the band fed
    (the PSD times sinc^4(f dt)) it agrees within 0.2 % at both steps, and within 1 % at
    17.5 ms, the coarsest step the road accepts at 10 m/s (1 / (2 x 28.3 Hz) = 17.7 ms)."""
    import scipy.integrate
    import scipy.signal

    from bajanb.quartercar import road_velocity_psd, state_space, transmissibility

    car = bb.BAJA_FRONT
    A, B, rows = state_space(car)
    model = scipy.signal.StateSpace(A, B, np.vstack(list(rows.values())), np.zeros((3, 1)))
    band = np.geomspace(bb.ISO_BAND[0] * 10.0, bb.ISO_BAND[1] * 10.0, 20001)
    t, w = transmissibility(band, car), 2 * np.pi * band
    transfers = [
        1j * w * t[:, 0],
        (t[:, 0] - t[:, 1]) / (1j * w),
        car.tire_stiffness * (1 - t[:, 1]) / (1j * w),
    ]  # rows' order
    psds = [np.abs(h) ** 2 * road_velocity_psd("C", 10.0) for h in transfers]
    loss = {}
    for dt, duration in ((0.002, 20.0), (0.01, 20.0), (0.0175, 14.0)):
        road = bb.road_profile("C", speed=10.0, duration=duration, dt=dt, seed=3)
        velocity = np.tile(road.right_rate, 2)
        out = scipy.signal.lsim(model, velocity, np.arange(velocity.size) * dt)[1]
        rms = np.sqrt(np.mean(out[velocity.size // 2 :] ** 2, axis=0))
        band_rms = np.sqrt([scipy.integrate.trapezoid(p, band) for p in psds])
        joined = np.sinc(band * dt) ** 4
        fed_rms = np.sqrt([scipy.integrate.trapezoid(p * joined, band) for p in psds])
        # within 0.2 % at 2 and 10 ms; the images of the joins stay below 1 % near Nyquist
        assert np.allclose(rms, fed_rms, rtol=0.002 if dt < 0.015 else 0.01)
        loss[dt] = 1 - rms / band_rms
    assert 0.0005 < loss[0.002].max() < 0.0015
    assert 0.015 < loss[0.01][2] < 0.025 and loss[0.01][2] == loss[0.01].max()


# (end of notebook 02)

# --- notebook 03 ---


def _baja_modes():
    import numpy as np

    from bajanb import BAJA, matrices, modal_analysis
    from bajanb.paper import TABLE_5

    M, _, K = matrices(BAJA)
    frequencies, shapes = modal_analysis(M, K)
    shapes = shapes * np.sign(np.sum(shapes * TABLE_5, axis=0))
    energy = np.diag(M)[:, None] * shapes**2
    return frequencies, shapes, energy / energy.sum(axis=0)


def test_03_table_5_rounding_and_the_largest_difference():
    """Modes 1, 4-8 within 0.5e-4; modes 2, 3 by 2.7 and 1.1 units of 1e-4; the largest is
    mode 2's pitch entry, -0.3438 against -0.3441."""
    import numpy as np

    from bajanb.paper import TABLE_5

    _, shapes, _ = _baja_modes()
    difference = np.abs(shapes - TABLE_5)
    per_mode = difference.max(axis=0)
    assert np.all(per_mode[[0, 3, 4, 5, 6, 7]] <= 0.5e-4 + 1e-12)
    assert round(1e4 * per_mode[1], 1) == 2.7 and round(1e4 * per_mode[2], 1) == 1.1
    entry, mode = np.unravel_index(difference.argmax(), difference.shape)
    assert (entry, mode) == (2, 1) and round(shapes[2, 1], 4) == -0.3438
    assert TABLE_5[2, 1] == -0.3441


def test_03_modes_read_by_kinetic_energy():
    """Seat 79 %; mode 2: 72 % body, 20 % seat, 6 % pitch (its raw pitch entry 0.34 > half
    of the body's 0.64); pitch 91 %; roll 96 %; front wheels 49 % each, rear wheels; the
    four sprung-mass modes 1.75-3.67 Hz, the wheel modes 11.9-14.2 Hz."""
    import numpy as np

    frequencies, shapes, energy = _baja_modes()
    percent = np.round(100 * energy)
    assert percent[0, 0] == 79 and percent[1, 0] == 21
    assert (percent[1, 1], percent[0, 1], percent[2, 1]) == (72, 20, 6)
    assert np.allclose(np.abs(shapes[[2, 1], 1]), [0.34, 0.64], atol=0.005)
    assert percent[2, 2] == 91 and percent[3, 3] == 96
    assert np.all(percent[4:6, 4:6] == 49) and np.all(energy[6:, 6:].sum(axis=0) > 0.95)
    assert shapes[4, 4] * shapes[5, 4] < 0 < shapes[4, 5] * shapes[5, 5]  # front: anti, in
    assert shapes[6, 6] * shapes[7, 6] > 0 > shapes[6, 7] * shapes[7, 7]  # rear: in, anti
    assert np.allclose(frequencies[[0, 3, 4, 7]], [1.75, 3.67, 11.93, 14.21], atol=0.005)


def test_03_bounce_and_pitch_centres():
    """Mode 2's centre 1.87 m behind the centre of mass (behind the rear axle), mode 3's
    0.12 m ahead (inside the wheelbase); 0.09 Hz apart."""
    from bajanb import BAJA

    frequencies, shapes, energy = _baja_modes()
    body_modes = sorted((energy[1] + energy[2]).argsort()[-2:])
    assert body_modes == [1, 2]
    bounce, pitch = (shapes[1, j] / shapes[2, j] for j in body_modes)
    assert round(bounce, 2) == -1.87 and bounce < -BAJA.rear_axle_distance
    assert round(pitch, 2) == 0.12 and -BAJA.rear_axle_distance < pitch < BAJA.front_axle_distance
    assert round(frequencies[2] - frequencies[1], 2) == 0.09


def test_03_olley_ride_frequencies():
    """Front and rear ride at 2.21 Hz (ratio 1.00); bounce/pitch 0.97, within 3 %; roll
    11 to 14 % above them; rear spring 1.6 times the front."""
    from bajanb import BAJA, BAJA_FRONT, BAJA_REAR

    frequencies, _, _ = _baja_modes()
    front, rear = BAJA_FRONT.body_frequency, BAJA_REAR.body_frequency
    assert round(front, 2) == round(rear, 2) == 2.21 and round(rear / front, 2) == 1.00
    assert front > 1.5  # above a passenger car's 1 to 1.5 Hz
    assert abs(frequencies[1] / frequencies[2] - 1) < 0.03
    assert round(frequencies[3] / frequencies[2] - 1, 2) == 0.11  # roll above pitch
    assert round(frequencies[3] / frequencies[1] - 1, 2) == 0.14  # roll above bounce
    assert round(BAJA.rear_suspension_stiffness / BAJA.front_suspension_stiffness, 1) == 1.6


def test_03_damped_modes_four_oscillate_and_the_wheels_are_overdamped():
    """Damped 1.8, 3.5, 4.7, 5.1 Hz with zeta 0.13-0.28; modes 5-8 overdamped; wheel roots
    5 to 18 ms, the three slowest 30 to 82 ms; |lambda| above the undamped frequencies."""
    import numpy as np

    from bajanb import damped_modes, matrices

    M, C, K = matrices()
    damped = damped_modes(M, C, K)
    frequencies, _, _ = _baja_modes()
    assert np.array_equal(damped.overdamped, [False] * 4 + [True] * 4)
    assert np.allclose(damped.damped_frequencies[:4], [1.8, 3.5, 4.7, 5.1], atol=0.06)
    assert round(damped.damping_ratios[0], 2) == 0.13
    assert round(damped.damping_ratios[1:4].max(), 2) == 0.28
    roots = np.sort(damped.eigenvalues[damped.overdamped].real.ravel())[::-1]
    tau = -1000 / roots
    assert np.allclose(tau[:3], [82, 65, 30], atol=0.5) and 17.5 < tau[3] < 18.5 and tau[-1] > 4.5
    assert np.all(damped.natural_frequencies[:4] > frequencies[:4])
    a = np.block([[np.zeros((8, 8)), np.eye(8)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    values, vectors = np.linalg.eig(a)
    sprung = []
    for root in roots:
        phi = vectors[:8, np.argmin(np.abs(values - root))].real
        share = np.diag(M) * phi**2 / np.sum(np.diag(M) * phi**2)
        sprung.append(share[:4].sum())
    sprung = np.array(sprung)
    # the three slowest roots: sprung mass, about 80 to 100 % (body and pitch, roll, body and
    # pitch); the five fast ones: wheels 70 to 100 %
    assert np.all(sprung[:3] > 0.8) and np.all(1 - sprung[3:] > 0.695)
    assert np.argmax(vectors[:8, np.argmin(np.abs(values - roots[1]))].real ** 2 * np.diag(M)) == 3
    # each overdamped "mode" pairs a slow (body) root with a fast (wheel) one: mode 5's f_n of
    # 7.86 Hz comes from the 82 ms and the 5 ms roots
    pairs = damped.eigenvalues[damped.overdamped].real
    assert np.all(np.isin(np.max(pairs, axis=1), roots[:4]))
    assert round(damped.natural_frequencies[4], 2) == 7.86
    assert np.allclose(sorted(-1000 / pairs[0]), [5.0, 82.0], atol=0.05)
    assert np.allclose(damped.natural_frequencies[[0, 3]], [1.86, 5.28], atol=0.005)


def test_03_build_it_a_right_stiffness_passes_and_a_wrong_one_does_not(capsys):
    import numpy as np

    from bajanb.exercises import check_function

    def stiffness(car, roll_sign=1.0):
        def rise(px, py):
            return np.array([0.0, 1.0, -px, -roll_sign * py, 0, 0, 0, 0])

        unit = np.eye(8)
        rows = [unit[0] - rise(car.seat_x, car.seat_y)]
        rows += [rise(px, py) - unit[4 + i] for i, (px, py) in enumerate(car.corner_positions)]
        rows += [unit[4 + i] for i in range(4)]
        ks, kr = car.front_suspension_stiffness, car.rear_suspension_stiffness
        kt, ktr = car.front_tire_stiffness, car.rear_tire_stiffness
        k = [car.seat_stiffness, ks, ks, kr, kr, kt, kt, ktr, ktr]
        return sum(kj * np.outer(r, r) for kj, r in zip(k, rows, strict=True))

    check_function("03.4", stiffness)
    assert "right on 20 random cases" in capsys.readouterr().out
    check_function("03.4", lambda car: stiffness(car, roll_sign=-1.0))  # roll sign flipped
    assert "not yet" in capsys.readouterr().out


def test_03_the_cushion_splits_the_bounce_and_a_rigid_seat_gives_0_67():
    """Mode 1: seat and body in phase; mode 2: body against seat. With a rigid seat
    (k1 = 1e9 N/m) the lowest mode is 2.19 Hz, the next 3.29 Hz: a ratio of 0.67."""
    import dataclasses

    from bajanb import BAJA, matrices, modal_analysis

    _, shapes, _ = _baja_modes()
    assert shapes[0, 0] * shapes[1, 0] > 0 > shapes[0, 1] * shapes[1, 1]
    rigid = dataclasses.replace(BAJA, seat_stiffness=1e9)
    f_rigid, _ = modal_analysis(*matrices(rigid)[::2])
    assert round(f_rigid[0], 2) == 2.19 and round(f_rigid[1], 2) == 3.29
    assert round(f_rigid[0] / f_rigid[1], 2) == 0.67


def test_03_damped_modes_read_by_energy_and_exercise_3_3_is_the_lowest_wheel_mode():
    """Damped eigenvectors: 85 % seat, 78 % body, 73 % pitch, 80 % roll. The modes come in
    ascending f_n, so exercise 03.3's mode 5 is the lowest f_n among modes 5 to 8."""
    import dataclasses

    import numpy as np

    from bajanb import BAJA, damped_modes, matrices

    M, C, K = matrices(BAJA)
    damped = damped_modes(M, C, K)
    share = np.diag(M)[:, None] * np.abs(damped.shapes) ** 2
    share /= share.sum(axis=0)
    assert list(share[:, :4].argmax(axis=0)) == [0, 1, 2, 3]
    assert list(np.round(100 * share[:, :4].max(axis=0))) == [85, 78, 73, 80]
    soft = dataclasses.replace(
        BAJA,
        front_suspension_damping=BAJA.front_suspension_damping / 2,
        rear_suspension_damping=BAJA.rear_suspension_damping / 2,
    )
    halved = damped_modes(*matrices(soft))
    assert np.all(np.diff(halved.natural_frequencies) > 0)
    assert halved.natural_frequencies[4] == halved.natural_frequencies[4:].min()


# (end of notebook 03)

# --- notebook 04 ---


def _chain_table_3(dt=1e-3, duration=5.0):
    M = np.diag([2.0, 1.5, 1.0, 0.5])
    K = 10.0 * np.array([[3.0, -1, 0, 0], [-1, 2, -1, 0], [0, -1, 2, -1], [0, 0, -1, 1]])
    u0, v0 = np.array([1.0, 0.0, -0.5, 0.0]), np.array([0.0, 2.0, 0.0, -1.0])
    t = np.arange(round(duration / dt) + 1) * dt
    u = bb.newmark(M, 0 * K, K, np.zeros((t.size, 4)), dt, u0, v0)[0]
    exact = bb.free_vibration(M, K, u0, v0, t)
    return 100 * np.abs(u[-1] - exact[-1]) / np.abs(exact[-1])


def test_04_table_3_differences_below_a_hundredth_of_a_percent_as_the_papers():
    difference = _chain_table_3()
    assert difference.max() < 0.01
    assert 0.1 < difference.max() / TABLE_3["difference_percent"].max() < 10  # same order


def test_04_period_elongation_series_and_the_one_ms_step():
    x = sympy.symbols("x", positive=True)
    series = sympy.series((x / 2) / sympy.atan(x / 2), x, 0, 6).removeO()
    assert sympy.simplify(series - (1 + x**2 / 12 - x**4 / 180)) == 0
    M, _, K = bb.matrices()
    frequencies = bb.modal_analysis(M, K).frequencies
    error = lambda f: (np.pi * f * 1e-3) / np.arctan(np.pi * f * 1e-3) - 1  # noqa: E731
    assert error(frequencies.max()) < 7e-4  # "every mode within about 0.07 %"
    assert 0.02 < error(80.0) < 0.022  # "about 2 %" at 80 Hz
    assert abs(np.sqrt(0.12) / (2 * np.pi * 80.0) - 0.7e-3) < 0.02e-3  # "0.7 ms" for 1 %
    omega_max = 2 * np.pi * frequencies.max()
    assert round(omega_max) == 89 and round(omega_max * 0.05, 1) == 4.5 > 2 * np.sqrt(3)
    assert abs(frequencies.max() - 14.2) < 0.05  # the rear wheel-hop mode is the highest


def test_04_linear_acceleration_lengthens_periods_half_as_much():
    x, beta = sympy.symbols("Omega beta", positive=True)
    # gamma = 1/2: cos(Omega_num) = tr A / 2 = 1 - x^2 / (2 (1 + beta x^2))
    numerical = sympy.acos(1 - x**2 / (2 * (1 + beta * x**2)))
    elongation = sympy.series(x / numerical, x, 0, 3).removeO()
    assert sympy.simplify(elongation - (1 + (beta / 2 - sympy.Rational(1, 24)) * x**2)) == 0
    assert elongation.subs(beta, sympy.Rational(1, 4)) == 1 + x**2 / 12
    assert elongation.subs(beta, sympy.Rational(1, 6)) == 1 + x**2 / 24


# (end of notebook 04)

# --- notebook 05 ---


@cache
def _run05(road_class="H", seed=0, start="rest", contact="linear", duration=20.0):
    return bb.simulate(
        road_class, 10.0, duration, 1e-3, seed=seed, start=start, tire_contact=contact
    )


def _rms(x, t):
    return np.sqrt(np.mean(x[t >= 2.0] ** 2, axis=0))


def test_05_class_h_leaves_the_small_angle_model_and_class_d_stays_inside():
    assert abs(_run05().validity.max_pitch - 0.8) < 0.02 and not _run05().validity.small_angles
    assert _run05("D").validity.small_angles


def test_05_the_start_up_kick_and_the_equilibrium_start():
    rest, calm = _run05(), _run05(start="equilibrium")
    assert abs(rest.z[0, 1] - 0.19) < 0.005
    assert (
        840 < abs(rest.a[0, 5]) < 880 and abs(rest.a[:100, 5]).max() > 5 * _rms(rest.a, rest.t)[5]
    )
    assert 70 < abs(calm.a[0, 5]) < 80
    assert abs(calm.a[:100, 5]).max() < 1.3 * _rms(rest.a, rest.t)[5]  # "near 1 RMS"
    late = [_rms(r.a, r.t)[0] for r in (rest, calm)]
    assert abs(late[1] / late[0] - 1) < 0.01  # the same seat RMS after 2 s


def test_05_travels_against_a_baja_stroke():
    run = _run05()
    sigma = _rms(run.suspension_travel, run.t)
    assert np.all((0.075 < sigma[:2]) & (sigma[:2] < 0.085))  # front RMS near 0.08 m
    assert np.all(np.abs(3 * sigma[:2] - 0.24) < 0.01)  # 3 sigma about 0.24 m
    beyond = 2 * scipy.stats.norm.sf(0.125 / sigma[:2])
    assert np.all((0.10 < beyond) & (beyond < 0.14))  # "about an eighth of the time"
    rows = bb.fullcar.spring_damper_links(bb.BAJA)[0]
    cushion = _rms(run.u @ rows[0], run.t)
    sag = bb.BAJA.seat_mass * 9.81 / bb.BAJA.seat_stiffness
    assert abs(sag - 0.054) < 0.001 and abs(cushion - 0.2) < 0.01 and 3.5 < cushion / sag < 4.5


def test_05_the_wheel_to_seat_ratio_is_about_four_not_ten():
    by_seed = []
    for seed in range(8):
        run = _run05(seed=seed)
        w, s = np.abs(run.a[:, 5]), np.abs(run.a[:, 0])
        late = run.t >= 2.0
        by_seed.append(
            (
                _rms(run.a, run.t)[5] / _rms(run.a, run.t)[0],
                w.max() / s.max(),
                w[late].max() / s[late].max(),
            )
        )
    rms_ratio, peak_all, peak_late = np.array(by_seed).T
    assert 3.55 < rms_ratio.min() < 3.65 and 4.35 < rms_ratio.max() < 4.45  # 3.6 to 4.4
    assert 4.0 < peak_late.min() < 4.2 and 6.1 < peak_late.max() < 6.3  # 4 to 6
    assert 4.0 < peak_all.min() < 4.3 and 12.5 < peak_all.max() < 13.5  # 4 to 13
    assert 8.5 < peak_all[0] < 10  # seed 0: about 9
    ratios = [bb.spectral_response("H", v).acceleration_rms for v in (5.0, 10.0, 20.0)]
    ratios = [r[5] / r[0] for r in ratios]
    assert abs(ratios[1] - 4.2) < 0.05 and ratios[0] > ratios[1] > ratios[2]  # falls with speed


def test_05_where_the_wheel_and_the_seat_take_their_acceleration():
    r = bb.spectral_response("H", 10.0)
    f = r.f
    share = lambda psd, keep: np.trapezoid(psd[keep], f[keep]) / np.trapezoid(psd, f)  # noqa: E731
    assert share(r.acceleration_psd[:, 5], (f >= 5) & (f <= 15)) > 0.5  # wheel: 5 to 15 Hz
    assert share(r.acceleration_psd[:, 0], f <= 5) > 0.97  # seat: 98 % below 5 Hz
    modes = bb.damped_modes(*bb.matrices())
    assert (
        abs(modes.damped_frequencies[0] - 1.8) < 0.05
        and abs(modes.damping_ratios[0] - 0.13) < 0.005
        and abs(modes.natural_frequencies[0] - 1.86) < 0.005  # "zeta 0.13 at 1.86 Hz"
    )
    import scipy.linalg

    mass, _, stiffness = bb.matrices()
    undamped = np.sqrt(scipy.linalg.eigh(stiffness, mass, eigvals_only=True)) / (2 * np.pi)
    assert abs(undamped[0] - 1.75) < 0.01 and 11.5 < undamped[4] and undamped[7] < 14.5
    assert np.all(modes.overdamped[4:])  # the wheels' modes: overdamped with Table 2's dampers


def test_05_the_seat_damper_moves_the_ratio_the_suspension_dampers_hardly():
    def ratio(params):
        r = bb.spectral_response("H", 10.0, params)
        return r.acceleration_rms[5] / r.acceleration_rms[0]

    suspension = [
        ratio(bb.design.scale_suspension(front_damping=s, rear_damping=s)) for s in (0.5, 1.0, 2.0)
    ]
    seat = [ratio(dataclasses.replace(bb.BAJA, seat_damping=c)) for c in (0.0, 600.0)]
    assert np.ptp(suspension) < 0.4 and seat[1] - seat[0] > 2


def test_05_three_of_the_papers_four_readings_hold():
    run = _run05()
    u_rms = _rms(run.u, run.t)
    assert np.ptp(u_rms[[0, 1, 5]]) < 0.1  # similar sizes, 0.53, 0.45, 0.46 m
    mean_f = lambda x, xd: _rms(xd, run.t) / (2 * np.pi * _rms(x, run.t))  # noqa: E731
    assert mean_f(run.u[:, 0], run.v[:, 0]) < mean_f(run.u[:, 5], run.v[:, 5])
    jerk = np.gradient(run.a, 1e-3, axis=0)
    assert 4 * mean_f(run.a[:, 0], jerk[:, 0]) < mean_f(run.a[:, 5], jerk[:, 5])  # far smoother


def test_05_each_tire_would_pull_over_forty_percent_of_the_record():
    run = _run05()
    assert np.all(np.mean(run.tire_force[run.t >= 2.0] < 0, axis=0) > 0.4)


@pytest.mark.slow
@pytest.mark.parametrize("road_class", ["D", "H"])
def test_05_the_gaussian_share_agrees_with_24_roads(road_class):
    shares = np.array(
        [
            np.mean((run := _run05(road_class, s)).tire_force[run.t >= 2.0] < 0, axis=0)
            for s in range(24)
        ]
    )
    gauss = bb.lift_off_probability(road_class, 10.0)
    error = shares.std(axis=0, ddof=1) / np.sqrt(24)
    assert np.all(np.abs(shares.mean(axis=0) - gauss) < 3 * error)


def test_05_the_gaussian_share_by_class():
    share = {c: bb.lift_off_probability(c, 10.0).max() for c in bb.CLASSES}
    assert all(share[c] < 1e-5 for c in "ABC")
    assert 0.013 < share["D"] < 0.017 and 0.13 < share["E"] < 0.15
    assert 0.25 < share["F"] and share["H"] < 0.5


@pytest.mark.slow
def test_05_linear_against_unilateral_tires_on_classes_e_to_h():
    def change(road_class, seed):
        pair = [
            _run05(road_class, seed, contact=c, duration=12.0) for c in ("linear", "unilateral")
        ]
        aw = [bb.rms(bb.weight(r.a[:, 0], 1000.0, "Wk")[r.t >= 2.0]) for r in pair]
        return 100 * (aw[0] / aw[1] - 1), pair[1].validity.max_pitch  # linear / unilateral - 1

    e = np.array([change("E", s)[0] for s in range(4)])
    f = np.array([change("F", s)[0] for s in range(4)])
    h_pitch = np.array([change("H", s)[1] for s in range(4)])
    assert np.all((2.5 < e) & (e < 5.5))  # linear 3 to 5 % high on E
    assert -15.5 < f.min() < -14.5 and 11.5 < f.max() < 12.5  # either way on F: 15 % low, 12 % high
    assert h_pitch.min() > 1.8  # the unilateral car pitches past 1.8 rad on H


def test_05_stop_entries_and_the_readings_of_the_later_cells():
    run = _run05()
    late = np.abs(run.suspension_travel[run.t >= 2.0, :2]) > 0.125
    entries = np.sum(late[1:] & ~late[:-1], axis=0) / 18.0
    assert np.all((2.0 <= entries) & (entries <= 3.5))  # "two or three times a second"
    nominal = bb.spectral_response("H", 10.0)
    assert abs(nominal.acceleration_rms[5] / nominal.acceleration_rms[0] - 4.19) < 0.005
    assert bb.BAJA.seat_damping == 150.0


def test_05_four_roads_lie_within_one_and_a_half_standard_errors():
    shares = np.array(
        [np.mean((r := _run05(seed=s)).tire_force[r.t >= 2.0] < 0, axis=0) for s in range(4)]
    )
    error = shares.std(axis=0, ddof=1) / 2
    gauss = bb.lift_off_probability("H", 10.0)
    assert np.all(np.abs(shares.mean(axis=0) - gauss) < 1.5 * error)


# (end of notebook 05)

# --- notebook 06 ---


from bajanb.spectral import spectral_response, wheel_input_spectrum  # noqa: E402


def _road_response06(f, speed, delay=True):
    H = bb.road_transmissibility(f, bb.BAJA)
    lag = np.exp(-2j * np.pi * f * bb.BAJA.wheelbase / speed) if delay else np.ones_like(f)
    return H[:, :, 0] + H[:, :, 1] + (H[:, :, 2] + H[:, :, 3]) * lag[:, None]


def _dips06(x, y):
    return x[1:-1][(y[1:-1] < y[:-2]) & (y[1:-1] < y[2:])]


def _modes06():
    M, C, K = bb.matrices(bb.BAJA)
    return M, bb.modal_analysis(M, K)


def test_06_seat_resonates_at_the_first_mode_and_the_dips_sit_at_the_notches():
    _, modes = _modes06()
    f, wb = np.geomspace(0.2, 30.0, 3000), bb.BAJA.wheelbase
    Hr, H0 = _road_response06(f, 10.0), _road_response06(f, 10.0, delay=False)
    seat_peak = f[np.abs(Hr[:, 0]).argmax()]
    assert abs(seat_peak - modes.frequencies[0]) < 0.1 * modes.frequencies[0]
    assert abs(np.abs(Hr[:, 0]).max() - 4) < 0.3
    assert 0.2 < np.abs(H0[:, 2]).max() / np.abs(Hr[:, 2]).max() < 0.3
    heave, pitch = (np.arange(5) + 0.5) * 10 / wb, np.arange(1, 5) * 10 / wb
    for dof, notches in ((2, pitch[pitch < 30]), (1, heave[(heave > 5) & (heave < 30)])):
        found = _dips06(f, np.abs(Hr[:, dof]))
        assert all(np.abs(found - fn).min() < 0.03 * fn for fn in notches)


def test_06_seat_psd_ratio_dips_near_the_heave_notches_and_the_modes_around_the_first():
    M, modes = _modes06()
    wb, grid = bb.BAJA.wheelbase, np.geomspace(0.3, 28.0, 6000)
    h = bb.road_transmissibility(grid, bb.BAJA)[:, 0, :]

    def psd(wheelbase):
        S = wheel_input_spectrum(grid, 10.0, "C", wheelbase)
        return np.real(np.einsum("fi,fij,fj->f", h, S, h.conj()))

    dips, heave = _dips06(grid, psd(wb) / psd(0.0)), (np.arange(4) + 0.5) * 10 / wb
    assert len(dips) == 4 and np.allclose(dips, heave, rtol=0.06)
    assert np.allclose(dips[1:], heave[1:], rtol=0.004)  # "the others within 0.4 %"
    assert np.allclose(modes.frequencies[1:4], [3.21, 3.30, 3.67], atol=0.005)
    assert modes.frequencies[2] < dips[0] < modes.frequencies[3]
    assert abs(5.0 / (2 * wb) / modes.frequencies[0] - 1) < 0.03  # the 5 m/s notch on the mode
    energy = modes.shapes**2 * np.diag(M)[:, None]
    energy = energy / energy.sum(axis=0)
    names = [bb.DOF_NAMES[k] for k in energy.argmax(axis=0)]
    assert names[:4] == ["seat", "body", "pitch", "roll"]
    assert np.all(energy[:4, :4].max(axis=0) > 0.7) and np.all(energy[4:, 4:].sum(axis=0) > 0.95)
    pair = [modes.shapes[5, k] / modes.shapes[4, k] for k in (4, 5)]
    pair += [modes.shapes[7, k] / modes.shapes[6, k] for k in (6, 7)]
    assert np.sign(pair).tolist() == [-1, 1, 1, -1] and all(0.9 < abs(r) < 1.1 for r in pair)
    assert np.allclose(modes.frequencies[4:6], [11.93, 12.00], atol=0.005)
    assert 0.001 < modes.frequencies[7] - modes.frequencies[6] < 0.003


def test_06_left_right_filter_at_the_cut_off_and_the_band_ends():
    n = np.array([0.011, 0.2, 2.83])
    S = wheel_input_spectrum(n * 10.0, 10.0, "C", bb.BAJA.wheelbase)
    same, other = S[:, 0, 0].real, S[:, 0, 1].real
    roll_over_heave = (same - other) / (same + other)
    assert roll_over_heave[0] < 1e-3 and roll_over_heave[2] > 0.8
    assert abs(roll_over_heave[1] - 0.17) < 0.005
    assert abs(np.sqrt(roll_over_heave[1]) - 0.41) < 0.005


def test_06_seat_rms_grows_about_as_v_and_why():
    speeds = np.array([5.0, 7.0, 10.0, 14.0, 20.0])
    results = {v: spectral_response("C", v) for v in speeds}
    rms = np.array([results[v].acceleration_rms[0] for v in speeds])
    exponent = np.polyfit(np.log(speeds), np.log(rms), 1)[0]
    local = np.diff(np.log(rms)) / np.diff(np.log(speeds))
    assert 0.95 < exponent < 1.05 and np.allclose(local, [0.42, 1.23, 1.16, 0.91], atol=0.005)

    def seat_rms(v, wheelbase=0.0, cutoff=0.2):
        f = np.geomspace(bb.ISO_BAND[0] * v, bb.ISO_BAND[1] * v, 2000)
        h = bb.road_transmissibility(f, bb.BAJA)[:, 0, :]
        S = wheel_input_spectrum(f, v, "C", wheelbase, cutoff)
        psd = np.real(np.einsum("fi,fij,fj->f", h, S, h.conj())) * (2 * np.pi * f) ** 4
        return np.sqrt(np.trapezoid(psd, f))

    def fit(**options):
        values = [seat_rms(v, **options) for v in speeds]
        return np.polyfit(np.log(speeds), np.log(values), 1)[0]

    assert 0.55 < fit() < 0.65 and abs(fit(cutoff=1e9) - 0.5) < 1e-3
    assert seat_rms(10.0, cutoff=1e9) > seat_rms(10.0)  # in-phase tracks shake the seat more
    f1 = bb.damped_modes(*bb.matrices(bb.BAJA)).damped_frequencies[0]  # the seat's resonance
    near = [np.interp(f1, results[v].f, results[v].acceleration_psd[:, 0]) / v for v in (5.0, 10.0)]
    assert 9.5 < near[1] / near[0] < 10.5  # "about ten times higher at 10 m/s"

    def band(r, low, high):
        inside = (r.f >= low) & (r.f <= high)
        return np.trapezoid(r.acceleration_psd[inside, 0], r.f[inside])

    r5, r7 = results[5.0], results[7.0]
    share = band(r5, 2.5, 5.0) / r5.acceleration_rms[0] ** 2
    body = (band(r7, 2.5, 5.0) / 7) / (band(r5, 2.5, 5.0) / 5)
    seat = (band(r7, 0.0, 2.5) / 7) / (band(r5, 0.0, 2.5) / 5)
    assert abs(share - 0.66) < 0.01 and abs(1 - body - 0.45) < 0.01 and abs(seat - 1.7) < 0.05
    assert 0.9 < share * body + (1 - share) * seat < 1.0


def test_06_pitch_follows_the_road_slope_and_the_wheel_follows_the_body():
    f = np.geomspace(0.2, 30.0, 3000)
    Hr = _road_response06(f, 10.0)
    assert abs(np.abs(Hr[0, 2]) - 0.13) < 0.005  # "still 0.13 rad/m" at the plot's left edge
    assert np.isclose(np.abs(Hr[0, 2]), 2 * np.pi * 0.2 / 10.0, rtol=0.05)  # "2 pi f / v"
    assert 4.0 < f[np.abs(Hr[:, 5]).argmax()] < 5.0  # the front-left wheel peaks near 4 to 5 Hz
    peaks = _dips06(f, -np.abs(Hr[:, 5]))  # local maxima of the wheel's response
    assert not np.any((peaks > 10) & (peaks < 15))  # and no hop peak near 12 Hz


def test_06_damped_modes_wheels_overdamped_body_above_undamped():
    M, C, K = bb.matrices(bb.BAJA)
    damped, modes = bb.damped_modes(M, C, K), bb.modal_analysis(M, K)
    assert damped.overdamped[4:].all() and not damped.overdamped[:4].any()
    assert np.all(damped.damping_ratios[4:] > 1)  # "a zeta > 1", from pairing the two roots
    assert np.allclose(damped.damped_frequencies[:4], [1.84, 3.55, 4.74, 5.09], atol=0.005)
    assert np.all(damped.damped_frequencies[:4] > modes.frequencies[:4])  # "above its undamped"
    energy = np.abs(damped.shapes[:, :4]) ** 2 * np.diag(M)[:, None]
    assert [bb.DOF_NAMES[k] for k in energy.argmax(axis=0)] == ["seat", "body", "pitch", "roll"]
    grid = np.geomspace(0.3, 28.0, 6000)  # the seat's first dip sits next to the 3.55 Hz body mode
    h = bb.road_transmissibility(grid, bb.BAJA)[:, 0, :]

    def psd(wheelbase):
        S = wheel_input_spectrum(grid, 10.0, "C", wheelbase)
        return np.real(np.einsum("fi,fij,fj->f", h, S, h.conj()))

    assert abs(_dips06(grid, psd(bb.BAJA.wheelbase) / psd(0.0))[0] - 3.55) < 0.25


def test_06_damped_modes_have_their_own_natural_frequencies_between_two_limits():
    import dataclasses

    car = bb.BAJA
    M, C, K = bb.matrices(car)
    damped, modes = bb.damped_modes(M, C, K), bb.modal_analysis(M, K)
    own = damped.natural_frequencies[:4]
    assert np.allclose(own, [1.86, 3.69, 4.94, 5.28], atol=0.005)  # "the damped modes' own f_n"
    fd = own * np.sqrt(1 - damped.damping_ratios[:4] ** 2)  # omega_d = omega_n sqrt(1 - zeta^2)
    assert np.allclose(fd, damped.damped_frequencies[:4], rtol=1e-9)  # holds mode by mode
    stiff = {
        "front_suspension_stiffness": 1e4 * car.front_suspension_stiffness,
        "rear_suspension_stiffness": 1e4 * car.rear_suspension_stiffness,
    }
    rigid = bb.modal_analysis(*bb.matrices(dataclasses.replace(car, **stiff))[::2]).frequencies
    assert np.allclose(rigid[:4], [2.04, 4.60, 5.36, 5.76], atol=0.005)  # "rigid links"
    assert np.all((modes.frequencies[:4] < own) & (own < rigid[:4]))  # "between the two sets"


def test_06_body_heave_dip_at_the_seat_cushion_frequency_is_no_notch():
    car = bb.BAJA
    cushion = np.sqrt(car.seat_stiffness / car.seat_mass) / (2 * np.pi)
    assert abs(cushion - 2.15) < 0.005  # "2.15 Hz, printed above"
    f = np.geomspace(0.2, 30.0, 3000)
    H = bb.road_transmissibility(f, car)
    together = np.abs(H[:, 1, :].sum(axis=1))  # all four wheels lifted together: no delay
    assert np.any(np.abs(_dips06(f, together) - 2.18) < 0.03)  # "in the dashed curve too"


def test_06_at_5_m_s_the_first_notch_is_a_shoulder_and_the_second_a_dip():
    r = spectral_response("C", 5.0)
    found = _dips06(r.f, r.acceleration_psd[:, 0])
    first, second = 2.5 / bb.BAJA.wheelbase, 7.5 / bb.BAJA.wheelbase
    assert not np.any(np.abs(found - first) < 0.2 * first)  # no dip at 1.78 Hz
    assert np.any(np.abs(found - second) < 0.03 * second)  # the deep dip near 5.3 Hz
    assert round(second, 1) == 5.3  # the second notch, no longer printed at 5 m/s


def test_06_exercise_4_weighted_exponent_and_why():
    from bajanb.comfort import weighting_response

    aw = [spectral_response("C", v, curve="Wk").weighted_acceleration_rms[0] for v in (10.0, 20.0)]
    plain = [spectral_response("C", v).acceleration_rms[0] for v in (10.0, 20.0)]
    weighted, unweighted = (
        np.log(aw[1] / aw[0]) / np.log(2),
        np.log(plain[1] / plain[0]) / np.log(2),
    )
    assert abs(unweighted - 1.03) < 0.005 and weighted > unweighted > 0.5
    assert np.all(np.abs(weighting_response(np.array([3.5, 4.7]), "Wk")) > 0.88)  # "0.9 to 1"


def test_06_the_coupled_dip_follows_the_first_heave_notch_with_speed():
    f, wb = np.geomspace(0.2, 30.0, 3000), bb.BAJA.wheelbase
    found = {}
    for v in (10.0, 12.0, 14.0):
        dips = _dips06(f, np.abs(_road_response06(f, v)[:, 1]))
        found[v] = dips[np.abs(dips - v / (2 * wb)).argmin()]
    assert np.allclose([found[v] for v in (10.0, 12.0, 14.0)], [3.22, 4.05, 4.68], atol=0.005)
    ratio = [found[v] / (v / (2 * wb)) for v in (10.0, 12.0, 14.0)]
    assert np.round(ratio, 2).tolist() == [0.90, 0.95, 0.94]  # "10 %" and "5 to 6 % lower"


def test_06_dampers_lock_the_suspension_partly_most_for_pitch_and_roll():
    import dataclasses

    car = bb.BAJA
    M, C, K = bb.matrices(car)
    own = bb.damped_modes(M, C, K).natural_frequencies[:4]
    undamped = bb.modal_analysis(M, K).frequencies[:4]
    stiff = {
        "front_suspension_stiffness": 1e4 * car.front_suspension_stiffness,
        "rear_suspension_stiffness": 1e4 * car.rear_suspension_stiffness,
    }
    M_r, _, K_r = bb.matrices(dataclasses.replace(car, **stiff))
    rigid = bb.modal_analysis(M_r, K_r).frequencies[:4]
    way = 100 * (own - undamped) / (rigid - undamped)
    assert np.allclose(way, [39, 35, 79, 77], atol=0.5)  # "35 to 80 % of the way"
    assert min(way[2:]) > max(way[:2])  # "most for pitch and roll"


def test_06_slow_real_roots_creep_back_mostly_in_the_body():
    M, C, K = bb.matrices(bb.BAJA)
    damped = bb.damped_modes(M, C, K)
    slow, fast = damped.eigenvalues[4:, 0].real, damped.eigenvalues[4:, 1].real
    assert np.allclose(slow, [-12.2, -15.3, -33.6, -55.7], atol=0.05)
    assert np.allclose(-1e3 / slow, [82, 65, 30, 18], atol=0.5)  # ms: "18 to 82 ms"
    assert np.all((-1e3 / fast > 4.5) & (-1e3 / fast < 8.5))  # "5 to 8 ms"
    wheels = []
    for root in slow:
        shape = np.linalg.svd(root**2 * M + root * C + K)[2][-1]
        energy = shape**2 * np.diag(M)
        wheels.append(energy[4:].sum() / energy.sum())
    assert max(wheels[:3]) <= 0.2 and wheels[3] > 0.95  # modes 5-7 the body, mode 8 the wheels


def test_06_first_heave_notch_on_the_damped_heave_resonance_at_36_km_h():
    M, C, K = bb.matrices(bb.BAJA)
    heave = bb.damped_modes(M, C, K).damped_frequencies[1]
    notch = 10.0 / (2 * bb.BAJA.wheelbase)
    assert abs(notch / heave - 1) < 0.005  # 3.56 Hz against 3.55 Hz: "almost exactly"


def test_06_slope_and_tilt_turn_the_pitch_and_roll_dofs_against_the_inputs():
    car = bb.BAJA
    H = bb.road_transmissibility(np.array([0.0]), car)[0].real
    slope = np.array([1.0, 1.0, 0.0, 0.0])  # front raised 1 m: pitch input 1 / l
    tilt = np.array([0.0, 1.0, 1.0, 0.0])  # left raised 1 m: roll input 2 / (4 b)
    assert np.isclose(H[2] @ slope, -1 / car.wheelbase)  # z3 = -(pitch input)
    assert np.isclose(H[3] @ tilt, -2 / (4 * car.left_half_track))  # z4 = -(roll input)


def test_06_from_5_to_7_m_s_the_bands_nearly_cancel_and_the_iso_band_hardly_counts():
    r5, r7 = spectral_response("C", 5.0), spectral_response("C", 7.0)

    def band(r, low, high):
        inside = (r.f >= low) & (r.f <= high)
        return np.trapezoid(r.acceleration_psd[inside, 0], r.f[inside])

    below = band(r5, 0.0, 2.5) / r5.acceleration_rms[0] ** 2
    total = (r7.acceleration_rms[0] ** 2 / 7.0) / (r5.acceleration_rms[0] ** 2 / 5.0)
    assert abs(below - 0.32) < 0.005 and abs(total - 0.94) < 0.005
    assert abs(0.66 * 0.55 + 0.32 * 1.71 - 0.91) < 0.005  # the prose's arithmetic
    assert 0 < 1 - below - band(r5, 2.5, 5.0) / r5.acceleration_rms[0] ** 2 < 0.02  # "small rest"

    def seat_rms(v, band_limits, points):
        f = np.geomspace(band_limits[0] * v, band_limits[1] * v, points)
        h = bb.road_transmissibility(f, bb.BAJA)[:, 0, :]
        S = wheel_input_spectrum(f, v, "C", 0.0, 1e9, band_limits)
        psd = np.real(np.einsum("fi,fij,fj->f", h, S, h.conj())) * (2 * np.pi * f) ** 4
        return np.sqrt(np.trapezoid(psd, f))

    speeds = np.array([5.0, 7.0, 10.0, 14.0, 20.0])
    exponents = [
        np.polyfit(np.log(speeds), np.log([seat_rms(v, b, n) for v in speeds]), 1)[0]
        for b, n in ((bb.ISO_BAND, 2000), ((1e-4, 1e3), 8000))
    ]
    assert 5e-6 < abs(exponents[0] - exponents[1]) < 2e-5  # "only about 1e-5"


def test_06_road_input_minima_within_one_step_of_the_1_mhz_grid():
    wb, speed = bb.BAJA.wheelbase, 10.0
    top = min(28.0, bb.ISO_BAND[1] * speed)
    fine = np.linspace(0.5, top, round((top - 0.5) / 1e-3) + 1)
    S = wheel_input_spectrum(fine, speed, "C", wb)
    heave, pitch = (np.arange(9) + 0.5) * speed / wb, np.arange(1, 9) * speed / wb
    combos = (
        (np.full(4, 0.25), heave),
        (np.array([1, 1, -1, -1]) / (2 * wb), pitch),
        (np.array([-1, 1, 1, -1]) / (4 * bb.BAJA.left_half_track), heave),  # roll: as heave
    )
    for combo, notches in combos:
        psd = np.real(np.einsum("i,fij,j->f", combo, S, combo))
        minima = _dips06(fine, psd)
        expected = notches[notches < top]
        assert len(minima) == len(expected) and np.all(np.abs(minima - expected) <= 1e-3)


def test_06_seat_has_a_shoulder_at_the_first_heave_notch_and_the_delay_lowers_its_peak():
    f, wb = np.geomspace(0.2, 30.0, 3000), bb.BAJA.wheelbase
    Hr, H0 = _road_response06(f, 10.0), _road_response06(f, 10.0, delay=False)
    heave = (np.arange(4) + 0.5) * 10.0 / wb
    seat_dips = _dips06(f, np.abs(Hr[:, 0]))
    assert not np.any(np.abs(seat_dips - heave[0]) < 0.3 * heave[0])  # a shoulder, no zero
    assert all(np.abs(seat_dips - fn).min() < 0.01 * fn for fn in heave[1:])  # dips above it
    peak = f[np.abs(Hr[:, 0]).argmax()]
    assert abs(np.abs(H0[:, 0]).max() - 5.85) < 0.005 and abs(np.abs(Hr[:, 0]).max() - 4.18) < 0.005
    assert abs(abs(np.cos(np.pi * peak * wb / 10.0)) - 0.69) < 0.005  # "passes only 0.69"


def test_06_three_overdamped_pairs_join_a_slow_body_root_to_a_fast_wheel_root():
    M, C, K = bb.matrices(bb.BAJA)
    damped = bb.damped_modes(M, C, K)

    def wheel_share(root):
        energy = np.linalg.svd(root**2 * M + root * C + K)[2][-1] ** 2 * np.diag(M)
        return energy[4:].sum() / energy.sum()

    shares = [[wheel_share(r) for r in damped.eigenvalues[k].real] for k in range(4, 8)]
    body_wheel = [slow <= 0.2 and fast >= 0.7 for slow, fast in shares]
    assert body_wheel == [True, True, True, False]  # mode 8 pairs two wheel roots


def test_06_the_delayed_seat_peak_is_the_heave_filter_plus_a_little_pitch():
    f, wb = np.geomspace(0.2, 30.0, 3000), bb.BAJA.wheelbase
    H = bb.road_transmissibility(f, bb.BAJA)
    front, rear = H[:, 0, 0] + H[:, 0, 1], H[:, 0, 2] + H[:, 0, 3]  # the seat, per axle
    lag = np.exp(-2j * np.pi * f * wb / 10.0)
    delayed, together = front + rear * lag, front + rear
    heave_part = (front + rear) / 2 * (1 + lag)  # what the heave filter passes
    pitch_part = (front - rear) / 2 * (1 - lag)  # the pitch input, through unequal axles
    assert np.allclose(heave_part + pitch_part, delayed)
    k = np.abs(delayed).argmax()  # 1.83 Hz
    assert np.isclose(abs(heave_part[k]), abs(np.cos(np.pi * f[k] * wb / 10.0) * together[k]))
    assert abs(pitch_part[k]) > 0.1 * abs(together[k])  # the front and rear differ at the seat
    assert round(abs(delayed[k] / together[k]), 2) == 0.72  # "0.72 of the dashed one"
    assert round(abs(np.cos(np.pi * f[k] * wb / 10.0)), 2) == 0.69  # "the small rest": 0.03


def test_06_exercise_3_roll_is_half_the_heave_input_at_a_wave_shorter_than_the_cut_off():
    from bajanb.exercises import ANSWERS

    wavelength = ANSWERS["06.3"].compute()
    S = wheel_input_spectrum([10.0 / wavelength], 10.0, "C", bb.BAJA.wheelbase)[0]
    same, other = S[0, 0].real, S[0, 1].real
    assert np.isclose((same - other) / (same + other), 0.5, rtol=1e-9)
    assert wavelength < 1 / 0.2  # "shorter than the cut-off's 5 m"


def test_06_total_variance_per_unit_speed_sets_the_local_exponent_5_to_7_m_s():
    r5, r7 = spectral_response("C", 5.0), spectral_response("C", 7.0)
    total = (r7.acceleration_rms[0] ** 2 / 7.0) / (r5.acceleration_rms[0] ** 2 / 5.0)
    local = np.log(r7.acceleration_rms[0] / r5.acceleration_rms[0]) / np.log(1.4)
    assert np.isclose(local, (1 + np.log(total) / np.log(1.4)) / 2)
    assert round(total, 3) == 0.945 and round((1 + np.log(0.945) / np.log(1.4)) / 2, 2) == 0.42
    above = r5.f >= 5.0  # "the small rest above 5 Hz (1 %, x2.73)"
    above7 = r7.f >= 5.0
    rest5 = np.trapezoid(r5.acceleration_psd[above, 0], r5.f[above])
    rest7 = np.trapezoid(r7.acceleration_psd[above7, 0], r7.f[above7])
    assert round(100 * rest5 / r5.acceleration_rms[0] ** 2) == 1
    assert round((rest7 / 7.0) / (rest5 / 5.0), 2) == 2.73


# (end of notebook 06)


def test_06_overdamped_modes_fast_roots_are_the_wheels():
    M, C, K = bb.matrices(bb.BAJA)
    damped = bb.damped_modes(M, C, K)
    shares = []
    for k in range(4, 8):
        slow, fast = damped.eigenvalues[k].real
        assert np.allclose(damped.eigenvalues[k].imag, 0.0) and fast < slow < 0  # real roots
        shape = np.linalg.svd(fast**2 * M + fast * C + K)[2][-1]
        energy = shape**2 * np.diag(M)
        shares.append(energy[4:].sum() / energy.sum())
    assert min(shares) >= 0.70  # "70 % or more of those roots' kinetic energy is in the wheels"
    fast = damped.eigenvalues[4:, 1].real
    assert np.isclose(fast.max(), -122.5, atol=0.05) and np.isclose(fast.min(), -206.6, atol=0.05)
    root = fast.min()  # "at -206.6 1/s that 70 % is spread over four wheels": roll is largest
    energy = np.linalg.svd(root**2 * M + root * C + K)[2][-1] ** 2 * np.diag(M)
    assert bb.DOF_NAMES[energy.argmax()] == "roll" and energy[4:].max() < energy[3]


def test_06_dips_within_1_percent_and_the_coupled_first_heave_notch():
    f, wb = np.geomspace(0.2, 30.0, 3000), bb.BAJA.wheelbase
    Hr, H0 = _road_response06(f, 10.0), _road_response06(f, 10.0, delay=False)
    heave, pitch = (np.arange(5) + 0.5) * 10 / wb, np.arange(1, 5) * 10 / wb
    within = ((2, pitch[pitch < 30], 0.011), (1, heave[(heave > 5) & (heave < 30)], 0.005))
    for dof, notches, rtol in within:  # "within about 1 %" (7.20 against 7.13 Hz: 1.07 %)
        found = _dips06(f, np.abs(Hr[:, dof]))
        assert all(np.abs(found - fn).min() < rtol * fn for fn in notches)
    solid, dashed = _dips06(f, np.abs(Hr[:, 1])), _dips06(f, np.abs(H0[:, 1]))
    coupled = solid[np.abs(solid - 3.22) < 0.02]
    assert len(coupled) == 1 and not np.any(np.abs(dashed - coupled[0]) < 0.2)  # solid only
    assert abs(1 - coupled[0] / heave[0] - 0.10) < 0.01  # 10 % below the first notch


def test_06_seat_mode_band_wins_from_7_to_14_m_s():
    r7, r14 = spectral_response("C", 7.0), spectral_response("C", 14.0)

    def per_speed(low, high):
        inside7, inside14 = (r7.f >= low) & (r7.f <= high), (r14.f >= low) & (r14.f <= high)
        v7 = np.trapezoid(r7.acceleration_psd[inside7, 0], r7.f[inside7]) / 7.0
        return np.trapezoid(r14.acceleration_psd[inside14, 0], r14.f[inside14]) / 14.0 / v7

    assert abs(per_speed(0.0, 2.5) - 3.84) < 0.01 and abs(per_speed(2.5, 5.0) - 0.94) < 0.01


def test_06_at_5_m_s_the_seat_peaks_below_the_body_heave_through_its_cushion():
    car = bb.BAJA
    r = spectral_response("C", 5.0)
    band = (r.f >= 2.0) & (r.f <= 5.0)
    seat, heave = r.f[band][r.acceleration_psd[band][:, :2].argmax(axis=0)]
    assert abs(seat - 3.07) < 0.005 and abs(heave - 3.67) < 0.005  # "at 3.07 Hz" and "3.67 Hz"
    cushion = np.sqrt(car.seat_stiffness / car.seat_mass) / (2 * np.pi)  # 2.15 Hz
    assert cushion < seat < heave
    f = np.linspace(cushion, 5.0, 50)  # "passes less and less above its own 2.15 Hz"
    w = 2 * np.pi * f
    k, c, m = car.seat_stiffness, car.seat_damping, car.seat_mass
    passed = np.abs((k + 1j * w * c) / (k - w**2 * m + 1j * w * c))
    assert np.all(np.diff(passed) < 0)


def test_06_the_5_m_s_notch_sits_inside_the_seat_resonance_band():
    damped = bb.damped_modes(*bb.matrices(bb.BAJA))
    fd, zeta, fn = (
        x[0] for x in (damped.damped_frequencies, damped.damping_ratios, damped.natural_frequencies)
    )
    notch = 5.0 / (2 * bb.BAJA.wheelbase)
    assert round(100 * (1 - notch / fd)) == 3  # "about 3 % below the seat's resonance"
    assert abs(2 * zeta * fn - 0.5) < 0.05 and abs(notch - fd) < zeta * fn  # inside the band


def test_06_slow_real_roots_are_pitch_roll_and_heave_of_the_sprung_body():
    M, C, K = bb.matrices(bb.BAJA)
    damped = bb.damped_modes(M, C, K)
    main = []
    for root in damped.eigenvalues[4:7, 0].real:
        shape = np.linalg.svd(root**2 * M + root * C + K)[2][-1]
        main.append(bb.DOF_NAMES[np.argmax(shape**2 * np.diag(M))])
    assert sorted(main) == sorted(["pitch", "roll", "body"])  # "pitch, roll or heave"


def test_06_exercise_4_wk_passes_half_at_1_to_2_hz_and_all_at_4_to_8_hz():
    from bajanb.comfort import weighting_response

    low = np.abs(weighting_response(np.linspace(1.0, 2.0, 11), "Wk"))
    high = np.abs(weighting_response(np.linspace(4.0, 8.0, 11), "Wk"))
    assert np.all(np.abs(low - 0.5) < 0.05) and np.all(np.abs(high - 1.0) < 0.1)


def test_06_at_20_m_s_the_first_heave_notch_empties_5_to_9_hz_below_the_10_m_s_curve():
    slow, fast = spectral_response("C", 10.0), spectral_response("C", 20.0)
    band = (fast.f >= 5.0) & (fast.f <= 9.0)
    below = fast.acceleration_psd[band, 0] < np.interp(
        fast.f[band], slow.f, slow.acceleration_psd[:, 0]
    )
    assert np.all(below)  # "between about 5 and 9 Hz the 20 m/s curve lies below"
    notch = 20.0 / (2 * bb.BAJA.wheelbase)
    assert np.isclose(notch, 10.0 / bb.BAJA.wheelbase) and abs(notch - 7.13) < 0.005


def test_06_exercise_4_wk_band_2_5_to_5_hz_gains_most_and_5_to_8_hz_collapses():
    from bajanb.comfort import weighting_response

    def variance(result, low, high, weighted=True):
        inside = (result.f >= low) & (result.f <= high)
        wk = np.abs(weighting_response(result.f[inside], "Wk")) ** 2 if weighted else 1.0
        return np.trapezoid(wk * result.acceleration_psd[inside, 0], result.f[inside])

    r10, r20 = spectral_response("C", 10.0), spectral_response("C", 20.0)

    def gain(band, weighted=True):  # per unit speed, 10 to 20 m/s
        return (variance(r20, *band, weighted) / 20.0) / (variance(r10, *band, weighted) / 10.0)

    assert abs(gain((2.5, 5.0)) - 3.4) < 0.05 and abs(gain((5.0, 8.0)) - 0.09) < 0.005
    assert gain((2.5, 5.0)) > gain((0.0, 2.5))  # "gains most"
    assert abs(gain((2.5, 5.0), weighted=False) - 3.8) < 0.05  # "x3.8 on the unweighted curves"


# --- notebook 07 ---


def test_07_half_damping_raises_seat_aw_and_lowers_body_rms():
    from bajanb.explorer import seat_response

    base = seat_response("D", 27.0)
    soft = seat_response("D", 27.0, damping_scale=0.5)
    assert 0 < soft.seat_weighted_rms / base.seat_weighted_rms - 1 < 0.06  # "a few percent"
    assert -0.23 < soft.body_rms / base.body_rms - 1 < -0.17  # the record: "-19.4 %", the readout
    spectral = bb.spectral_response("D", 7.5)
    high = spectral.f > 5.0
    share = [
        np.trapezoid(spectral.acceleration_psd[high, dof], spectral.f[high])
        / spectral.acceleration_rms[dof] ** 2
        for dof in (0, 1)
    ]
    assert 0.4 < share[1] < 0.55 and 0.02 < share[0] < 0.04  # "about half", "about 3 %"
    from bajanb.explorer import range_flags

    assert range_flags(base) == () and range_flags(soft) == ()  # "no flag"
    # "+3.6 % on the record ... what is left is still 2 points" against +1.7 %
    half = [
        bb.spectral_response("D", 7.5, params=r.params, curve="Wk").weighted_acceleration_rms[0]
        for r in (base, soft)
    ]
    left = 100 * (soft.seat_weighted_rms / base.seat_weighted_rms - half[1] / half[0])
    assert 1.5 < left < 2.5
    assert abs(1 / (base.f[1] - base.f[0]) - 4.1) < 0.05  # "segments ... 4.1 s long"


def test_07_class_h_is_past_the_models_range():
    from bajanb.explorer import seat_response

    paper = seat_response("H", 36.0)
    assert 0.43 < paper.lift_off.max() < 0.47  # "about 45 %"
    assert 0.65 < paper.angle_3sigma[0] < 0.75  # "0.7 rad (40 degrees)"
    assert 38 < np.degrees(paper.angle_3sigma[0]) < 43


def test_07_which_slider_moves_which_mode():
    from bajanb.explorer import SLIDERS, mode_names, mode_sensitivity

    frequencies, names = mode_names()
    row = dict(zip(SLIDERS, 100 * (mode_sensitivity(1.25) - 1), strict=True))
    mode = {name: j for j, name in enumerate(names)}
    front = [mode["front_right"], mode["front_left"]]
    rear = [mode["rear_left"], mode["rear_right"]]
    assert np.all(row["stiffness_scale"] > 1)
    top = max(row["stiffness_scale"][:4])
    assert top in (row["stiffness_scale"][mode["pitch"]], row["stiffness_scale"][mode["roll"]])
    assert np.all(np.abs(row["rear_stiffness_scale"][front]) < 0.1)
    assert np.all(row["rear_stiffness_scale"][rear] > 3)
    assert (
        row["rear_stiffness_scale"][mode["pitch"]] > 3 < row["rear_stiffness_scale"][mode["roll"]]
    )
    cushion = row["seat_stiffness_scale"]
    assert sorted(np.argsort(cushion)[-2:].tolist()) == sorted([mode["seat"], mode["body"]])
    assert np.all(np.abs(cushion[4:]) < 0.1)
    strain = _07_strain_shares()
    suspension = strain[1:5].sum(axis=0)
    assert np.allclose(suspension[[2, 3, 1]], [0.63, 0.64, 0.37], atol=0.006)
    assert abs(strain[0, 1] - 0.45) < 0.006 and strain[0, 2] < 0.05
    rayleigh = 100 * (np.sqrt(1 + 0.25 * suspension[:4]) - 1)
    assert np.allclose(
        rayleigh, row["stiffness_scale"][:4], atol=1.0
    )  # "within a point of the table"


def test_07_speed_damping_and_cushion():
    from bajanb.explorer import car, mode_names, seat_response

    doubled = [bb.spectral_response("D", v).acceleration_rms[0] for v in (7.5, 15.0)]
    assert doubled[1] / doubled[0] > 2  # "by more than 2"
    aw = {
        s: bb.spectral_response(
            "D", 7.5, params=car(damping_scale=s), curve="Wk"
        ).weighted_acceleration_rms[0]
        for s in (0.5, 1.0, 2.0)
    }
    assert aw[2.0] > aw[1.0] and aw[0.5] > aw[1.0]  # both ways away from Table 2 raise a_w here
    spectral = {s: bb.spectral_response("D", 7.5, params=car(damping_scale=s)) for s in (0.5, 1, 2)}
    band = (spectral[1].f > 1.5) & (spectral[1].f < 4.0)
    assert (
        spectral[0.5].acceleration_psd[band, 0].max() > spectral[1].acceleration_psd[band, 0].max()
    )
    weighted = [
        bb.spectral_response("D", v, curve="Wk").weighted_acceleration_rms[0] for v in (7.5, 15)
    ]
    assert abs(weighted[1] / weighted[0] - 1.93) < 0.005  # "a_w roughly doubles", "x 1.93"
    assert abs(spectral[1].f[spectral[1].acceleration_psd[:, 0].argmax()] - 1.83) < 0.005
    base, soft = seat_response("D", 27.0), seat_response("D", 27.0, seat_stiffness_scale=0.5)
    modes = [mode_names(r.params)[0][mode_names(r.params)[1].index("seat")] for r in (base, soft)]
    assert np.allclose(modes, [1.75, 1.39], atol=0.005)
    width = base.f[1] - base.f[0]
    assert abs(width - 0.244) < 0.001
    for r, m in zip((base, soft), modes, strict=True):  # "the peak sits above the undamped mode"
        exact = bb.spectral_response("D", 7.5, params=r.params)
        assert _07_peak(exact.f, exact.acceleration_psd[:, 0]) > m


def test_07_exercise_cushion_beats_dampers():
    import scipy.optimize

    from bajanb.explorer import car

    def seat_aw(scale, cushion):
        params = car(damping_scale=scale, seat_stiffness_scale=cushion)
        return bb.spectral_response("D", 10.0, params=params, curve="Wk").weighted_acceleration_rms[
            0
        ]

    table2, cushion_only = seat_aw(1.0, 1.0), seat_aw(1.0, 0.5)
    dampers = scipy.optimize.minimize_scalar(
        lambda s: seat_aw(s, 1.0), bounds=(0.25, 4.0), method="bounded"
    ).fun
    assert 0.3 < 1 - cushion_only / table2 < 0.36 and 0 < 1 - dampers / table2 < 0.01


def test_07_half_damping_in_the_frequency_domain_and_the_cushion_shares():
    from bajanb.explorer import SLIDERS, car, mode_sensitivity

    half = [
        bb.spectral_response(
            "D", 7.5, params=car(damping_scale=s), curve="Wk"
        ).weighted_acceleration_rms[0]
        for s in (1.0, 0.5)
    ]
    assert abs(100 * (half[1] / half[0] - 1) - 1.7) < 0.05  # "+1.7 % in the frequency domain"
    strain = _07_strain_shares()
    assert np.allclose(strain[0, :2], [0.52, 0.45], atol=0.005)  # "52 against 45 %"
    first_order = 100 * (np.sqrt(1 + 0.25 * strain[0, :2]) - 1)
    assert np.allclose(first_order, [6.3, 5.4], atol=0.05)  # "first order: 6.3 and 5.4 %"
    cushion = 100 * (mode_sensitivity(1.25)[SLIDERS.index("seat_stiffness_scale")] - 1)
    assert np.allclose(cushion[:2], [5.4, 6.4], atol=0.05)  # the table: the order reverses
    from bajanb.explorer import seat_response

    base, soft = seat_response("D", 27.0), seat_response("D", 27.0, seat_stiffness_scale=0.5)
    width = base.f[1] - base.f[0]
    for record in (base, soft):  # "the record's Welch PSD finds it within one of its bins"
        exact = bb.spectral_response("D", 7.5, params=record.params)
        assert (
            abs(_07_peak(record.f, record.psd) - _07_peak(exact.f, exact.acceleration_psd[:, 0]))
            < width
        )


def test_07_damping_moves_the_damped_resonances():
    from bajanb.explorer import car

    found = {}
    for s in (0.5, 1.0, 2.0):
        damped = bb.damped_modes(*bb.matrices(car(damping_scale=s)))
        r = bb.spectral_response("D", 7.5, params=car(damping_scale=s))
        found[s] = damped.damped_frequencies[2], r.f[r.acceleration_psd[:, 0].argmax()]
        assert damped.overdamped[4:].all() == (s >= 1.0)  # "at Table 2's and above, overdamped"
    assert np.allclose([found[s][0] for s in found], [3.50, 4.74, 5.15], atol=0.005)
    assert np.allclose([found[s][1] for s in found], [1.76, 1.83, 1.93], atol=0.005)


def test_07_records_scatter_and_damping_bands():
    from bajanb.explorer import car, seat_response

    for kmh, error in ((27.0, 0.08), (54.0, -0.05)):  # "8 % above", "5 % below"
        record = seat_response("D", kmh).seat_rms
        assert (
            abs(record / bb.spectral_response("D", kmh / 3.6).acceleration_rms[0] - 1 - error)
            < 0.005
        )
    parts = {}  # the seat's Wk-weighted r.m.s. in 1.5-4, 4-8 and 8-20 Hz
    for s in (0.5, 1.0, 2.0):
        r = bb.spectral_response("D", 7.5, params=car(damping_scale=s))
        psd = r.acceleration_psd[:, 0] * np.abs(bb.weighting_response(r.f, "Wk")) ** 2
        parts[s] = np.array(
            [
                np.sqrt(
                    np.trapezoid(psd[(r.f >= lo) & (r.f <= hi)], r.f[(r.f >= lo) & (r.f <= hi)])
                )
                for lo, hi in ((1.5, 4.0), (4.0, 8.0), (8.0, 20.0))
            ]
        )
    assert parts[0.5][0] > parts[1.0][0] > parts[2.0][0]  # "halved, the 1.5 to 4 Hz band rises"
    assert parts[2.0][1] > 1.4 * parts[1.0][1]  # "doubled, the 4 to 8 Hz band grows"
    assert parts[2.0][2] - parts[1.0][2] < 0.01 * parts[1.0][1]  # "the tail hardly moves"
    assert parts[2.0][1] - parts[1.0][1] > 10 * (parts[2.0][2] - parts[1.0][2])
    assert parts[0.5][1] < parts[1.0][1]  # "halved, the 4 to 8 Hz band drops (0.60 to 0.43)"


def _07_strain_shares():
    """Each spring's share of each undamped mode's strain energy, shape (9, 8): rows the
    cushion, the four suspension links (as ``spring_damper_links`` orders them) and the four
    tires; columns Table 2's modes (the notebook's ``links @ shapes`` reading)."""
    from bajanb.fullcar import spring_damper_links, tire_stiffness

    shapes = bb.modal_analysis(*bb.matrices(bb.BAJA)[::2]).shapes
    links, link_stiffness, _ = spring_damper_links(bb.BAJA)
    strain = np.vstack(
        [
            link_stiffness[:, None] * (links @ shapes) ** 2,
            tire_stiffness()[:, None] * shapes[4:] ** 2,
        ]
    )
    return strain / strain.sum(axis=0)


def _07_peak(f, psd):
    """Hz: the highest PSD bin between 0.5 and 4 Hz (the notebook's ``peak``)."""
    inside = (f > 0.5) & (f < 4.0)
    return f[inside][np.argmax(psd[inside])]


def test_07_softer_dampers_help_grip():
    from bajanb.explorer import car

    table2, half = (bb.spectral_response("D", 7.5, params=car(damping_scale=s)) for s in (1, 0.5))
    # "the tire's load varies less": every tire's dynamic load r.m.s. falls
    assert np.all(half.tire_load_rms < table2.tire_load_rms)
    pulls = [bb.lift_off_probability("D", 7.5, params=car(damping_scale=s)).max() for s in (1, 0.5)]
    assert pulls[1] < 0.2 * pulls[0]  # "falls from 0.485 to 0.078 %"
    # "the wheel moves more": the front-left wheel's acceleration r.m.s. rises
    assert half.acceleration_rms[5] > table2.acceleration_rms[5]
    # "lowers the body's r.m.s. acceleration by 20 %", frequency domain: about a fifth
    assert -0.23 < half.acceleration_rms[1] / table2.acceleration_rms[1] - 1 < -0.17
    # "class E stays under the flag at 60 km/h ... and trips it at 72 km/h (21.9 %)"
    assert bb.lift_off_probability("E", 15.0).max() < 0.2 < bb.lift_off_probability("E", 20.0).max()


def test_07_wk_is_near_one_from_4_to_10_hz():
    plateau = np.abs(bb.weighting_response(np.linspace(4.0, 10.0, 61), "Wk"))
    low = np.abs(bb.weighting_response(np.linspace(1.0, 2.0, 11), "Wk"))
    assert np.all((0.95 < plateau) & (plateau < 1.06))  # "about 1 from 4 to 10 Hz (its plateau)"
    assert np.all((0.45 < low) & (low < 0.56))  # "about half at 1 to 2 Hz"
    ends = np.abs(bb.weighting_response(np.array([0.5, 1.0, 10.0, 20.0]), "Wk"))
    assert ends[0] < ends[1] and ends[3] < ends[2]  # "falling off on either side"


def test_07_stiffer_cushion_bounce_passes_pitch():
    from bajanb.explorer import car, mode_names

    (f0, names0), (f1, names1) = mode_names(), mode_names(car(seat_stiffness_scale=1.25))
    base = dict(zip(names0, f0, strict=True))
    stiff = dict(zip(names1, f1, strict=True))
    assert abs(base["body"] - 3.21) < 0.005 and abs(stiff["body"] - 3.42) < 0.005  # "3.21 to 3.42"
    assert base["body"] < base["pitch"] < stiff["body"]  # "pushed up past pitch"
    assert abs(100 * (stiff["pitch"] / base["pitch"] - 1) + 0.3) < 0.05  # "pitch down (-0.3 %)"
    assert np.all(np.sort(f1) >= np.sort(f0) * (1 - 1e-12))  # "sorted, no frequency falls"
    assert abs(stiff["pitch"] - 3.29) < 0.005  # "the pitch-like mode ends lower (3.29 Hz)"
    assert abs(base["pitch"] - base["body"] - 0.09) < 0.005  # "their 0.09 Hz gap"
    # first order, each shape kept: "would carry the bounce (3.38 Hz) past pitch (3.31 Hz)"
    first = f0[:4] * np.sqrt(1 + 0.25 * _07_strain_shares()[0, :4])
    order = {name: first[j] for j, name in enumerate(names0[:4])}
    assert abs(order["body"] - 3.38) < 0.005 and abs(order["pitch"] - 3.31) < 0.005
    assert abs(order["seat"] - 1.86) < 0.005 and abs(stiff["seat"] - 1.84) < 0.005
    assert abs(order["body"] - base["body"] - 0.17) < 0.005  # "moves the bounce 0.17 Hz"
    # "they repel": the exact pair lies wider apart than the first-order pair, the seat lower
    assert stiff["body"] - stiff["pitch"] > order["body"] - order["pitch"]
    assert stiff["seat"] < order["seat"]
    # measured against first order: seat +5.4 against +6.3 %, bounce +6.4 against +5.4 %
    missed = [100 * abs(stiff[n] - order[n]) / base[n] for n in ("seat", "body")]
    assert all(0.5 < m < 1.5 for m in missed)


def test_07_dampers_lift_pitch_above_undamped_toward_rigid_link():
    import dataclasses

    from bajanb.explorer import car, mode_names

    frequencies, names = mode_names()
    undamped_pitch = frequencies[names.index("pitch")]
    assert abs(undamped_pitch - 3.30) < 0.005
    rigid = dataclasses.replace(
        bb.BAJA,
        front_suspension_stiffness=1e3 * bb.BAJA.front_suspension_stiffness,
        rear_suspension_stiffness=1e3 * bb.BAJA.rear_suspension_stiffness,
    )
    rigid_f, rigid_names = mode_names(rigid)
    rigid_pitch = rigid_f[rigid_names.index("pitch")]
    assert abs(rigid_pitch - 5.36) < 0.005  # "a car with rigid suspension (pitch 5.36 Hz)"
    pitch = {}
    for s in (0.5, 1.0, 2.0, 100.0):
        damped = bb.damped_modes(*bb.matrices(car(damping_scale=s)))
        pitch[s] = damped.damped_frequencies[2]
        zeta = damped.damping_ratios[4:]
        if s == 0.5:
            assert np.all((0.55 < zeta) & (zeta < 0.85))  # "zeta 0.6 to 0.8"
        else:
            assert np.all(zeta > 1)  # "overdamped (zeta over 1)"
    assert undamped_pitch < pitch[0.5] < pitch[1.0] < pitch[2.0] < pitch[100.0] < rigid_pitch
    assert rigid_pitch - pitch[100.0] < 0.02  # "its modes tend to those of ... rigid suspension"
    assert round(bb.BAJA.front_tire_stiffness / 1e3) == 39  # "the tires (39 and 48 kN/m)"
    assert round(bb.BAJA.rear_tire_stiffness / 1e3) == 48
    damped = bb.damped_modes(*bb.matrices(car(damping_scale=0.5))).damped_frequencies
    assert np.all(damped[2:4] < 4.0)  # half damping: pitch and roll "fall into" 1.5 to 4 Hz


def test_07_speed_wheelbase_delay_explains_most_of_the_excess():
    assert abs(bb.BAJA.wheelbase - 1.40) < 0.005  # "l = 1.40 m"
    seat = bb.damped_modes(*bb.matrices(bb.BAJA)).damped_frequencies[0]
    assert abs(seat - 1.84) < 0.005
    delays = [bb.BAJA.wheelbase / v for v in (7.5, 15.0)]
    assert np.allclose(delays, [0.19, 0.09], atol=0.005)  # "0.19 s at 27 km/h, 0.09 s at 54"
    weights = [np.cos(np.pi * seat * tau) ** 2 for tau in delays]
    assert np.allclose(weights, [0.22, 0.73], atol=0.005)  # "0.22 ... and 0.73"
    ratio = {
        cutoff: bb.spectral_response("D", 15.0, cutoff=cutoff).acceleration_rms[0]
        / bb.spectral_response("D", 7.5, cutoff=cutoff).acceleration_rms[0]
        for cutoff in (0.2, 1e3)  # the course's coherence; left and right all but identical
    }
    assert abs(ratio[0.2] - 2.28) < 0.005
    # "most of the excess over sqrt 2 is that delay; the left/right coherence adds the rest"
    assert ratio[1e3] - np.sqrt(2) > 0.5 * (ratio[0.2] - np.sqrt(2))
    assert ratio[1e3] < ratio[0.2]


def test_07_class_e_flag_trips_near_60_kmh():
    import scipy.optimize

    crossing = scipy.optimize.brentq(
        lambda kmh: bb.lift_off_probability("E", kmh / 3.6).max() - 0.2, 54.0, 72.0
    )
    assert 57.0 < crossing < 63.0  # "class E stays under the flag at 60 km/h (19.9 % there)"


def test_07_exercise_class_c_dampers_doubled():
    from bajanb.explorer import car

    stiff = car(damping_scale=2.0)
    aw = {
        (c, v): bb.spectral_response(c, v, params=stiff, curve="Wk").weighted_acceleration_rms[0]
        for c, v in (("D", 7.5), ("D", 15.0), ("C", 15.0))
    }
    assert abs(aw["D", 7.5] - 1.26) < 0.005  # "1.26 (dampers x 2 on class D at 27 km/h)"
    assert abs(aw["D", 15.0] / aw["D", 7.5] - 1.74) < 0.005  # "x 1.74, not x 1.93"
    # the class factor is exact: linear model, class C = class D's PSD / 4
    assert np.isclose(0.5 * aw["D", 15.0], aw["C", 15.0], rtol=1e-9)
    # the speed ratio is not: with the dampers doubled it is not Table 2's x 1.93, and the
    # product of the printed numbers misses the answer by more than check's 2 %
    assert abs(aw["D", 15.0] / aw["D", 7.5] - 1.93) > 0.1
    assert abs(0.5 * 1.26 * 1.93 / aw["C", 15.0] - 1) > 0.05
    # "the worst tire then pulls under 1 % of the time, far under the flag"
    assert bb.lift_off_probability("C", 15.0, params=stiff).max() < 0.01


def test_07_printed_readings_in_the_damping_section():
    from bajanb.explorer import car, mode_names

    rigid_f, rigid_names = mode_names(car(stiffness_scale=1e3))
    assert abs(rigid_f[rigid_names.index("pitch")] - 5.36) < 0.005  # the printed rigid pitch
    rigid_roll = rigid_f[rigid_names.index("roll")]
    assert abs(rigid_roll - 5.75) < 0.005  # "roll 5.75 Hz"
    # "doubled, they are at 5.15 and 5.54 Hz already", below the rigid pitch and roll
    doubled = bb.damped_modes(*bb.matrices(car(damping_scale=2.0))).damped_frequencies[2:4]
    assert np.allclose(doubled, [5.15, 5.54], atol=0.005)
    assert doubled[0] < 5.36 and doubled[1] < rigid_roll
    same = [bb.spectral_response("D", v, cutoff=1e3).acceleration_rms[0] for v in (7.5, 15.0)]
    assert abs(same[1] / same[0] - 2.10) < 0.005  # "the ratio is still x 2.10"
    assert abs(100 * bb.lift_off_probability("E", 60 / 3.6).max() - 19.9) < 0.05  # "19.9 % there"


def test_07_damper_against_spring_at_the_pitch_resonance():
    from bajanb.explorer import car

    ratio = {}  # c omega / k at the damped pitch frequency, front and rear
    for s in (0.5, 1.0, 2.0):
        params = car(damping_scale=s)
        omega = 2 * np.pi * bb.damped_modes(*bb.matrices(params)).damped_frequencies[2]
        ratio[s] = np.array(
            [
                params.front_suspension_damping * omega / params.front_suspension_stiffness,
                params.rear_suspension_damping * omega / params.rear_suspension_stiffness,
            ]
        )
    assert np.all((0.6 < ratio[0.5]) & (ratio[0.5] < 1.3))  # "about 1 halved"
    # "about 2 (rear) and 3 (front) at Table 2's damping"
    assert abs(ratio[1.0][0] - 3.0) < 0.2 and abs(ratio[1.0][1] - 2.0) < 0.2
    assert np.all((4.0 < ratio[2.0]) & (ratio[2.0] < 7.0))  # "4 to 7 doubled"


def _07_weighted_bands(result, bands):
    """m/s^2: the seat's Wk-weighted r.m.s. in each (lo, hi) band of a spectral response."""
    psd = result.acceleration_psd[:, 0] * np.abs(bb.weighting_response(result.f, "Wk")) ** 2
    inside = [(result.f >= lo) & (result.f <= hi) for lo, hi in bands]
    return np.array([np.sqrt(np.trapezoid(psd[band], result.f[band])) for band in inside])


def test_07_seat_aw_is_a_small_net_of_two_weighted_bands():
    from bajanb.explorer import car, seat_response

    table2, half = (
        bb.spectral_response("D", 7.5, params=car(damping_scale=s), curve="Wk") for s in (1.0, 0.5)
    )
    aw = [r.weighted_acceleration_rms[0] for r in (table2, half)]
    # "alone, this record reads Table 2's a_w 5 % high: 1.16 against 1.10 m/s^2"
    record = seat_response("D", 27.0).seat_weighted_rms
    assert abs(record - 1.16) < 0.005 and abs(aw[0] - 1.10) < 0.005
    assert abs(record / aw[0] - 1.05) < 0.01
    # "that band holds 30 % of a_w^2, 1.5 to 4 Hz 64 %"
    bands = ((0.0, 1.5), (1.5, 4.0), (4.0, 8.0), (8.0, 20.0))
    parts = {s: _07_weighted_bands(r, bands) for s, r in ((1.0, table2), (0.5, half))}
    share = parts[1.0] ** 2 / aw[0] ** 2
    assert abs(share[1] - 0.64) < 0.005 and abs(share[2] - 0.30) < 0.005
    # "half the damping moves these two bands in opposite directions; the +1.7 % is their net"
    assert parts[0.5][1] > parts[1.0][1] and parts[0.5][2] < parts[1.0][2]
    rise = parts[0.5][1] ** 2 - parts[1.0][1] ** 2
    fall = parts[1.0][2] ** 2 - parts[0.5][2] ** 2
    net = aw[1] ** 2 - aw[0] ** 2
    assert 0 < net < 0.3 * rise and 0 < net < 0.3 * fall  # small against either band's move
    # "the four bands' squares add up to a_w^2 (0.26^2 + 0.88^2 + 0.60^2 + 0.049^2 = 1.10^2)"
    assert np.allclose(parts[1.0], [0.26, 0.88, 0.60, 0.049], atol=[0.005, 0.005, 0.005, 0.0005])
    assert abs(np.sum(parts[1.0] ** 2) / aw[0] ** 2 - 1) < 0.01
    assert abs(np.sqrt(np.sum(np.array([0.26, 0.88, 0.60, 0.049]) ** 2)) - 1.10) < 0.005


def test_07_first_order_cushion_estimate_is_rayleighs_upper_bound():
    from bajanb.explorer import car

    M, _, K = bb.matrices(bb.BAJA)
    stiff_K = bb.matrices(car(seat_stiffness_scale=1.25))[2]
    shape = bb.modal_analysis(M, K).shapes[:, 0]  # Table 2's seat mode
    quotient = shape @ stiff_K @ shape / (shape @ M @ shape)  # Rayleigh's, in the stiffer car
    f_quotient = np.sqrt(quotient) / (2 * np.pi)
    first = bb.modal_analysis(M, K).frequencies[0] * np.sqrt(1 + 0.25 * _07_strain_shares()[0, 0])
    # "the first-order estimate is Rayleigh's quotient of Table 2's shape in the stiffer car"
    assert np.isclose(f_quotient, first, rtol=1e-9)
    lowest = bb.modal_analysis(M, stiff_K).frequencies[0]
    assert lowest <= f_quotient  # "for the lowest mode ... an upper bound"
    rng = np.random.default_rng(7)  # any trial shape
    for trial in rng.standard_normal((20, 8)):
        assert lowest**2 <= (trial @ stiff_K @ trial / (trial @ M @ trial)) / (2 * np.pi) ** 2


def test_07_proportional_damping_keeps_fd_below_fn():
    M, C, K = bb.matrices(bb.BAJA)
    modes = bb.damped_modes(M, 0.5 * M + 2e-3 * K, K)  # C = alpha M + beta K
    under = ~modes.overdamped
    assert under.any()
    expected = modes.natural_frequencies * np.sqrt(1 - modes.damping_ratios**2)
    assert np.allclose(modes.damped_frequencies[under], expected[under], rtol=1e-6)
    assert np.all(modes.damped_frequencies[under] < modes.natural_frequencies[under])
    # the course's dampers: the damped pitch resonance above the undamped pitch mode
    assert bb.damped_modes(M, C, K).damped_frequencies[2] > bb.modal_analysis(M, K).frequencies[2]


def test_07_seat_mode_moves_the_body_almost_only_in_bounce():
    M, C, K = bb.matrices(bb.BAJA)
    for shapes in (bb.modal_analysis(M, K).shapes, bb.damped_modes(M, C, K).shapes):
        energy = np.diag(M) * np.abs(shapes[:, 0]) ** 2  # the seat mode's kinetic energy
        assert energy[2] < 0.05 * energy[1] and energy[3] < 0.05 * energy[1]  # pitch, roll


def test_07_the_worst_tire_is_the_front_left_and_its_gaussian_tail():
    from bajanb.explorer import car
    from bajanb.fullcar import static_wheel_loads

    static = static_wheel_loads(bb.BAJA)
    sigma = [
        bb.spectral_response("D", 7.5, params=car(damping_scale=s)).tire_load_rms for s in (1, 0.5)
    ]
    pulls = [bb.lift_off_probability("D", 7.5, params=car(damping_scale=s)) for s in (1, 0.5)]
    worst = int(np.argmax(pulls[0]))
    assert worst == 1 == int(np.argmax(pulls[1]))  # "the front-left here", at both settings
    assert int(np.argmax(sigma[0])) != worst  # the largest r.m.s. is a rear tire's, not the worst
    assert static[0:2].max() < static[2:4].min()  # "the lighter front axle"
    assert abs(static[worst] - 629) < 0.5  # "its static load, 629 N"
    assert abs(sigma[0][worst] - 243) < 0.5 and abs(sigma[1][worst] - 199) < 0.5
    assert abs(100 * (1 - sigma[1][worst] / sigma[0][worst]) - 18) < 0.5  # "falls 18 %"
    ratio = [static[worst] / s[worst] for s in sigma]
    assert np.allclose(ratio, [2.59, 3.16], atol=0.005)  # "2.59 r.m.s. ... 3.16 away"
    assert abs(100 * (1 - pulls[1][worst] / pulls[0][worst]) - 84) < 0.5  # "by 84 %"
    assert np.allclose(
        100 * np.array([pulls[0][worst], pulls[1][worst]]), [0.485, 0.078], atol=5e-4
    )


def test_07_one_wheel_zeta_and_the_overdamped_wheel_modes():
    from bajanb.explorer import car

    def one_wheel(p, axle):  # c / (2 sqrt(k m)), spring and tire together, body fixed
        c = getattr(p, f"{axle}_suspension_damping") + getattr(p, f"{axle}_tire_damping")
        k = getattr(p, f"{axle}_suspension_stiffness") + getattr(p, f"{axle}_tire_stiffness")
        return c / (2 * np.sqrt(k * getattr(p, f"{axle}_wheel_mass")))

    table2, half = car(), car(damping_scale=0.5)
    zeta = [one_wheel(p, axle) for p in (table2, half) for axle in ("front", "rear")]
    assert np.allclose(zeta, [1.16, 1.03, 0.63, 0.56], atol=0.005)
    assert 1 < zeta[1] < 1.05  # "the rear only just past critical"
    modes = [bb.damped_modes(*bb.matrices(p)) for p in (table2, half)]
    assert modes[0].overdamped[4:].all() and not modes[1].overdamped[4:].any()
    assert np.all(np.isreal(modes[0].eigenvalues[np.abs(modes[0].eigenvalues.imag) < 1e-9]))
    assert abs(modes[1].damping_ratios[4:].min() - 0.60) < 0.005  # "halved, smallest zeta 0.60"


def test_07_psd_dips_are_the_wheelbase_zeros():
    tau = bb.BAJA.wheelbase / 7.5
    assert abs(tau - 0.187) < 0.0005  # "tau = l/v = 0.187 s"
    zeros = [(2 * k + 1) / (2 * tau) for k in range(4)]
    assert np.allclose(zeros, [2.7, 8.0, 13.4, 18.7], atol=0.05)
    # the identity: |1 + exp(-i w tau)|^2 / 4 = cos^2(pi f tau)
    f = np.linspace(0.0, 20.0, 201)
    lhs = np.abs(1 + np.exp(-2j * np.pi * f * tau)) ** 2 / 4
    assert np.allclose(lhs, np.cos(np.pi * f * tau) ** 2, atol=1e-12)
    # "dips near 2.7, 8, 13.4 and 18.7 Hz ... at the same frequencies in both curves"
    for scale in (1.0, 0.5):
        r = bb.spectral_response("D", 7.5, params=bb.explorer.car(damping_scale=scale))
        psd = r.acceleration_psd[:, 0]
        for lo, hi, near in (
            (2.2, 3.2, 2.7),
            (7.0, 9.5, 8.0),
            (12.5, 14.5, 13.4),
            (17.5, 19.5, 18.7),
        ):
            band = (r.f > lo) & (r.f < hi)
            assert abs(r.f[band][np.argmin(psd[band])] - near) < 0.3


def test_07_rear_hop_pair_splits_by_under_0_01_hz():
    from bajanb.explorer import mode_names

    frequencies, names = mode_names()
    assert 0.06 < frequencies[5] - frequencies[4] < 0.08  # front pair, 11.928 and 11.995
    assert 0.0005 < frequencies[7] - frequencies[6] < 0.01  # rear pair, 14.210 and 14.212


# (end of notebook 07)

# --- notebook 08 ---

# Ride comfort per ISO 2631-1, for the notebook's defaults: class H at 10 m/s (36 km/h), seed 0,
# 120 s records (the table of classes A-D: separate runs here, scaled from class H in the notebook),
# five 119-s stretches of one 600-s record for the ISO 6.3.3 ratios, dt = 1 ms.


@cache
def _seat_08(road_class, seed=0, speed=10.0):
    run = bb.simulate(road_class, speed=speed, duration=120.0, dt=1e-3, seed=seed)
    a_w = bb.weight(run.a[:, 0], 1000.0, "Wk")[run.t >= 5.0]
    return a_w


def test_08_the_paper_road_is_extremely_uncomfortable_with_a_low_crest_factor():
    a_w = _seat_08("H")
    assert bb.lift_off_probability("H", 10.0).min() > 0.40  # the linear tires pull > 40 %
    assert 9 < bb.rms(a_w) / 2.0 < 12  # about ten times Annex C's 2 m/s^2
    assert 3.0 < bb.crest_factor(a_w) < 4.0 < 9  # 6.2.1: the basic method's crest factor
    assert "extremely uncomfortable" in bb.comfort_reaction(bb.rms(a_w))


def test_08_mtvv_asks_for_more_but_the_dose_ratio_is_gaussian():
    """ "1.31 to 1.33 on five 2-minute stretches of one 10-minute record, close to the Gaussian
    1.32 ... the worst second is 1.93 to 2.14 times a_w on those stretches"; and the same
    holds on 120-s records of seeds 0 to 3 (the notebook's earlier reading)."""
    run = bb.simulate("H", speed=10.0, duration=600.0, dt=1e-3, seed=0)
    a_w_long = bb.weight(run.a[:, 0], 1000.0, "Wk")[run.t >= 5.0]
    records = np.array_split(a_w_long, 5) + [_seat_08("H", seed) for seed in range(4)]
    for a_w in records:
        a = bb.rms(a_w)
        mtvv_ratio = bb.mtvv(a_w, 1000.0) / a
        vdv_ratio = bb.vdv(a_w, 1000.0) / (a * (a_w.size / 1000.0) ** 0.25)
        assert 1.75 < mtvv_ratio < 2.15  # above 6.3.3's 1.5
        assert vdv_ratio < 1.75 and abs(vdv_ratio - 3**0.25) < 0.05


def test_08_milder_classes_scale_the_class_h_record_exactly():
    """Section 2's table of classes A-D is the class-H record scaled by 2^-(7..4): the same
    random phases at one seed, a linear model."""
    a_w_h = _seat_08("H")
    for k, road in enumerate("ABCD"):
        assert np.allclose(_seat_08(road), a_w_h * 2.0 ** (k - 7), rtol=1e-9, atol=1e-12), road


def test_08_annex_c_reactions_at_36_kmh():
    column = {road: bb.acceleration_rms(road, 10.0, curve="Wk")[0] for road in bb.CLASSES}
    assert bb.comfort_reaction(column["A"]) == ("not uncomfortable",)
    assert bb.comfort_reaction(column["B"]) == ("a little uncomfortable",)
    assert bb.comfort_reaction(column["C"])[0] == "fairly uncomfortable"
    assert all(column[road] >= 2.0 for road in "EFGH")  # extremely uncomfortable


def test_08_speed_raises_a_w_faster_than_sqrt_v_through_the_wheelbase():
    def no_wheelbase(speed):
        f = np.geomspace(0.011 * speed, 2.83 * speed, 2000)
        H = bb.road_transmissibility(f)[:, 0, :]
        inputs = bb.spectral.wheel_input_spectrum(f, speed, "C", 0.0)
        psd = np.real(np.einsum("fi,fij,fj->f", H, inputs, H.conj())) * (2 * np.pi * f) ** 4
        return np.sqrt(np.trapezoid(psd * np.abs(bb.weighting_response(f)) ** 2, f))

    def exponent(values, speeds):
        return np.polyfit(np.log(speeds), np.log(values), 1)[0]

    kmh = np.arange(10, 81, 5)
    v_map, v_06 = kmh / 3.6, np.linspace(5.0, 20.0, 7)
    class_c = bb.comfort_map(["C"], v_map)[0]
    per_root = class_c / np.sqrt(v_map)
    assert abs(exponent(class_c, v_map) - 0.68) < 0.01
    weighted = [bb.acceleration_rms("C", v, curve="Wk")[0] for v in v_06]
    assert abs(exponent(weighted, v_06) - 0.81) < 0.01
    for vs in (v_map, v_06):
        assert abs(exponent([no_wheelbase(v) for v in vs], vs) - 0.60) < 0.01
    assert abs(exponent([bb.acceleration_rms("C", v)[0] for v in v_06], v_06) - 0.99) < 0.01
    assert 0.19 < per_root.min() and per_root.max() < 0.34 and kmh[np.argmin(per_root)] in (25, 30)
    flat = np.array([no_wheelbase(v) for v in v_map]) / np.sqrt(v_map)
    assert np.all(np.diff(flat) > 0)  # without the wheelbase a_w / sqrt(v) only rises
    # "falls from 10 to 30 km/h and rises after"
    low = np.argmin(per_root)
    assert np.all(np.diff(per_root[: low + 1]) < 0) and np.all(np.diff(per_root[low:]) > 0)
    # the dip: unweighted lowest at 20 km/h, next to the notch on the seat mode at 17.6 km/h;
    # Wk halves the seat mode (0.50), keeps three quarters or more of 3 to 5 Hz; the notch at
    # 25-30 km/h is at 2.5-3 Hz
    unweighted = np.array([bb.acceleration_rms("C", v)[0] for v in v_map]) / np.sqrt(v_map)
    seat_mode = bb.modal_analysis(*bb.matrices(bb.BAJA)[::2]).frequencies[0]
    assert kmh[np.argmin(unweighted)] == 20
    assert round(3.6 * 2 * bb.BAJA.wheelbase * seat_mode, 1) == 17.6
    assert round(float(np.abs(bb.weighting_response([seat_mode]))[0]), 2) == 0.50
    assert np.all(np.abs(bb.weighting_response(np.linspace(3.0, 5.0, 21))) > 0.75)
    notch = np.array([25, 30]) / 3.6 / (2 * bb.BAJA.wheelbase)
    assert 2.4 < notch[0] and notch[1] < 3.0, notch


def test_08_annex_b_verdicts_for_a_daily_4_hour_stint():
    from bajanb.comfort import HEALTH_ZONE_RMS_8H, HEALTH_ZONE_VDV, equivalent_rms, exposure_vdv

    race = 4 * 3600.0
    expected = {"A": "below", "B": "below", "C": "within", "D": "above", "H": "above"}
    for road, verdict in expected.items():
        a_w = _seat_08(road)
        vdv_race = exposure_vdv(bb.vdv(a_w, 1000.0), a_w.size / 1000.0, race)
        a_fd = bb.acceleration_rms(road, 10.0, curve="Wk")[0]
        for a, vdv_value in ((bb.rms(a_w), vdv_race), (a_fd, (3 * race) ** 0.25 * a_fd)):
            assert bb.health_guidance(a_w=a, duration=race) == f"{verdict} the caution zone"
            assert bb.health_guidance(vdv_value=vdv_value) == f"{verdict} the caution zone"
    a_c = bb.acceleration_rms("C", 10.0, curve="Wk")[0]
    margin = equivalent_rms(a_c, race) / HEALTH_ZONE_RMS_8H[0] - 1
    assert round(100 * margin) == 7 and round(equivalent_rms(a_c, race), 2) == 0.48
    assert round(equivalent_rms(bb.rms(_seat_08("C")), race), 2) == 0.47
    assert 0.10 < (3 * race) ** 0.25 * a_c / HEALTH_ZONE_VDV[0] - 1 < 0.20  # 15 % above
    vdv_zone = [bound / (3 * race) ** 0.25 for bound in HEALTH_ZONE_VDV]
    rms_zone = [bound * np.sqrt(2) for bound in HEALTH_ZONE_RMS_8H]
    assert [round(x, 2) for x in (*vdv_zone, *rms_zone)] == [0.59, 1.18, 0.64, 1.27]
    gaps = [sorted((vdv_zone[k], rms_zone[k])) for k in (0, 1)]
    column = [bb.acceleration_rms(road, 10.0, curve="Wk")[0] for road in "ABCDH"]
    assert not any(low <= a <= high for a in column for low, high in gaps)


def test_08_weighted_minimum_where_the_seat_band_and_the_body_band_cross():
    per_speed = {}
    for kmh in (20, 25, 30, 36):
        r = bb.spectral_response("C", kmh / 3.6)
        weighted = r.acceleration_psd[:, 0] * np.abs(bb.weighting_response(r.f)) ** 2
        per_speed[kmh] = [
            np.trapezoid(weighted[(r.f >= lo) & (r.f < hi)], r.f[(r.f >= lo) & (r.f < hi)])
            / (kmh / 3.6)
            for lo, hi in ((0.0, 2.5), (2.5, 5.0))
        ]
    seat_band = [per_speed[k][0] for k in per_speed]
    body_band = [per_speed[k][1] for k in per_speed]
    assert np.all(np.diff(seat_band) > 0) and np.all(np.diff(body_band) < 0)  # the trade
    assert seat_band[0] < body_band[0] and seat_band[2] > body_band[2]  # they cross by 30 km/h
    total = np.add(seat_band, body_band)
    assert np.argmin(total) in (1, 2)  # "the sum is lowest where the two cross": 25-30 km/h


def test_08_the_head_feels_more_fore_aft_than_the_seat_vertical():
    from bajanb.modal import damped_modes

    pitching = bb.spectral_response("C", 10.0, curve="Wd")
    vertical = bb.acceleration_rms("C", 10.0, curve="Wk")[0]
    assert 0.8 * pitching.weighted_acceleration_rms[2] > vertical
    modes = damped_modes(*bb.matrices(bb.BAJA))
    undamped = bb.modal_analysis(*bb.matrices(bb.BAJA)[::2])
    pitch = np.argmax(np.abs(modes.shapes[2, :4]))
    f_pitch, f_abs = modes.damped_frequencies[pitch], modes.natural_frequencies[pitch]
    f_undamped = undamped.frequencies[np.argmax(np.abs(undamped.shapes[2, :4]))]
    assert abs(f_undamped - 3.30) < 0.01 and f_abs > 1.4 * f_undamped
    assert np.isclose(f_pitch, f_abs * np.sqrt(1 - modes.damping_ratios[pitch] ** 2))
    wd, wk = (np.abs(bb.weighting_response([f_pitch], curve))[0] for curve in ("Wd", "Wk"))
    unweighted = 0.8 * pitching.acceleration_rms[2] / pitching.acceleration_rms[0]
    assert f_pitch > 2.0 and wd < 0.5 < 1.0 < wk and unweighted > 2.0
    assert round(f_pitch, 2) == 4.74  # "the damped pitch resonance (4.74 Hz; notebook 06)"
    # the why, in markdown after the solution: the head point's PSD peaks at about 4.4 Hz, where
    # |Wd| is below 0.5 and |Wk| near 1; and the lever (more than twice, unweighted) wins
    f_peak = pitching.f[np.argmax(pitching.acceleration_psd[:, 2])]
    wd, wk = (np.abs(bb.weighting_response([f_peak], curve))[0] for curve in ("Wd", "Wk"))
    assert round(f_peak, 1) == 4.4 and wd < 0.5 and abs(wk - 1) < 0.05, (f_peak, wd, wk)
    weighted_ratio = 0.8 * pitching.weighted_acceleration_rms[2] / vertical
    assert 1.0 < weighted_ratio < unweighted
    # heavy dampers lift the body modes towards those of wheels locked to the body
    import dataclasses

    locked = dataclasses.replace(
        bb.BAJA, front_suspension_stiffness=1e9, rear_suspension_stiffness=1e9
    )
    locked_f = bb.modal_analysis(*bb.matrices(locked)[::2]).frequencies[:4]
    assert np.all(modes.natural_frequencies[:4] > undamped.frequencies[:4])
    assert np.all(modes.natural_frequencies[:4] < locked_f)


# (end of notebook 08)

# --- notebook 09 ---


def _notebook_09_optimum():
    from bajanb import BAJA, optimise_setup

    return optimise_setup(
        BAJA, "D", [10.0], limits={"tire_load": 1 / 3}, pareto_points=2, confirm=False, points=200
    )


def test_09_the_old_optimum_bottoms_out_below_the_jump_and_table_2_above_it():
    from bajanb import BAJA
    from bajanb.design import scale_suspension
    from bajanb.droptest import bottom_out_height

    old = scale_suspension(BAJA, 0.376, 0.376, 0.396, 0.396)
    assert (
        bottom_out_height(0.10, old, dt=2e-3) < 0.3 < 0.6 < bottom_out_height(0.10, BAJA, dt=2e-3)
    )


def test_09_the_coilover_optimum_reads_as_the_prose_says():
    import numpy as np

    setup = _notebook_09_optimum()
    scales = setup.scales
    # the rear springs at the range's lower end, the front stiffer, every damper lighter
    assert abs(scales["rear_stiffness"] - 0.25) < 1e-6 < scales["front_stiffness"] - 0.5
    assert scales["front_damping"] < 1 and scales["rear_damping"] < 1
    # the seat's a_w falls by more than half; no coil-over limit binds; the jump is taken
    assert setup.seat_aw < 0.5 * setup.baseline["seat_aw"]
    assert setup.binding == () and setup.tire_load_ratio <= 1 / 3 + 1e-6
    assert setup.bump_travel.min() > 0.2 and setup.bottom_out_height >= 0.6 - 0.01
    # at rest the rear springs are compressed more than twice the droop the ride height leaves
    from bajanb.design import spring_check

    sheet = spring_check(setup.params, setup.preload)
    assert np.all(sheet.free_sag[2:] > 2 * sheet.sag[2:])
    assert np.allclose(setup.ride_frequency, [2.2, 2.2, 1.35, 1.35], atol=0.05)
    # limitations: the front ride height about 15 % of its travel above full droop, the
    # rear springs within 20 mm of coil bind; rear preloads 450 to 480 N
    from bajanb.setup_optimisation import DEFAULT_LIMITS

    assert 0.13 < sheet.sag[:2].max() / DEFAULT_LIMITS["travel"][0] < 0.17
    bind = sheet.free_sag[2:] + setup.bump_travel[2:]
    assert np.all(bind < DEFAULT_LIMITS["coil_bind"][1]) and np.all(bind > 0.38)
    assert np.all((setup.preload[2:] > 440) & (setup.preload[2:] < 490))
    # the damped modes: body and seat zeta 0.2 to 0.4, wheels near 0.5
    from bajanb import matrices
    from bajanb.modal import damped_modes

    modes = damped_modes(*matrices(setup.params))
    assert np.all((modes.damping_ratios[:4] > 0.15) & (modes.damping_ratios[:4] < 0.45))
    assert np.all(abs(modes.damping_ratios[4:] - 0.5) < 0.1)


def test_09_the_front_sag_sits_mid_way_and_the_rougher_roads_pass_the_tire_limit():
    import numpy as np

    import bajanb as bb
    from bajanb.design import ride_metrics, spring_check

    setup = _notebook_09_optimum()
    sheet = spring_check(setup.params, setup.preload)
    sigma3 = 3 * bb.spectral_response("D", 10.0, setup.params).suspension_travel_rms
    middle = (sigma3[:2] + sheet.free_sag[:2]) / 2  # "mid-way between 3 sigma and the free sag"
    assert (
        np.allclose(sheet.sag[:2], middle, atol=0.002) and abs(sheet.sag[:2].max() - 0.039) < 0.001
    )
    assert np.allclose(1000 * sigma3[:2], 24, atol=1) and np.allclose(
        sheet.free_sag[:2], 0.053, atol=0.0015
    )
    assert abs(0.6 * sheet.free_sag[2] - 0.082) < 0.001  # "82 mm at the spring at MR 0.6"
    for rougher in "EF":  # "it still beats Table 2, but its tire-load ratio passes 1/3"
        on, table_2 = ride_metrics(rougher, 10.0, setup.params), ride_metrics(rougher, 10.0)
        assert on.seat_weighted_rms < table_2.seat_weighted_rms and on.tire_load_ratio > 1 / 3


def test_09_the_best_damping_follows_the_spring_not_the_damping_ratio():
    import numpy as np

    from bajanb import BAJA
    from bajanb.design import sweep

    springs, dampers = np.array([0.25, 0.5, 1.0]), np.geomspace(1 / 16, 16, 25)
    best = dampers[np.argmin(sweep("D", 10.0, springs, dampers)["seat_weighted_rms"], axis=1)]
    step = dampers[1] / dampers[0]
    assert np.allclose(best / springs, best[-1], rtol=step - 1 + 1e-9)  # c about like k
    assert not np.allclose(best / np.sqrt(springs), best[-1], rtol=step - 1)  # not like sqrt(k)
    assert 9 < BAJA.front_suspension_stiffness / BAJA.front_suspension_damping < 10  # 9.5 rad/s


def test_09_table_2s_tires_lift_about_1_5_percent_of_the_time():
    from scipy.stats import norm

    from bajanb import BAJA
    from bajanb.design import ride_metrics

    ratio = ride_metrics("D", 10.0, BAJA).tire_load_ratio
    assert 0.012 < norm.sf(1 / ratio) < 0.018


def test_09_on_the_grid_droop_bounds_stiff_springs_and_the_landing_binds_nowhere():
    import numpy as np

    from bajanb import BAJA
    from bajanb.design import coilover_margins, scale_suspension, spring_check, sweep
    from bajanb.droptest import drop_test
    from bajanb.setup_optimisation import DEFAULT_LIMITS

    scales = np.array([0.25, 1.0, 4.0])
    grid = sweep("D", 10.0, scales, scales)
    travel = np.repeat(DEFAULT_LIMITS["travel"], 2)
    bind = np.repeat(DEFAULT_LIMITS["coil_bind"], 2)
    droop = np.empty((3, 3))
    for i, k in enumerate(scales):
        for j, c in enumerate(scales):
            car = scale_suspension(BAJA, k, k, c, c)
            peak = np.maximum(drop_test(car, 0.6, 0.75, 2e-3).compression.max(axis=0), 0.0)
            sigma3 = np.full(4, 3 * grid["suspension_travel_rms"][i, j])
            margins = coilover_margins(spring_check(car).free_sag, sigma3, peak, travel, bind)[0]
            assert margins["drop_height"].min() >= 0, (k, c)
            droop[i, j] = margins["droop"].min()
    assert droop[2, 0] < 0 < droop[0, 0], "stiff springs top out, soft ones do not"


def test_09_the_landing_limit_is_notebook_11s_big_jump_as_a_drop():
    from bajanb.course import BAJA_ENDURANCE_LAP
    from bajanb.fullcar import GRAVITY
    from bajanb.setup_optimisation import DEFAULT_LIMITS

    names = [section.name for section in BAJA_ENDURANCE_LAP.sections]
    speed = BAJA_ENDURANCE_LAP.sections[names.index("gravel sweepers")].speed  # m/s, 45 km/h
    as_drop = {
        h: h + (speed * h / ramp) ** 2 / (2 * GRAVITY) for h, ramp in ((0.4, 2.5), (0.15, 4.0))
    }
    assert abs(as_drop[0.4] - DEFAULT_LIMITS["drop_height"]) < 0.01  # the 0.4 m jump: 0.60 m
    assert as_drop[0.15] < 0.2  # the lap's own jump: 0.16 m, not the limit


def test_09_newmark_confirms_the_seat_aw_within_a_few_percent():
    from bajanb import BAJA
    from bajanb.design import ride_metrics
    from bajanb.setup_optimisation import seat_aw_time_domain

    model = ride_metrics("D", 10.0, BAJA).seat_weighted_rms
    newmark = seat_aw_time_domain(BAJA, "D", 10.0, duration=300.0, dt=2e-3, seed=7)
    assert abs(newmark / model - 1) < 0.03


# (end of notebook 09)

# --- notebook 10 ---

WHEELHOP_SPEED, WHEELHOP_DURATION = 10.0, 20.0  # m/s, s: notebook 10's defaults


def _wheelhop_run(road_class, contact, seed=0, **options):
    import bajanb as bb

    return bb.simulate(
        road_class,
        speed=WHEELHOP_SPEED,
        duration=WHEELHOP_DURATION,
        dt=1e-3,
        seed=seed,
        tire_contact=contact,
        **options,
    )


def _seat_aw(result):
    import bajanb as bb

    return bb.rms(bb.weight(result.a[:, 0], 1000.0, "Wk")[result.t >= 2.0])


@pytest.fixture(scope="module")
def wheelhop_runs():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return {
            (road, contact): _wheelhop_run(road, contact)
            for road in ("H", "D")
            for contact in ("linear", "unilateral")
        }


def test_10_class_h_leaves_the_small_angle_range_and_class_d_does_not(wheelhop_runs):
    validity = {key: run.validity for key, run in wheelhop_runs.items()}
    assert not validity["H", "linear"].small_angles and not validity["H", "unilateral"].small_angles
    assert validity["D", "linear"].small_angles and validity["D", "unilateral"].small_angles
    assert validity["H", "linear"].max_pitch > 0.75  # "a pitch of 0.8 rad or more"


def test_10_class_h_a_third_less_seat_aw_and_a_fifth_more_travel(wheelhop_runs):
    import numpy as np

    lin, non = wheelhop_runs["H", "linear"], wheelhop_runs["H", "unilateral"]
    assert 0.30 < 1 - _seat_aw(non) / _seat_aw(lin) < 0.36
    travel = [np.abs(r.suspension_travel[r.t >= 2.0]).max() for r in (lin, non)]
    assert 1.15 < travel[1] / travel[0] < 1.25
    assert non.suspension_travel[non.t >= 2.0].min() == -travel[1]  # a compression: landings
    steady = non.t >= 2.0
    assert np.all(np.mean(non.tire_force[steady] == 0, axis=0) > 0.5)  # most of the time in the air


def test_10_class_d_lift_off_is_rare_and_short_and_aw_the_same(wheelhop_runs):
    import numpy as np

    non = wheelhop_runs["D", "unilateral"]
    air = non.tire_force[non.t >= 2.0] == 0
    edges = np.diff(
        np.vstack([np.zeros((1, 4), bool), air, np.zeros((1, 4), bool)]).astype(int), axis=0
    )
    assert edges.any()  # it does lift off
    assert np.all(np.mean(air, axis=0) < 0.03)  # "rare"
    assert abs(_seat_aw(non) / _seat_aw(wheelhop_runs["D", "linear"]) - 1) < 0.01


def test_10_bump_stops_are_passed_and_the_spike_is_the_free_length(wheelhop_runs):
    import numpy as np

    from bajanb.design import static_sag
    from bajanb.fullcar import BAJA
    from bajanb.wheelhop import BumpStops

    stops = BumpStops(compression=0.10, extension=0.10, stiffness=2.0e5)
    stopped = _wheelhop_run("H", "unilateral", bump_stops=stops)
    free = wheelhop_runs["H", "unilateral"]
    travel_free, travel_stopped = (np.abs(r.suspension_travel).max() for r in (free, stopped))
    assert stops.compression + 0.03 < travel_stopped < travel_free  # "by several centimetres"
    assert 13 < stops.stiffness / BAJA.front_suspension_stiffness < 15  # "fourteen times"
    fl = stopped.suspension_travel[:, 1]
    assert fl.max() < stops.extension  # the tail that ends is the compression one
    sag = static_sag()[1]
    for run in (free, stopped):
        counts, edges = np.histogram(
            run.suspension_travel[run.t >= 2.0, 1], bins=np.arange(-0.2, 0.2, 0.001)
        )
        assert abs(edges[np.argmax(counts)] + 0.0005 - sag) < 0.002
    assert abs(sag - 0.037) < 0.001
    zeta = BAJA.front_suspension_damping / (
        2 * np.sqrt(BAJA.front_suspension_stiffness * BAJA.front_wheel_mass)
    )
    assert 1.8 < zeta < 2.2


def test_10_a_sensitive_run_parts_but_keeps_its_statistics(wheelhop_runs):
    import dataclasses

    import numpy as np

    from bajanb.fullcar import BAJA

    base = wheelhop_runs["H", "unilateral"]
    nudged = _wheelhop_run(
        "H", "unilateral", params=dataclasses.replace(BAJA, seat_mass=BAJA.seat_mass * (1 + 1e-12))
    )
    gap = np.maximum.accumulate(np.abs(nudged.u - base.u).max(axis=1) / np.abs(base.u).max())
    late = (base.t >= 1.0) & (gap > 0)
    rate = np.polyfit(base.t[late], np.log(gap[late]), 1)[0]
    assert 1.0 < 1 / rate < 1.2  # e-fold "about every 1.1 s"
    assert gap[base.t.searchsorted(1.0)] < 1e-10 and gap[-1] > 1e-4  # "eight orders of magnitude"
    steady = nudged.t >= 2.0
    air = np.mean(nudged.tire_force[steady] == 0) / np.mean(base.tire_force[base.t >= 2] == 0)
    assert abs(air - 1) < 3e-4 and abs(_seat_aw(nudged) / _seat_aw(base) - 1) < 3e-4  # "0.02 %"


def _linear_against_unilateral(road_class, seed):
    import numpy as np

    import bajanb as bb

    pair = [_wheelhop_run(road_class, contact, seed) for contact in ("linear", "unilateral")]
    steady = pair[0].t >= 2.0
    aw = [_seat_aw(r) for r in pair]
    wheel = [np.sqrt(np.mean(r.a[steady, 4:6] ** 2, axis=0)) for r in pair]
    load = [
        np.sqrt(np.mean((r.tire_force[steady, :2] - bb.static_wheel_loads()[:2]) ** 2, axis=0))
        for r in pair
    ]
    front = [*(wheel[1] / wheel[0] - 1), *(load[1] / load[0] - 1)]
    validity = pair[1].validity
    return (
        aw[1] / aw[0] - 1,
        np.mean(pair[1].tire_force[steady] == 0),
        *front,
        validity.fraction_beyond,
        max(validity.max_pitch, validity.max_roll),
    )


@pytest.mark.slow
def test_10_when_the_linear_results_hold_over_three_roads():
    import warnings

    import numpy as np

    import bajanb as bb

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        rows = {
            road: np.array([_linear_against_unilateral(road, seed) for seed in range(3)])
            for road in "DEFGH"
        }
    gaussian = {road: bb.lift_off_probability(road, WHEELHOP_SPEED).max() for road in bb.CLASSES}
    spread = {road: np.abs(rows[road][:, 0]).max() for road in rows}
    assert all(gaussian[road] < 1e-5 for road in "ABC")  # "below 0.001 %"
    assert 0.014 < gaussian["D"] < 0.016 and spread["D"] < 0.01  # "about 1.5 %", "under 1 %"
    assert 0.13 < gaussian["E"] < 0.15 and spread["E"] < 0.05  # "about 14 %", "within 5 %"
    assert 0.285 < gaussian["F"] < 0.30  # "29 % and more"
    # the table's record (seed 0): "fly 45 % of the time or more", "a_w moves by more than 5 %"
    assert all(rows[r][0, 1] > 0.45 and abs(rows[r][0, 0]) > 0.05 for r in "FGH")
    assert all(np.all(rows[r][:, 6] > 0.2) for r in "GH")  # past 0.2 rad
    assert 0.2 < rows["F"][0, -1] < 0.3  # "0.25 rad on F": the largest angle of F's record
    assert all(spread[r] < 0.05 for r in rows if gaussian[r] < 0.2)  # the rule of thumb
    assert all(spread[r] > 0.05 for r in rows if gaussian[r] > 0.2)


@pytest.mark.slow
def test_10_over_four_roads_e_holds_and_f_fails_on_one():
    import warnings

    import numpy as np

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        change = {
            road: np.array([_linear_against_unilateral(road, seed)[0] for seed in range(4)])
            for road in "EF"
        }
    assert np.all((-0.035 < change["E"]) & (change["E"] < -0.015))  # "-2 to -3 %" on all four
    assert np.allclose(100 * change["F"], [18.2, 1.9, -4.5, -0.6], atol=0.1)  # F, seeds 0 to 3
    assert np.sum(np.abs(change["F"]) < 0.05) == 3  # "the other three stay within 5 %"


def test_10_the_fast_and_textbook_paths_differ_by_a_few_1e_12():
    import numpy as np

    import bajanb as bb

    short = [
        bb.simulate("H", 10.0, 0.5, 1e-3, seed=0, tire_contact="unilateral", method=m)
        for m in ("fast", "textbook")
    ]
    gap = np.abs(short[0].u - short[1].u).max() / np.abs(short[1].u).max()
    assert gap < 1e-11  # "a few 1e-12 of the largest displacement"


def test_10_the_linear_tire_pulls_where_the_unilateral_wheel_flies(wheelhop_runs):
    import numpy as np

    lin, non = wheelhop_runs["H", "linear"], wheelhop_runs["H", "unilateral"]
    window = (lin.t > 6) & (lin.t < 9)
    assert -13.5e3 < lin.tire_force[window, 1].min() < -12.5e3  # "down to about -13 kN"
    off = np.diff(np.concatenate([[0], non.tire_force[window, 1] == 0, [0]]).astype(int))
    flights = (np.flatnonzero(off == -1) - np.flatnonzero(off == 1)) * 1e-3
    assert flights.sum() / 3.0 > 0.5 and 0.55 < flights.max() < 0.65  # "most", "up to 0.6 s"


def test_10_the_dropped_wheel_peak_force_by_energy_is_newmarks():
    import numpy as np

    from bajanb.exercises import ANSWERS
    from bajanb.fullcar import GRAVITY
    from bajanb.wheelhop import newmark_contact

    m, k, h = 10.0, 4.0e4, 0.20
    ground = np.zeros((4000, 1))
    force = newmark_contact(
        np.eye(1) * m,
        np.zeros((1, 1)),
        np.zeros((1, 1)),
        1e-4,
        tire_dof=[0],
        tire_stiffness=[k],
        tire_damping=[0.0],
        static_load=[m * GRAVITY],
        z=ground,
        z_rate=ground,
        u0=[m * GRAVITY / k + h],
    )[3]
    assert abs(force.max() / ANSWERS["10.1"].compute() - 1) < 1e-3


def test_10_more_tire_damping_raises_the_gaussian_share():
    import dataclasses

    import bajanb as bb

    damped = dataclasses.replace(bb.BAJA, front_tire_damping=1500.0, rear_tire_damping=1500.0)
    gauss = [bb.lift_off_probability("E", 10.0, params=c).mean() for c in (bb.BAJA, damped)]
    assert gauss[1] > gauss[0]


# (end of notebook 10)

# --- notebook 11 ---


def _lap_with_the_big_jump():
    """The lap with notebook 11's 0.4 m jump on the gravel sweepers; the time at its lip, s."""
    import bajanb as bb
    from bajanb.course import BAJA_ENDURANCE_LAP, Course

    lap = BAJA_ENDURANCE_LAP
    sweepers = [s.name for s in lap.sections].index("gravel sweepers")
    big = Course(
        tuple(
            dataclasses.replace(s, obstacles=(bb.Jump(0.4, 2.5, position=120.0),))
            if i == sweepers
            else s
            for i, s in enumerate(lap.sections)
        )
    )
    t_ramp = sum(s.length / s.speed for s in lap.sections[:sweepers])
    t_ramp += 120.0 / lap.sections[sweepers].speed
    return big, t_ramp


def _log_course(kmh, dampers=None, enveloping="auto", road_class="A"):
    import bajanb as bb
    from bajanb.course import Course, Section
    from bajanb.simulation import simulate_course

    section = Section("log", road_class, 40.0, kmh / 3.6, obstacles=(bb.LogObstacle(0.15, 20.0),))
    return simulate_course(
        Course((section,), transition=0.0),
        4.0,
        start=20.0 / (kmh / 3.6) - 1,
        bump_stops=bb.BumpStops(),
        dampers=dampers,
        enveloping=enveloping,
    )


def _log_ride(result):
    import numpy as np

    import bajanb as bb
    from bajanb.comfort import vdv, weight

    seat = result.a[:, 0]
    rows = bb.fullcar.suspension_rows(bb.BAJA)
    return {
        "seat": np.abs(seat).max() / bb.GRAVITY,
        "body": np.abs(result.a[:, 1]).max() / bb.GRAVITY,
        "vdv": vdv(weight(seat, 1000.0), 1000.0),
        "compression": (-result.suspension_travel).max(),
        "shaft": np.abs(result.v @ rows.T).max(),
        "tire": result.tire_force.max(),
    }


def _real():
    import bajanb as bb

    d = bb.Damper.asymmetric(
        1520.0, 3040.0, knee=0.2, high_speed_bump=500.0, high_speed_rebound=1500.0
    )
    return (d, d)


@pytest.fixture(scope="module")
def log_rides():
    return {kmh: _log_ride(_log_course(kmh)) for kmh in (10, 30)}


def test_11_the_moving_average_reads_a_15_cm_log_as_about_10_cm():
    import numpy as np

    import bajanb as bb
    from bajanb.obstacles import envelope, enveloping_for

    dx = 0.005
    log = bb.LogObstacle(0.15).profile(np.arange(-100, 300) * dx)
    assert 0.100 < envelope(log, dx).max() < 0.105
    assert enveloping_for(bb.LogObstacle(0.15)) == "rigid_wheel"
    assert enveloping_for(bb.Jump(0.15, 4.0)) == "rigid_wheel"
    assert 0.15 / bb.obstacles.STATIC_DEFLECTION > 9  # "nine times the static deflection"


def test_11_slow_pass_hurts_the_driver_fast_pass_the_tire(log_rides):
    slow, fast = log_rides[10], log_rides[30]
    assert slow["seat"] > 1.2 * fast["seat"] and slow["vdv"] > fast["vdv"]
    assert fast["tire"] > slow["tire"] and fast["body"] > slow["body"]
    assert 1.5 < fast["body"] / slow["body"] < 1.7  # "the body's peak is 1.6 times"
    assert fast["shaft"] > slow["shaft"]


def test_11_the_fast_pass_peaks_7_m_past_the_log_after_the_rear_wheels_land():
    import numpy as np

    run = _log_course(30)
    x = run.t * 30 / 3.6 - 20.0  # front axle past the log, m
    peak = np.argmax(np.abs(run.a[:, 0]))
    assert 6.0 < x[peak] < 8.0  # "about 7 m past the log", beyond the old (-2, 6) m view
    rear_off = (run.tire_force[:, 2:] == 0).all(axis=1)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], rear_off.astype(int), [0]])))
    longest = np.argmax(edges[1::2] - edges[::2])
    assert (edges[1::2] - edges[::2])[longest] > 300  # a long flight, over 0.3 s at 1 ms
    assert edges[1::2][longest] < peak  # the rear wheels landed before the peak


def test_11_the_seat_amplifies_the_slow_pass_the_rear_hit_one_seat_period_later(log_rides):
    """Section 2: the rear wheels hit 0.51 s after the front, about one seat period
    (0.47 s held, 0.57 s as the car's mode), and the seat peaks after that second hit."""
    import math

    import bajanb as bb

    p = bb.BAJA
    lag = p.wheelbase / (10 / 3.6)
    held = 2 * math.pi / math.sqrt(p.seat_stiffness / p.seat_mass)
    mass, _, stiffness = bb.matrices(p)
    mode = 1 / bb.modal_analysis(mass, stiffness).frequencies[0]
    assert round(lag, 2) == 0.51 and held < lag < mode
    slow = log_rides[10]
    assert slow["seat"] > 1.5 * slow["body"]  # 3.9 g against 2.14 g
    run = _log_course(10)
    front_hit = 1.0  # s: the run starts 1 s before the front wheels reach the log
    peak = run.t[np.argmax(np.abs(run.a[:, 0]))] - run.t[0]
    assert front_hit + lag < peak < front_hit + lag + mode  # after the rear wheels' hit


def test_11_the_point_follower_reads_the_log_a_quarter_as_wide():
    """Section 2: 0.15 m against the rigid wheel's 0.58 m, 18 ms at 30 km/h; 1.79 g between."""
    import bajanb as bb
    from bajanb.obstacles import envelope

    dx = 0.005
    s = np.arange(-100, 300) * dx
    log = bb.LogObstacle(0.15).profile(s)
    point = np.ptp(s[log > 1e-4])
    rigid = np.ptp(s[envelope(log, dx, method="rigid_wheel") > 1e-4])
    assert round(point, 2) == 0.15 and round(rigid, 2) == 0.58
    assert round(1000 * point / (30 / 3.6)) == 18
    seats = [_log_ride(_log_course(30, enveloping=m))["seat"] for m in ("moving_average", None)]
    assert seats[0] < seats[1] < _log_ride(_log_course(30))["seat"]  # "lies between them"


def test_11_the_log_outlasts_the_wheel_at_10_kmh_and_matches_it_at_30():
    import math

    import numpy as np

    import bajanb as bb
    from bajanb.obstacles import envelope

    p = bb.BAJA
    springs = p.front_suspension_stiffness + p.front_tire_stiffness
    dampers = p.front_suspension_damping + p.front_tire_damping
    tau = -1 / max(np.roots([p.front_wheel_mass, dampers, springs]).real)
    assert abs(tau - 0.0233) < 0.0005
    dx = 0.005
    s = np.arange(-100, 300) * dx
    width = np.ptp(s[envelope(bb.LogObstacle(0.15).profile(s), dx, method="rigid_wheel") > 1e-4])
    assert 2.7 < (width / (10 / 3.6)) / (3 * tau) < 3.3  # "three times that"
    assert 0.9 < (width / (30 / 3.6)) / (3 * tau) < 1.1  # "about that time"
    assert abs(math.sqrt(p.seat_stiffness / p.seat_mass) / (2 * math.pi) - 2.15) < 0.01


def test_11_the_envelope_matters_as_much_as_the_speed(log_rides):
    average = _log_ride(_log_course(30, enveloping="moving_average"))
    assert 1.1 < average["seat"] < 1.3 and 2.8 < log_rides[30]["seat"] < 3.2  # "1.2 g", "3 g"


def test_11_the_drop_test_energy_split():
    import numpy as np

    import bajanb as bb
    from bajanb.droptest import drop_test

    p, g = bb.BAJA, bb.GRAVITY
    drop = drop_test(height=0.3, duration=4.0, dt=5e-4, bump_stops=bb.BumpStops())
    energy = drop.energy()
    assert energy["dampers"] > 0.5 * energy["potential_lost"]  # "most of a 30 cm drop"
    assert drop.compression.max() < 0.10 and energy["stops"] == 0
    mass, _, stiffness = bb.matrices(p)
    sag = np.linalg.solve(stiffness, -g * np.diag(mass) * np.array([1, 1, 0, 0, 1, 1, 1, 1]))
    sag_energy = sag @ stiffness @ sag / 2
    assert abs(sag_energy - 96) < 1  # "the 96 J its springs and tires store there"
    fall = np.diag(mass)[[0, 1, 4, 5, 6, 7]].sum() * g * 0.3
    # "the potential energy lost, 1109 J, is m g h = 917 J plus twice the sag's 96 J"
    assert abs(energy["potential_lost"] - (fall + 2 * sag_energy)) < 2
    assert energy["kinetic"] < 0.5  # "after 4 s ... no kinetic energy is left"
    assert energy["springs"] < sag_energy < energy["springs"] + energy["tires"]  # "the rest"
    # "read at 1 s it would not be settled: the seat is still swinging"
    early = drop_test(height=0.3, duration=1.0, dt=5e-4, bump_stops=bb.BumpStops())
    assert early.energy()["kinetic"] > 5 and abs(early.energy()["potential_lost"] - 1109) > 50
    # the 0.5 ms step of the notebook: the 0.1 ms drop gives the same balance to 1 J
    fine = drop_test(height=0.3, duration=4.0, dt=1e-4, bump_stops=bb.BumpStops()).energy()
    assert all(abs(fine[k] - energy[k]) < 1 for k in energy)


@pytest.mark.slow
def test_11_bump_stops_hold_the_compression_above_the_bottom_out_height():
    import math

    import numpy as np

    import bajanb as bb
    from bajanb.droptest import bottom_out_height, drop_test

    heights = [0.3, 0.6, 0.9, 1.2]
    runs = {
        label: [
            drop_test(
                height=h, duration=0.5 + math.sqrt(2 * h / bb.GRAVITY), dt=2e-4, bump_stops=stops
            )
            for h in heights
        ]
        for label, stops in (("free", None), ("stops", bb.BumpStops()))
    }
    compression = {k: np.array([r.compression.max() for r in v]) for k, v in runs.items()}
    seat = {k: np.array([np.abs(r.a[:, 0]).max() for r in v]) for k, v in runs.items()}
    h_linear = bottom_out_height(0.10, dt=5e-4)
    assert 0.83 < h_linear < 0.85
    assert abs(bottom_out_height(0.10) - h_linear) < 0.005  # the notebook's 0.5 ms step
    fine = drop_test(height=1.2, duration=0.3 + math.sqrt(2.4 / bb.GRAVITY), dt=1e-4)
    coarse = drop_test(height=1.2, duration=0.5 + math.sqrt(2.4 / bb.GRAVITY), dt=5e-4)
    assert abs(fine.compression.max() - coarse.compression.max()) < 5e-5  # to 0.1 mm
    assert compression["stops"][-1] < 0.11 < compression["free"][-1]  # "within about 1 cm"
    assert seat["stops"][-1] > seat["free"][-1]
    assert np.all(compression["free"][np.array(heights) > h_linear + 0.05] > 0.10)


@pytest.mark.slow
def test_11_the_real_damper_and_its_high_speed_bump(log_rides):
    import bajanb as bb
    from bajanb.droptest import bottom_out_height

    real = _log_ride(_log_course(30, dampers=_real()))
    assert real["vdv"] < log_rides[30]["vdv"] and real["compression"] > log_rides[30]["compression"]
    assert real["shaft"] > 10 * 0.2  # "far past the knee"
    h_linear = bottom_out_height(0.10, dt=5e-4)
    h_real = bottom_out_height(0.10, dampers=_real(), dt=5e-4)
    assert h_real < 0.8 * h_linear  # "a much lower drop"
    assert abs(bottom_out_height(0.10, dampers=_real()) - h_real) < 0.005  # at 0.2 ms too
    bump_only = bb.Damper.asymmetric(
        1520.0, 1520.0, knee=0.2, high_speed_bump=500.0, high_speed_rebound=1520.0
    )
    rebound_only = bb.Damper.asymmetric(
        1520.0, 3040.0, knee=0.2, high_speed_bump=1520.0, high_speed_rebound=1500.0
    )
    bump_only_height = bottom_out_height(0.10, dampers=(bump_only, bump_only), dt=5e-4)
    assert abs(bump_only_height - h_real) < 0.02
    rebound_height = bottom_out_height(0.10, dampers=(rebound_only, rebound_only), dt=5e-4)
    assert abs(rebound_height - h_linear) < 0.02
    split = _log_ride(_log_course(30, dampers=(bump_only, bump_only)))
    assert split["vdv"] < 0.92 * log_rides[30]["vdv"]
    assert split["compression"] > 1.3 * log_rides[30]["compression"]
    speed = 45 / 3.6
    big = 0.4 + (speed * 0.4 / 2.5) ** 2 / (2 * bb.GRAVITY)
    assert abs(big - 0.60) < 0.01 and h_real < big < h_linear  # "between the two"
    lap = 0.15 + (speed * 0.15 / 4.0) ** 2 / (2 * bb.GRAVITY)
    assert abs(lap - 0.16) < 0.005 and lap < h_real  # "far below either bottom-out height"


def test_11_a_shock_at_motion_ratio_mr_acts_as_mr_squared_its_rate_at_the_wheel():
    """Section 5: the wheel sees MR^2 times the shock's rate (and spring rate)."""
    import numpy as np

    import bajanb as bb
    from bajanb.droptest import drop_test

    p, ratio = bb.BAJA, 0.5
    axles = [
        (p.front_suspension_damping, p.front_suspension_stiffness),
        (p.rear_suspension_damping, p.rear_suspension_stiffness),
    ]
    dampers = [bb.Damper.linear(c / ratio**2, motion_ratio=ratio) for c, _ in axles]
    springs = [bb.Spring.linear(k / ratio**2, motion_ratio=ratio) for _, k in axles]
    at_shock = drop_test(height=0.3, duration=0.6, dt=5e-4, dampers=dampers, springs=springs)
    at_wheel = drop_test(height=0.3, duration=0.6, dt=5e-4)
    assert np.abs(at_shock.u - at_wheel.u).max() < 1e-6 * np.abs(at_wheel.u).max()


@pytest.mark.slow
def test_11_with_15_cm_of_bump_travel_the_bottom_out_heights_rise_to_1_7_and_1_1_m():
    """Section 4: 'with 15 cm the linear car would bottom out from about 1.7 m, twice as
    high, and section 5's real damper from about 1.1 m' (the real damper's bisection does
    not converge at the 0.5 ms step from these heights: 0.2 ms)."""
    from bajanb.droptest import bottom_out_height

    linear = bottom_out_height(travel=0.15, dt=5e-4)
    assert 1.65 < linear < 1.75
    assert 1.9 < linear / bottom_out_height(travel=0.10, dt=5e-4) < 2.2
    assert 1.05 < bottom_out_height(travel=0.15, dampers=_real(), dt=2e-4) < 1.15


def _jump_landings(seeds):
    import warnings

    import numpy as np

    import bajanb as bb
    from bajanb.course import BAJA_ENDURANCE_LAP
    from bajanb.simulation import simulate_course

    lap = BAJA_ENDURANCE_LAP
    big, t_ramp = _lap_with_the_big_jump()

    def air(off):
        edges = np.flatnonzero(np.diff(np.concatenate([[0], off.astype(int), [0]])))
        return (edges[1::2] - edges[::2]).max(initial=0) / 1000.0

    out = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        for name, course in (("lap", lap), ("bare", lap.without_obstacles()), ("big", big)):
            for seed in seeds:
                r = simulate_course(
                    course, 5.0, start=t_ramp - 2.0, seed=seed, bump_stops=bb.BumpStops()
                )
                off = r.tire_force == 0
                out[name, seed] = {
                    "seat": np.abs(r.a[:, 0]).max() / bb.GRAVITY,
                    "front": air(off[:, :2].all(axis=1)),
                    "rear": air(off[:, 2:].all(axis=1)),
                    "four": air(off.all(axis=1)),
                    "pitch": r.validity.max_pitch,
                    "small": r.validity.small_angles,
                }
    return out


@pytest.mark.slow
def test_11_the_lap_jump_and_the_big_jump_over_three_roads():
    import math

    import numpy as np

    seeds = range(3)
    rides = _jump_landings(seeds)
    v, g = 45 / 3.6, 9.80665

    def ballistic(h, ramp):
        up = v * h / ramp
        return (up + math.sqrt(up**2 + 2 * g * h)) / g

    for seed in seeds:
        lap, bare, big = rides["lap", seed], rides["bare", seed], rides["big", seed]
        assert lap["four"] > 0.03 and bare["four"] == 0  # "all four off for a moment"
        assert 1.8 < lap["seat"] < 2.2 and lap["seat"] > 1.5 * bare["seat"]  # "about 2 g"
        assert lap["small"] and math.degrees(lap["pitch"]) < 11.5
        assert abs(lap["rear"] / ballistic(0.15, 4.0) - 1) < 0.15
        assert abs(big["rear"] / ballistic(0.4, 2.5) - 1) < 0.15
        assert big["front"] < big["rear"]  # lands front first
        assert 4.7 < big["seat"] < 5.6  # "about 5 g"
        assert math.degrees(big["pitch"]) > 30 and not big["small"]  # "over 30 degrees"
        assert 1 - np.sin(big["pitch"]) / big["pitch"] > 0.04  # "several percent short"
        assert 1 - np.cos(big["pitch"]) > 0.14  # "15 % or more"


@pytest.mark.slow
def test_11_the_real_damper_lands_the_big_jump_short_of_the_stops():
    import math
    import warnings

    import bajanb as bb
    from bajanb.simulation import simulate_course

    big, t_ramp = _lap_with_the_big_jump()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        run = simulate_course(
            big, 5.0, start=t_ramp - 2.0, seed=0, bump_stops=bb.BumpStops(), dampers=_real()
        )
    # "without engaging the stops (9.5 cm)", "pitched by some 35 degrees": the flat 0.60 m drop,
    # which bottoms the real damper out, is the conservative estimate
    assert 0.09 < (-run.suspension_travel).max() < 0.10
    assert 33 < math.degrees(run.validity.max_pitch) < 38
    # section 6, linear dampers: "two hits, the rear about 0.4 s after the front" and
    # "the rear wheels some 0.8 m above the road, twice the lip's height"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        linear = simulate_course(big, 5.0, start=t_ramp - 2.0, seed=0, bump_stops=bb.BumpStops())
    t = linear.t - t_ramp
    off = linear.tire_force == 0

    def lands(wheels):
        return t[np.flatnonzero(off[:-1, wheels].all(axis=1) & ~off[1:, wheels].all(axis=1))]

    front = lands([0, 1])[lands([0, 1]) > 0][0]
    rear = lands([2, 3])[lands([2, 3]) > front][0]
    assert 0.35 < rear - front < 0.45
    rise = (linear.u[:, 7] - linear.z[:, 3]).max()
    assert 0.75 < rise < 0.85 and rise > 1.8 * 0.4


def test_11_a_higher_drop_leaves_the_dampers_a_larger_share():
    import bajanb as bb
    from bajanb.droptest import drop_test

    shares = [
        drop_test(height=h, duration=4.0, dt=5e-4, bump_stops=bb.BumpStops()).energy()
        for h in (0.3, 0.5)
    ]
    assert shares[1]["dampers"] / shares[1]["potential_lost"] > (
        shares[0]["dampers"] / shares[0]["potential_lost"]
    )


def test_11_the_tandem_cam_lies_between_and_climbs_the_log_more_gently():
    """Section 1's tandem cam: 13.8 cm over the 15 cm log, between the moving average and
    the rigid wheel; its steepest slope about half the rigid wheel's; at the lip all peak
    within 0.4 cm of 15 cm and both wheels fall to half height within a tire radius."""
    import numpy as np

    import bajanb as bb
    from bajanb.obstacles import TIRE_RADIUS, envelope

    dx = 0.005
    s = np.arange(-100, 1300) * dx
    log, jump = bb.LogObstacle(0.15).profile(s), bb.Jump(0.15, 4.0).profile(s)
    on_log = {
        m: envelope(log, dx, method=m) for m in ("moving_average", "rigid_wheel", "tandem_cam")
    }
    peaks = {m: w.max() for m, w in on_log.items()}
    assert peaks["moving_average"] < peaks["tandem_cam"] < peaks["rigid_wheel"]
    assert peaks["tandem_cam"] == pytest.approx(0.138, abs=5e-4)
    steepest = {m: np.gradient(w, dx).max() for m, w in on_log.items()}
    assert 0.4 < steepest["tandem_cam"] / steepest["rigid_wheel"] < 0.65
    assert 0.15 / bb.obstacles.STATIC_DEFLECTION > 9  # "nine times its static deflection"
    for m in ("moving_average", "rigid_wheel", "tandem_cam"):
        on_jump = envelope(jump, dx, method=m)
        assert 0.15 - on_jump.max() < 0.0045
        assert s[(s > 4.0) & (on_jump < 0.075)].min() - 4.0 < TIRE_RADIUS


# (end of notebook 11)

# --- notebook 12 ---

ROADS_12 = range(4)  # the roads of seeds 0 to 3, over which notebook 12's prose states ranges
MODELS_12 = ("linear", "unilateral")


@functools.cache
def _lap_12(seed, model, bare=False):
    """One lap of the example lap (or the same lap without obstacles), as notebook 12 runs it."""
    from bajanb.course import BAJA_ENDURANCE_LAP
    from bajanb.endurance import ride_statistics

    lap = BAJA_ENDURANCE_LAP.without_obstacles() if bare else BAJA_ENDURANCE_LAP
    return ride_statistics(
        lap, duration=round(lap.lap_time / 1e-3) * 1e-3, seed=seed, tire_contact=model
    )


def test_12_out_of_phase_whoops_come_nearer_the_seat_mode():
    """Exercise 12.2: 2.81 m whoops lag half a cycle; at 15 km/h 1.48 Hz, nearer 1.75 Hz."""
    import bajanb as bb
    from bajanb.exercises import _out_of_phase_spacing
    from bajanb.obstacles import axle_phase

    spacing = _out_of_phase_spacing()
    assert round(spacing, 2) == 2.81
    assert np.isclose(axle_phase(spacing, bb.BAJA.wheelbase), np.pi)
    assert all(axle_phase(s, bb.BAJA.wheelbase) < np.pi for s in (2.9, 3.5, 4.0))  # longer: less
    mass, _, stiffness = bb.matrices()
    seat_mode = bb.modal_analysis(mass, stiffness).frequencies[0]
    drive = 15 / 3.6 / spacing
    assert round(drive, 2) == 1.48 and abs(drive - seat_mode) < abs(15 / 3.6 / 4.0 - seat_mode)


def test_12_modes_2_to_4_are_the_body_heave_pitch_and_roll_and_5_to_8_the_wheels():
    """Section 1: mode 1 the seat, 2 heave, 3 pitch, 4 roll (by kinetic energy, as notebook
    03 reads them), the wheels' hop 11.9 to 14.2 Hz; resonance on 4 m whoops at 46 to 53 km/h."""
    import bajanb as bb

    mass, _, stiffness = bb.matrices()
    modes = bb.modal_analysis(mass, stiffness)
    energy = np.diag(mass)[:, None] * modes.shapes**2
    share = energy / energy.sum(axis=0)
    # seat, body, pitch, roll
    assert [int(np.argmax(share[:, k])) for k in range(4)] == [0, 1, 2, 3]
    assert all(share[4:, k].sum() > 0.9 for k in range(4, 8))  # the wheels
    assert round(modes.frequencies[4], 1) == 11.9 and round(modes.frequencies[7], 1) == 14.2
    assert round(3.6 * 4.0 * modes.frequencies[3]) == 53


def test_12_the_own_lap_exercise_is_close_but_the_rocks_lead():
    """Exercise 12.3: the class E trail (45 s) against the class F rocks (24 s): the rocks give
    the larger share on seed 1, and on each of seeds 0 to 3, though not by much."""
    from bajanb.course import Course, Section
    from bajanb.endurance import ride_statistics
    from bajanb.exercises import is_right

    mine = Course((Section("trail", "E", 500.0, 40 / 3.6), Section("rocks", "F", 100.0, 15 / 3.6)))
    assert round(mine.sections[0].length / mine.sections[0].speed) == 45
    assert round(mine.sections[1].length / mine.sections[1].speed) == 24
    for seed in range(4):
        share = ride_statistics(mine, duration=mine.lap_time, seed=seed).section_dose["rocks"]
        assert 0.5 < share < 0.65  # close: a guess from the class alone is not enough
    assert is_right("12.3", "rocks")


def test_12_class_f_at_10_km_h_outweighs_class_d_at_30():
    """Section 4: G_z(f) grows as G_d(n0) v for w = 2; F is 16 times D, so 16/3, about 5."""
    from bajanb.course import BAJA_ENDURANCE_LAP
    from bajanb.road import roughness_coefficient

    rocks, trail = (
        next(s for s in BAJA_ENDURANCE_LAP.sections if s.name == name)
        for name in ("rock garden", "woods trail")
    )
    assert (rocks.road_class, trail.road_class) == ("F", "D")
    assert np.isclose(roughness_coefficient("F") / roughness_coefficient("D"), 16.0)
    assert np.isclose(trail.speed / rocks.speed, 3.0)
    assert round(16.0 / 3.0) == 5


def test_12_wk_weighs_1_hz_at_about_half_its_4_to_8_hz_value():
    """Section 1: "W_k weighs 1 Hz at about half its 4 to 8 Hz value"."""
    from bajanb.comfort import weighting_response

    ratio = abs(weighting_response(1.0, "Wk")) / np.abs(weighting_response([4.0, 8.0], "Wk"))
    assert np.all((0.4 < ratio) & (ratio < 0.6)), ratio


def test_12_the_whoops_drive_the_car_below_its_modes():
    """Section 1: about a third of a cycle between the axles; 1 Hz, below every mode."""
    import bajanb as bb
    from bajanb.course import BAJA_ENDURANCE_LAP
    from bajanb.obstacles import Whoops, axle_phase

    section = next(s for s in BAJA_ENDURANCE_LAP.sections if s.name == "whoops")
    (whoops,) = [o for o in section.obstacles if isinstance(o, Whoops)]
    phase = axle_phase(whoops.spacing, bb.BAJA.wheelbase)
    assert 0.3 < phase / (2 * np.pi) < 0.4  # neither in (0) nor out of phase (1/2)
    assert np.isclose(phase, axle_phase(whoops.spacing, bb.BAJA.wheelbase))  # no speed in it
    mass, _, stiffness = bb.matrices()
    frequencies = bb.modal_analysis(mass, stiffness).frequencies
    drive = section.speed / whoops.spacing
    assert abs(drive - 1.04) < 0.005 and drive < frequencies.min()
    assert abs(3.6 * whoops.spacing * frequencies[0] - 25) < 0.5  # the seat mode at 25 km/h
    assert abs(3.6 * whoops.spacing * frequencies[1] - 46) < 0.5  # body heave at 46 km/h
    assert abs(10 / 3.6 / whoops.spacing - 0.69) < 0.005  # 12.1: 0.69 Hz at 10 km/h


@pytest.mark.slow
def test_12_a_lap_is_shocky_and_asks_for_vdv_and_mtvv():
    """Section 2: crest factor about 7 and below 9; MTVV 3.0 to 4.0 a_w on seeds 0 to 3."""
    glued = [_lap_12(seed, "linear") for seed in ROADS_12]
    assert round(glued[0].seat_crest_factor) == 7
    assert all(s.seat_crest_factor < 9 for s in glued)
    ratios = np.array([s.seat_mtvv / s.seat_weighted_rms for s in glued])
    assert np.all((2.95 < ratios) & (ratios < 4.05)) and round(ratios[0]) == 3


@pytest.mark.slow
def test_12_the_verdict_holds_for_both_tire_models_on_every_road():
    """Sections 3 and "Over four roads": 1.61 to 1.82 x the zone's top by r.m.s., 2.18 to 2.62 x
    by VDV; hopping against glued a_w -4.3 to +1.8 %, VDV -10.5 to +5.4 %; angles 0.16-0.20 rad."""
    from bajanb.comfort import HEALTH_ZONE_RMS_8H, HEALTH_ZONE_VDV, exposure_vdv

    race = 4 * 3600.0
    zone = HEALTH_ZONE_RMS_8H[1] * (8 * 3600 / race) ** 0.5
    runs = [_lap_12(s, m) for s in ROADS_12 for m in MODELS_12]
    by_rms = [s.seat_weighted_rms / zone for s in runs]
    by_vdv = [exposure_vdv(s.seat_vdv, s.duration, race) / HEALTH_ZONE_VDV[1] for s in runs]
    assert (round(min(by_rms), 2), round(max(by_rms), 2)) == (1.61, 1.82)
    assert (round(min(by_vdv), 2), round(max(by_vdv), 2)) == (2.18, 2.62)
    hop = [_lap_12(s, "unilateral") for s in ROADS_12]
    glued = [_lap_12(s, "linear") for s in ROADS_12]
    rms = [
        100 * (h.seat_weighted_rms / g.seat_weighted_rms - 1)
        for h, g in zip(hop, glued, strict=True)
    ]
    dose = [100 * (h.seat_vdv / g.seat_vdv - 1) for h, g in zip(hop, glued, strict=True)]
    assert (round(min(rms), 1), round(max(rms), 1)) == (-4.3, 1.8)
    assert (round(min(dose), 1), round(max(dose), 1)) == (-10.5, 5.4)
    largest = [max(s.validity.max_pitch, s.validity.max_roll) for s in runs]
    assert (round(min(largest), 2), round(max(largest), 2)) == (0.16, 0.20)
    for seed in ROADS_12:
        for model in MODELS_12:
            stats = _lap_12(seed, model)
            assert stats.comfort_reaction == ("very uncomfortable", "extremely uncomfortable")
            assert exposure_vdv(stats.seat_vdv, stats.duration, race) > 2 * HEALTH_ZONE_VDV[1]
            zone = HEALTH_ZONE_RMS_8H[1] * (8 * 3600 / race) ** 0.5
            assert stats.seat_weighted_rms > 1.5 * zone
            assert max(stats.validity.max_pitch, stats.validity.max_roll) < 0.21
        hop, glued = _lap_12(seed, "unilateral"), _lap_12(seed, "linear")
        assert abs(hop.seat_weighted_rms / glued.seat_weighted_rms - 1) < 0.05
        assert abs(hop.seat_vdv / glued.seat_vdv - 1) < 0.11
    change = [_lap_12(s, "unilateral").seat_vdv / _lap_12(s, "linear").seat_vdv for s in ROADS_12]
    assert min(change) < 1 < max(change)  # either way with the road record
    angles = [_lap_12(s, m).validity for s in ROADS_12 for m in MODELS_12]
    assert round(max(max(v.max_pitch, v.max_roll) for v in angles), 1) == 0.2  # "at most 0.2"


@pytest.mark.slow
def test_12_the_rock_garden_leads_and_the_whoops_give_little():
    """Section 4: rock garden first everywhere; whoops 0.5 to 3.5 %; straights < 1.2 %."""
    for seed in ROADS_12:
        for model in MODELS_12:
            dose = _lap_12(seed, model).section_dose
            order = sorted(dose, key=dose.get, reverse=True)
            assert order[0] == "rock garden"
            assert 0.005 <= round(dose["whoops"], 3) <= 0.035
            assert dose["start straight"] < 0.012 and dose["back straight"] < 0.012
            if model == "unilateral":
                assert order[1] == "mud and logs"


@pytest.mark.slow
def test_12_the_obstacles_add_to_the_race_and_the_glued_tire_understates_the_log():
    """Section 5, glued: +3 to 17 % on the race's VDV; the mud's share 4-8 % -> 9-19 %
    (hopping, with the obstacles: 12-43 %); the gravel sweepers 25 % glued, 10 % hopping."""
    for seed in ROADS_12:
        rise = _lap_12(seed, "linear").seat_vdv / _lap_12(seed, "linear", bare=True).seat_vdv - 1
        assert 3 <= round(100 * rise) <= 17
        assert (
            4 <= round(100 * _lap_12(seed, "linear", bare=True).section_dose["mud and logs"]) <= 8
        )
        hop = _lap_12(seed, "unilateral").section_dose["mud and logs"]
        glued = _lap_12(seed, "linear").section_dose["mud and logs"]
        assert 12 <= round(100 * hop) <= 43 and 9 <= round(100 * glued) <= 19 and hop > glued
    gravel = [_lap_12(0, m).section_dose["gravel sweepers"] for m in MODELS_12]
    assert round(100 * gravel[0]) == 25 and round(100 * gravel[1]) == 10  # seed 0, printed


@pytest.mark.slow
def test_12_one_lap_stands_for_the_race():
    """Section 3 and the summary: the glued 4-hour race is seed 0's lap carried to 4 h, to 0.2 %.

    The summary quotes the benchmark's 4-hour runs (2.178 m/s^2, 38.92 m/s^1.75 glued); this
    recomputes the glued one (the hopping one is the benchmark's alone: minutes here).
    """
    from bajanb.comfort import exposure_vdv
    from bajanb.course import BAJA_ENDURANCE_LAP
    from bajanb.endurance import ride_statistics

    race = ride_statistics(BAJA_ENDURANCE_LAP, duration=4 * 3600.0)
    lap = _lap_12(0, "linear")
    assert abs(race.seat_weighted_rms / lap.seat_weighted_rms - 1) < 2e-3
    carried = exposure_vdv(lap.seat_vdv, lap.duration, 4 * 3600.0)
    assert abs(race.seat_vdv / carried - 1) < 2e-3
    assert round(race.seat_weighted_rms, 2) == 2.18 and round(race.seat_vdv, 1) == 38.9


@pytest.mark.slow
def test_12_the_damper_study_cannot_tell_soft_from_table_2():
    """Section 6: on 3 roads of 30 s, soft leads Table 2 by a hair, not distinguishably."""
    import bajanb as bb
    from bajanb.course import BAJA_ENDURANCE_LAP, Course
    from bajanb.design import scale_suspension
    from bajanb.endurance import compare_setups

    rough = Course(BAJA_ENDURANCE_LAP.sections[2:4])
    setups = {
        f"x{s:g}": {"params": scale_suspension(bb.BAJA, front_damping=s, rear_damping=s)}
        for s in (0.7, 1.0, 1.5)
    }
    study = compare_setups(rough, setups, seeds=(0, 1, 2), duration=30.0, tire_contact="linear")
    verdict = study.ranking()
    assert (verdict.best, verdict.second, verdict.distinguishable) == ("x0.7", "x1", False)
    mean, _, _ = study.intervals()
    assert 0.03 < mean[2] / mean[1] - 1 < 0.08  # the hard dampers: about 5 % worse


@pytest.mark.slow
def test_12_slowing_down_on_the_whoops_hardly_pays():
    """Exercise 12.1: the race's VDV changes by under 2 %."""
    import dataclasses

    from bajanb.course import BAJA_ENDURANCE_LAP, Course
    from bajanb.endurance import ride_statistics
    from bajanb.exercises import _whoops_vdv_factor

    assert 0.98 < _whoops_vdv_factor("linear") < 1.0
    slower = Course(
        tuple(
            dataclasses.replace(s, speed=10 / 3.6) if s.name == "whoops" else s
            for s in BAJA_ENDURANCE_LAP.sections
        )
    )
    slow = ride_statistics(slower, duration=round(slower.lap_time / 1e-3) * 1e-3)
    base = _lap_12(0, "linear")
    # the whoops' own dose falls by more than half, though the pass takes 50 % longer
    assert slow.section_weighted_rms["whoops"] < base.section_weighted_rms["whoops"]
    whoops_dose = [s.section_dose["whoops"] * s.seat_vdv**4 for s in (slow, base)]
    assert 0.3 < whoops_dose[0] / whoops_dose[1] < 0.5
    # most of the change is the clock: a 5 % longer lap, fewer laps of the rest in 4 h
    assert round(slower.lap_time / BAJA_ENDURANCE_LAP.lap_time - 1, 2) == 0.05
    fewer_laps = (BAJA_ENDURANCE_LAP.lap_time / slower.lap_time) ** 0.25
    assert abs(1 - fewer_laps) > 0.5 * abs(1 - _whoops_vdv_factor("linear"))


# (end of notebook 12)

# --- notebook 13 ---


def test_13_a_one_hour_gaussian_run_disagrees_between_the_two_health_methods():
    from bajanb.comfort import HEALTH_ZONE_RMS_8H, HEALTH_ZONE_VDV
    from bajanb.measured import example_log, ride_report

    report = ride_report(example_log(), seat="seat_az", exposure_hours=1.0)
    assert report.crest_factor < 9
    assert (report.health_rms, report.health_vdv) == (
        "below the caution zone",
        "within the caution zone",
    )
    vdv_bound_as_aw = HEALTH_ZONE_VDV[0] / (3**0.25 * 3600.0**0.25)
    assert vdv_bound_as_aw < HEALTH_ZONE_RMS_8H[0] * 8**0.5  # the VDV zone starts lower at 1 h
    at_8_hours = HEALTH_ZONE_VDV[0] / (3**0.25 * (8 * 3600.0) ** 0.25) / HEALTH_ZONE_RMS_8H[0]
    assert abs(at_8_hours - 1) < 0.15  # at 8 h the two nearly agree
    # the measured 1-hour VDV equals the Gaussian 3^1/4 a_w T^1/4 (printed ratio 1.00)
    gaussian = 3**0.25 * report.a_w * 3600.0**0.25
    assert abs(report.exposure_vdv / gaussian - 1) < 0.02


def test_13_the_first_guess_interval_misses_the_road_and_the_reveal_is_within_1_percent():
    from bajanb import BAJA, CLASSES
    from bajanb.identification import identify_suspension
    from bajanb.measured import EXAMPLE_SCALES, EXAMPLE_SPEED, estimate_roughness, example_log

    log = example_log()
    guess = estimate_roughness(log.channels["body_az"], log.fs, EXAMPLE_SPEED, "body", params=BAJA)
    assert not guess.interval[0] <= CLASSES["D"] <= guess.interval[1]
    fit = identify_suspension(log, "speed", guess.gd_n0, fit_roughness=True)
    for name, truth in EXAMPLE_SCALES.items():
        low, high = fit.intervals[name]
        assert abs(fit.scales[name] / truth - 1) < 0.01 and low <= truth <= high, name
    assert fit.lack_of_fit < 2 and not fit.warnings
    # the upright, with Table 2's car, overestimates the road (exercise 13.1)
    upright = estimate_roughness(
        log.channels["fl_az"], log.fs, EXAMPLE_SPEED, "front_left", params=BAJA
    )
    assert upright.gd_n0 > 1.1 * fit.roughness
    # the notches of body_az near 11 and 18 Hz are wheelbase filtering, (k + 1/2) v / l
    import scipy.signal

    model = np.log(np.asarray(fit.model["body_az"]))
    notches = fit.f[scipy.signal.argrelmin(model, order=3)[0]]
    for k, quoted in ((0, 3.6), (1, 10.7), (2, 17.8)):
        expected = (k + 0.5) * EXAMPLE_SPEED / BAJA.wheelbase
        assert round(expected, 1) == quoted
        assert np.min(np.abs(notches - expected)) < 0.5, (expected, notches)
    # with the section-3 road handed over, the widened intervals still hold every hidden
    # scale, and the front stiffness comes out about 12 % low (1.14 against 1.30)
    with pytest.warns(UserWarning, match="lack_of_fit"):  # and lack_of_fit says so
        known = identify_suspension(log, "speed", guess.gd_n0)
    for name, truth in EXAMPLE_SCALES.items():
        low, high = known.intervals[name]
        assert low <= truth <= high, name
    assert round(known.scales["front_stiffness"], 2) == 1.14
    assert round(1 - known.scales["front_stiffness"] / 1.30, 2) == 0.12


def test_13_the_motion_ratio_converts_the_wheel_rates_and_coil_bind_is_a_placeholder():
    """Section 6: with MR = shock travel / wheel travel, the shock's rate is the wheel's over
    MR^2, the force at the spring over MR, a length at the spring times MR; the default coil
    bind is 1.3 times the travel (an assumption)."""
    from bajanb.setup_optimisation import DEFAULT_LIMITS
    from bajanb.shocks import Spring

    wheel_rate, wheel_preload, ratio = 4675.0, 178.0, 0.5  # N/m, N, the front optimum's
    shock = Spring.linear(wheel_rate / ratio**2, motion_ratio=ratio)
    collar = float(shock.travel_at(wheel_preload / ratio))  # m of the spring's own travel
    assert np.isclose(collar, ratio * wheel_preload / wheel_rate)
    assert round(1e3 * collar) == 19
    assert np.allclose(
        DEFAULT_LIMITS["coil_bind"], 1.3 * np.array(DEFAULT_LIMITS["travel"]), atol=0.005
    )


def test_13_the_model_at_10_m_s_matches_the_ride_report_and_the_optimum_is_within_limits():
    import numpy as np

    from bajanb import BAJA
    from bajanb.design import ride_metrics, spring_check
    from bajanb.identification import identify_suspension
    from bajanb.measured import example_log, optimise_setup, ride_report

    log = example_log()
    fit = identify_suspension(log, "speed", None)
    report = ride_report(log, seat="seat_az", exposure_hours=1.0)
    now_10 = ride_metrics(fit.roughness, 10.0, fit.params).seat_weighted_rms
    assert abs(now_10 / report.a_w - 1) < 0.03
    setup = optimise_setup(
        fit.params,
        fit.roughness,
        [8.0, 10.0, 12.0],
        limits={"tire_load": 0.4},
        pareto_points=4,
        confirm=False,
    )
    assert setup.baseline["seat_aw"] > report.a_w
    assert setup.baseline["tire_load_ratio"] > 0.4 >= setup.tire_load_ratio - 1e-9
    assert max(setup.ride_frequency) < 2.0  # well under Table 2's 2.6 Hz
    assert (np.diff(setup.pareto_seat_aw) < 0).all()  # better road holding costs comfort
    # what stops it: rear coil bind, the landing at its limit, the front springs at 0.25x
    assert "coil_bind" in setup.binding
    assert abs(setup.bottom_out_height - 0.6) < 0.01
    assert abs(setup.scales["front_stiffness"] - 0.25) < 1e-3
    assert min(setup.ride_frequency[:2]) > max(setup.ride_frequency[2:])  # against flat ride
    # the rear springs bind at full bump (about 395 mm against 400 mm), the front do not
    full_bump = spring_check(setup.params).free_sag + setup.bump_travel
    assert np.all(np.abs(full_bump[2:] - 0.40) < 0.01) and np.all(full_bump[:2] < 0.32)
    low, high = setup.limits["scales"]
    at_bound = [
        k for k, v in setup.scales.items() if min(abs(v / low - 1), abs(v / high - 1)) < 0.01
    ]
    assert at_bound == ["front_stiffness"]
    assert round(np.sqrt(2 * 9.81 * 0.6), 1) == 3.4  # the landing's wheel-to-body speed
    # the 0.4 limit does not bind; the front's best road holding is above 1/3 (0.346, 0.372)
    assert "tire_load" not in setup.binding
    assert 1 / 3 < setup.pareto_tire_load.min() < setup.pareto_tire_load.max() < 0.39
    assert abs(setup.pareto_tire_load.max() - setup.tire_load_ratio) < 1e-6
    assert (
        max(spring_check(BAJA).ride_frequency) < 2.8
        and min(spring_check(BAJA).ride_frequency) > 2.5
    )


def test_13_outside_the_model_the_tire_bias_shows_in_the_wheels_shape_and_the_knee_warns():
    import warnings

    import scipy.signal

    import bajanb as bb
    from bajanb import measured
    from bajanb.shocks import Damper
    from bajanb.simulation import dof_index, simulate

    def newmark_log(record, **options):  # as the notebook's, seed 13, class D, 10 m/s
        run = simulate("D", 10.0, record + 5.0, 2e-3, seed=13, start="equilibrium", **options)
        rng = np.random.default_rng(14)
        signals = {}
        for name, dof in measured.LOG_CHANNELS.items():
            signal = scipy.signal.decimate(run.a[run.t >= 5.0, dof_index(dof)], 5, ftype="fir")
            signals[name] = signal + 0.05 * np.std(signal) * rng.standard_normal(signal.size)
        signals["speed"] = np.full(signal.size, 10.0)
        return bb.Log(np.arange(signal.size) / 100.0, 100.0, signals, "Newmark")

    c2 = bb.BAJA.front_suspension_damping
    knee = Damper.asymmetric(
        2 * c2 / 3, 4 * c2 / 3, knee=0.1, high_speed_bump=c2 / 3, high_speed_rebound=2 * c2 / 3
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        tires = bb.identify_suspension(newmark_log(300.0, tire_contact="unilateral"), "speed", "D")
        knees = bb.identify_suspension(
            newmark_log(150.0, dampers=(knee, knee), tire_contact="unilateral"), "speed", "D"
        )
    low, high = tires.intervals["front_stiffness"]
    assert 1.0 < low and abs(tires.scales["front_stiffness"] - 1.07) < 0.02  # about 7 % high
    assert abs(tires.lack_of_fit - 1) < 0.1  # the spectra fit
    assert 0.01 < tires.lift_off.max() < 0.02  # under the 2 % at which it warns
    # the one warning: the front wheels' accelerations are not Gaussian (35 on fr_az > 30)
    assert len(tires.warnings) == 1 and "not Gaussian" in tires.warnings[0]
    assert tires.non_gaussianity["fr_az"] > bb.identification.GAUSSIAN_WARNING
    assert 2.5 < knees.lack_of_fit < 3.5 and knees.warnings  # "near 3", a warning fires
    for name in ("front_damping", "rear_damping"):
        assert abs(knees.scales[name] - 0.7) < 0.05  # "both dampers at about 0.7"


# (end of notebook 13)

# --- notebook 14 ---

# The Belgian block (notebooks/data/belgian_block.crg) against the paper's road, for the
# notebook's defaults: class G synthetic roads, 5 m/s (2.5, 5 and 10 m/s driven), seeds 0 to 3
# for the rides and 0 to 7 for the IRI, 100 phase-randomised copies per track for the
# kurtosis (seed 0, and seeds 0 to 9 for its range), 10 s rides, dt = 1 ms.


@functools.cache
def _belgian_block():
    import bajanb as bb

    road = bb.read_crg(ROOT / "notebooks" / "data" / "belgian_block.crg")
    half = bb.BAJA.left_half_track
    right = road.profile(-half)[1]
    left = road.profile(bb.BAJA.right_half_track)[1]
    return road, right, left


def _fit(height, road):
    from bajanb.roughness import classify_profile

    return classify_profile(height, road.increment, band=(0.1, 50.0), segment_length=road.length)


def test_14_the_wheel_tracks_are_anti_correlated():
    _, right, left = _belgian_block()
    assert np.corrcoef(left, right)[0, 1] < -0.2


def _band_class(fits, low, high):
    from bajanb.roughness import class_of

    n = fits[0].n[1:]
    at_n0 = np.mean([f.psd[1:] for f in fits], axis=0) * (n / 0.1) ** 2
    inside = (n >= low - 1e-9) & (n <= high + 1e-9)
    return class_of(at_n0[inside].mean())


def test_14_the_psd_is_steeper_than_iso_and_its_class_depends_on_the_band():
    from bajanb.roughness import classify_profile

    road, right, left = _belgian_block()
    fits = [_fit(h, road) for h in (right, left)]
    assert [f.road_class for f in fits] == ["H", "G"]
    assert all(2.5 < f.waviness < 3.2 for f in fits), [f.waviness for f in fits]
    # ISO's own band gives the same steep slope: w about 3.0 (right, G) and 2.8 (left, F)
    iso = [
        classify_profile(h, road.increment, band=(0.8, 2.83), segment_length=10.0)
        for h in (right, left)
    ]
    assert [f.road_class for f in iso] == ["G", "F"]
    assert all(2.6 < f.waviness < 3.2 for f in iso), [f.waviness for f in iso]
    # scaled to n0 along w = 2: long waves class D, panel band class F, fit G/H
    assert _band_class(fits, 0.1, 0.3) == "D"
    assert _band_class(fits, 0.3, 1.6) == "F"
    # no plateau: a tenfold fall from 0.1 to 0.8 cycles/m with a bump at 0.4-0.5 (the panels)
    n = fits[0].n
    psd = np.mean([f.psd for f in fits], axis=0)
    at = {x: psd[np.argmin(np.abs(n - x))] for x in (0.1, 0.3, 0.4, 0.5, 0.6, 0.8)}
    assert 7 < at[0.1] / at[0.8] < 15
    assert min(at[0.4], at[0.5]) > 2 * max(at[0.1], at[0.3], at[0.6])


def _phase_randomised(height, count, rng):
    spectrum = np.fft.rfft(height - height.mean())
    phases = rng.uniform(0.0, 2 * np.pi, (count, spectrum.size))
    phases[:, 0] = 0.0
    return np.fft.irfft(np.abs(spectrum) * np.exp(1j * phases), n=height.size)


def test_14_short_waves_heavier_tailed_than_their_gaussian_copies_heights_not():
    import scipy.signal
    import scipy.stats

    road, right, left = _belgian_block()
    short = scipy.signal.butter(4, 1.0, "highpass", fs=1 / road.increment, output="sos")

    def shares(height, rng):
        copies = _phase_randomised(height, 100, rng)
        # the copies keep the periodogram exactly: they differ from the track in phase only
        assert np.allclose(
            np.abs(np.fft.rfft(copies[0])), np.abs(np.fft.rfft(height - height.mean()))
        )
        heights = np.mean(scipy.stats.kurtosis(copies, axis=1) < scipy.stats.kurtosis(height))
        texture = scipy.signal.sosfiltfilt(short, copies, axis=1)
        waves = np.mean(
            scipy.stats.kurtosis(texture, axis=1)
            < scipy.stats.kurtosis(scipy.signal.sosfiltfilt(short, height))
        )
        return heights, waves

    # the notebook's default seed: right above all 100 copies, left above 95; heights at 8 %
    rng = np.random.default_rng(0)
    (right_h, right_w), (left_h, left_w) = shares(right, rng), shares(left, rng)
    assert right_w == 1.0 and left_w == 0.95 and right_h == left_h == 0.08
    # over seeds 0 to 9: the short waves beat >= 90 % of copies, the heights sit inside
    for s in range(10):
        rng = np.random.default_rng(s)
        for height in (right, left):
            heights, waves = shares(height, rng)
            assert waves >= 0.9 and 0.025 < heights < 0.975, (s, heights, waves)
    for height in (right, left):
        assert scipy.stats.kurtosis(height) < -0.5  # light tails, "bend into an S"
        texture = scipy.signal.sosfiltfilt(short, height)
        assert 0.3 < scipy.stats.kurtosis(texture) < 1.5  # mildly heavy tails, no potholes
        assert abs(scipy.stats.skew(texture)) < 0.5


def test_14_coherence_in_opposition_above_eq3_near_one_cycle_per_metre():
    import scipy.signal

    from bajanb.road import coherence

    road, right, left = _belgian_block()
    width = 2 * _half_track()
    valid = ~np.isnan(road.z).any(axis=0)
    first = np.flatnonzero(valid & (road.v + width <= road.v[-1]))
    partner = np.searchsorted(road.v, road.v[first] + width - road.increment / 2)
    assert np.allclose(road.v[partner] - road.v[first], width, atol=1e-9)
    z = road.filled()
    n, pairs = scipy.signal.coherence(
        z[:, first], z[:, partner], fs=1 / road.increment, nperseg=128, axis=0
    )
    measured = pairs.mean(axis=1)
    rng = np.random.default_rng(0)
    noise = rng.standard_normal((2, road.u.size, 200))
    floor = scipy.signal.coherence(noise[0], noise[1], nperseg=128, axis=0)[1].mean()
    model = coherence(n, speed=1.0)
    near_one = (n > 0.5) & (n < 1.7)
    assert np.all(measured[near_one] > 4 * model[near_one])
    assert np.all(measured[near_one] > 2.5 * floor)
    stones = (n > 2) & (n < 20)
    assert abs(np.median(measured[stones]) - floor) < 0.02  # stones: at the floor
    bump = stones & (measured > floor + 0.05)  # but for the stones' spacing
    assert np.all((n[bump] > 4.5) & (n[bump] < 6.5)) and measured[stones].max() < 0.2
    _, cross = scipy.signal.csd(left, right, fs=1 / road.increment, nperseg=128)
    assert abs(np.degrees(np.angle(cross[1]))) > 135  # 0.78 cycles/m: in opposition
    assert (road.u.size - 128) // 64 + 1 == 14  # K segments, floor near 1/K
    assert 1 / 14 - 0.02 < floor < 1 / 14 + 0.02
    # roll input |L - R|^2 / (S_L + S_R): about twice Eq. 3's at 0.78, near it at 1.56
    fs = 1 / road.increment
    s_l, s_r, s_roll = (
        scipy.signal.welch(x, fs=fs, nperseg=128)[1] for x in (left, right, left - right)
    )
    ratio = s_roll / (s_l + s_r)
    eq3 = 1 - 2 * np.sqrt(model * s_l * s_r) / (s_l + s_r)
    assert 1.7 < ratio[1] / eq3[1] < 2.5 and ratio[1] > 1.5
    assert abs(ratio[2] / eq3[2] - 1) < 0.35


def _half_track():
    import bajanb as bb

    assert bb.BAJA.left_half_track == bb.BAJA.right_half_track
    return bb.BAJA.left_half_track


def test_14_iri_is_class_f_below_the_psd_fit_and_a_10_m_road_reads_its_table():
    import bajanb as bb
    from bajanb.roughness import iso_class_iri

    road, right, left = _belgian_block()
    table = iso_class_iri()
    distance = road.u - road.u[0]
    for height in (right, left):
        value = bb.iri(distance, height)[0]
        assert table["F"] / np.sqrt(2) < value < table["F"] * np.sqrt(2), value
    # the IRI's class is the panel band's (0.3 to 1.6 cycles/m, scaled to n0)
    assert _band_class([_fit(h, road) for h in (right, left)], 0.3, 1.6) == "F"
    values = []
    for s in range(8):
        p = bb.road_profile("G", 1.0, road.length, 0.01, seed=s)
        values.append(bb.iri(p.t * p.speed, p.right)[0])
    assert table["G"] * 0.85 < min(values) and max(values) < table["G"] * 1.15, values


def _readings(profile):
    import bajanb as bb

    result = bb.simulate(profile, loop=True, duration=10.0)
    seat = result.dof("seat").a
    aw = bb.rms(bb.weight(seat, fs=1000.0, curve="Wk"))
    v = result.validity
    return aw, np.abs(seat).max(), v.small_angles, v.max_pitch, v.max_roll


def _iso_rides(road_class, speed, length=10.0):
    import bajanb as bb

    same_length = round(length / (speed * 1e-3)) * 1e-3
    profiles = [bb.road_profile(road_class, speed, same_length, 1e-3, seed=s) for s in range(4)]
    return np.array([_readings(p) for p in profiles])


@functools.cache
def _rides():
    road, _, _ = _belgian_block()
    width = 2 * _half_track()
    rows = []
    for speed in (2.5, 5.0, 10.0):
        block = _readings(road.road_profile(speed, 1e-3, width))
        rows.append((speed, block, _iso_rides("G", speed, road.length)))
    return rows


@pytest.mark.slow
def test_14_a_synthetic_road_of_the_same_class_shakes_the_seat_harder():
    rows = _rides()
    ratios = []
    for _, (aw, peak, small, _, _), iso in rows:
        ratios += list(iso[:, 0] / aw)
        assert iso[:, 1].min() > peak
        assert small  # the block stays within the small-angle model
        assert iso[:, 3].max() > 0.2  # class G pitches past the 0.2 rad limit
    assert 2 < min(ratios) < 2.5 and 8 < max(ratios) < 9.5  # "2 to 9 times harder"
    lowest = [iso[:, 0].max() / block[0] for _, block, iso in rows]
    assert lowest[0] < 3  # least at the lowest speed
    block_aw = [block[0] for _, block, _ in rows]
    assert block_aw[0] > block_aw[1] > block_aw[2]  # falls with speed on the block


@pytest.mark.slow
def test_14_the_panel_band_class_is_nearer_and_the_block_rolls_more_per_pitch():
    road, _, _ = _belgian_block()
    block = _rides()[1][1]
    band = _iso_rides("F", 5.0, road.length)
    ratio_g = _rides()[1][2][:, 0].min() / block[0]
    assert block[0] < band[:, 0].min() and band[:, 0].max() / block[0] < ratio_g
    assert band[:, 0].max() < 2.5 * block[0]
    block_ratio = block[4] / block[3]
    assert block_ratio > 1.4 and block_ratio > 2 * band[:, 4].mean() / band[:, 3].mean()


@pytest.mark.slow
def test_14_the_loop_join_step_adds_about_a_tenth():
    import bajanb as bb

    road, right, left = _belgian_block()
    assert 0.015 < abs(right[-1] - right[0]) < 0.03 and 0.015 < abs(left[-1] - left[0]) < 0.03
    ramp = (road.z[-1] - road.z[0])[None, :] * ((road.u - road.u[0]) / road.length)[:, None]
    matched = bb.opencrg.CrgRoad(road.u, road.v, road.z - ramp)  # ends that meet
    width = 2 * _half_track()
    for speed in (2.5, 5.0, 10.0):
        seats = [
            bb.simulate(r.road_profile(speed, 1e-3, width), loop=True, duration=10.0).dof("seat").a
            for r in (road, matched)
        ]
        raw, smooth = (bb.rms(bb.weight(a, fs=1000.0, curve="Wk")) for a in seats)
        assert 1.05 * smooth < raw < 1.2 * smooth, (speed, raw, smooth)


@pytest.mark.slow
def test_14_the_seat_takes_its_power_at_the_body_modes_and_point_contact_is_harmless():
    import scipy.ndimage
    import scipy.signal

    import bajanb as bb

    road, _, _ = _belgian_block()
    width = 2 * _half_track()
    M, _, K = bb.matrices(bb.BAJA)
    modes = bb.modal_analysis(M, K).frequencies[:4]
    assert round(modes[0], 1) == 1.7 and round(modes[3], 1) == 3.7  # "1.7 to 3.7 Hz"
    window = round(0.2 / road.increment)
    filled = road.filled()
    smooth = scipy.ndimage.uniform_filter1d(filled, window, axis=0, mode="nearest")
    enveloped = bb.opencrg.CrgRoad(road.u, road.v, smooth)
    medians = []
    for speed in (2.5, 5.0, 10.0):
        seats = [
            bb.simulate(r.road_profile(speed, 1e-3, width), loop=True, duration=10.0).dof("seat").a
            for r in (road, enveloped)
        ]
        point, envelope = (bb.weight(a, fs=1000.0, curve="Wk") for a in seats)
        assert abs(bb.rms(envelope) / bb.rms(point) - 1) < 0.1  # "under a tenth"
        f, psd = scipy.signal.welch(point, fs=1000.0, nperseg=4096)
        power = np.cumsum(psd)
        medians.append(f[np.searchsorted(power, power[-1] / 2)])
    assert all(3.2 < m < 3.7 for m in medians[:2]) and 1.8 < medians[2] < 2.5
    assert 1.3 < medians[0] / 2.5 < 1.5 and 0.15 < medians[2] / 10.0 < 0.25


# (end of notebook 14)
