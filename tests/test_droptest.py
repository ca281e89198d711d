"""The drop test against its closed forms: free fall, momentum at contact, energy balance."""

import math

import numpy as np
import pytest

import bajanb as bb
from bajanb.droptest import TRANSLATIONS, drop_test
from bajanb.shocks import Damper, Spring

G = bb.GRAVITY
P = bb.BAJA
TOTAL_MASS = P.seat_mass + P.body_mass + 2 * P.front_wheel_mass + 2 * P.rear_wheel_mass
REAL_DAMPERS = (
    Damper.asymmetric(1200.0, 3600.0, knee=0.1, high_speed_bump=500.0, high_speed_rebound=1500.0),
) * 2
AIR_SPRINGS = (Spring([0.0, 0.06, 0.12, 0.2], [0.0, 700.0, 2200.0, 6000.0]),) * 2


def _momentum_at_contact(result):
    """Sum of m v over the translations at first contact, from the last free-fall step."""
    masses = np.diag(bb.matrices(result.params)[0])[TRANSLATIONS]
    j = int(np.argmax(np.any(result.tire_force > 0, axis=1))) - 1
    momentum = masses @ result.v[j, TRANSLATIONS]
    return momentum - TOTAL_MASS * G * (result.first_contact - result.t[j])


CASES = [
    (0.3, None, None, None),
    (0.8, bb.BumpStops(), None, None),
    (0.5, bb.BumpStops(), REAL_DAMPERS, AIR_SPRINGS),
]


@pytest.mark.parametrize(("height", "stops", "dampers", "springs"), CASES)
def test_drop_closed_forms(height, stops, dampers, springs):
    r = drop_test(height=height, duration=0.8, bump_stops=stops, dampers=dampers, springs=springs)
    fall = math.sqrt(2 * height / G)
    assert abs(r.first_contact - fall) < r.dt
    first_force = r.t[np.argmax(np.any(r.tire_force > 0, axis=1))]
    assert fall <= first_force < fall + r.dt  # the tires push only once they touch
    # every part falls together at g until then: no internal force at free length
    flight = r.t < fall - r.dt
    expected = height - G * r.t[flight] ** 2 / 2
    assert np.abs(r.u[flight][:, TRANSLATIONS] - expected[:, None]).max() < 1e-8 * height
    assert np.abs(r.u[flight][:, 2:4]).max() < 1e-8  # level: no pitch, no roll (rad)
    momentum = _momentum_at_contact(r)
    assert momentum == pytest.approx(-TOTAL_MASS * math.sqrt(2 * G * height), rel=1e-6)
    energy = r.energy()
    assert abs(energy["residual"]) < 1e-6 * energy["potential_lost"]
    assert energy["dampers"] > 0 and energy["tires"] > 0
    assert np.all(r.tire_force >= 0) and np.all(np.isfinite(r.u))


def test_stops_engage_only_past_their_compression_and_limit_it():
    free = drop_test(height=1.0, duration=0.6)
    stopped = drop_test(height=1.0, duration=0.6, bump_stops=bb.BumpStops())
    assert free.compression.max() > 0.10  # past the stops' 10 cm from static
    assert stopped.stops_engaged.any() and not free.stops_engaged.any()
    assert stopped.compression.max() < free.compression.max()
    low = drop_test(height=0.2, duration=0.6, bump_stops=bb.BumpStops())
    assert not low.stops_engaged.any()


def test_linear_tables_reproduce_the_linear_drop():
    linear = drop_test(height=0.4, duration=0.6, bump_stops=bb.BumpStops())
    tables = drop_test(
        height=0.4,
        duration=0.6,
        bump_stops=bb.BumpStops(),
        dampers=(
            Damper.linear(P.front_suspension_damping),
            Damper.linear(P.rear_suspension_damping),
        ),
        springs=(
            Spring.linear(P.front_suspension_stiffness),
            Spring.linear(P.rear_suspension_stiffness),
        ),
    )
    assert np.abs(tables.u - linear.u).max() < 1e-9 * np.abs(linear.u).max()


def test_drop_bad_input_names_the_argument():
    with pytest.raises(ValueError, match="height"):
        drop_test(height=-0.1)
    with pytest.raises(ValueError, match="duration"):
        drop_test(height=2.0, duration=0.3)
    with pytest.raises(TypeError, match="bump_stops"):
        drop_test(height=0.1, bump_stops=0.1)
    with pytest.raises(ValueError, match="height"):
        drop_test(height=float("nan"))


def test_the_linear_cars_static_stretch_is_the_one_of_its_linear_spring_links():
    from bajanb.design import scale_suspension
    from bajanb.droptest import _stop_reference
    from bajanb.shocks import car_shock_links

    rng = np.random.default_rng(3)
    for scales in np.exp(rng.uniform(np.log(0.25), np.log(4.0), (200, 4))):
        car = scale_suspension(bb.BAJA, *scales)
        for gravity in (bb.GRAVITY, 3.7):
            links, _, _ = car_shock_links(car, at_static=True, gravity=gravity)
            expected = -links.spring_travel / np.array([s.motion_ratio for s in links.springs])
            assert np.array_equal(_stop_reference(car, None, None, gravity), expected)
