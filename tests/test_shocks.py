"""Nonlinear dampers and springs: tables, motion ratios, and the car solved with them."""

import numpy as np
import pytest

import bajanb as bb
from bajanb.shocks import Damper, ShockLinks, Spring
from bajanb.wheelhop import ConvergenceError, newmark_contact

P = bb.BAJA
LINEAR_DAMPERS = (
    Damper.linear(P.front_suspension_damping),
    Damper.linear(P.rear_suspension_damping),
)
LINEAR_SPRINGS = (
    Spring.linear(P.front_suspension_stiffness),
    Spring.linear(P.rear_suspension_stiffness),
)


@pytest.mark.parametrize("method", ["fast", "textbook"])
@pytest.mark.parametrize(
    ("road_class", "duration", "stops"),
    [("H", 1.5, None), ("H", 1.5, bb.BumpStops()), ("D", 5.0, None)],
)
def test_linear_damper_and_spring_reproduce_the_linear_suspension(
    road_class, duration, stops, method
):
    kwargs = dict(duration=duration, tire_contact="unilateral", bump_stops=stops, seed=2)
    today = bb.simulate(road_class, 10.0, method=method, **kwargs)
    tables = bb.simulate(
        road_class, 10.0, method=method, dampers=LINEAR_DAMPERS, springs=LINEAR_SPRINGS, **kwargs
    )
    assert np.abs(tables.u - today.u).max() < 1e-9 * np.abs(today.u).max()
    assert np.abs(tables.v - today.v).max() < 1e-9 * np.abs(today.v).max()
    assert np.abs(tables.a - today.a).max() < 1e-9 * np.abs(today.a).max()
    assert np.abs(tables.tire_force - today.tire_force).max() < 1e-9 * today.tire_force.max()


def test_motion_ratio_maps_shock_rates_to_wheel_rates():
    ratio = 0.6
    at_shock = (
        Damper.linear(P.front_suspension_damping / ratio**2, motion_ratio=ratio),
        Damper.linear(P.rear_suspension_damping / ratio**2, motion_ratio=ratio),
    )
    springs = (
        Spring.linear(P.front_suspension_stiffness / ratio**2, motion_ratio=ratio),
        Spring.linear(P.rear_suspension_stiffness / ratio**2, motion_ratio=ratio),
    )
    kwargs = dict(duration=2.0, tire_contact="unilateral", seed=1)
    wheel = bb.simulate("E", 10.0, dampers=LINEAR_DAMPERS, springs=LINEAR_SPRINGS, **kwargs)
    shock = bb.simulate("E", 10.0, dampers=at_shock, springs=springs, **kwargs)
    assert np.abs(shock.u - wheel.u).max() < 1e-9 * np.abs(wheel.u).max()


def test_damper_tables():
    d = Damper.asymmetric(1000.0, 3000.0, knee=0.1, high_speed_bump=300.0, high_speed_rebound=900.0)
    assert d.force(0.05) == pytest.approx(50.0) and d.force(-0.05) == pytest.approx(-150.0)
    assert d.force(0.6) == pytest.approx(100.0 + 300.0 * 0.5)  # past the knee, extrapolated
    assert d.force(-0.6) == pytest.approx(-300.0 - 900.0 * 0.5)
    assert d.bump_rebound_ratio(0.05) == pytest.approx(3.0)
    assert d.bump_rebound_ratio(0.6) == pytest.approx(3.0)  # the same ratio on both sides
    w = np.linspace(-2, 2, 401)
    assert np.all(d.force(w) * w >= 0)  # it only dissipates
    linear = Damper.linear(1500.0)
    assert linear.force(w) == pytest.approx(1500.0 * w, abs=1e-9)


def test_damper_from_csv(tmp_path):
    path = tmp_path / "dyno.csv"
    path.write_text("# shock dyno export\nvel_mm_s,force_N\n100,250\n-100,-600\n0,0\n500,700\n")
    d = Damper.from_csv(path, velocity_unit="mm/s")
    assert d.velocities.tolist() == pytest.approx([-0.1, 0.0, 0.1, 0.5])
    assert d.force(0.3) == pytest.approx(475.0)
    assert d.force(-0.05) == pytest.approx(-300.0)
    with pytest.raises(ValueError, match="velocity_unit"):
        Damper.from_csv(path, velocity_unit="knots")


def test_spring_tables():
    s = Spring([0.0, 0.05, 0.1], [0.0, 1000.0, 4000.0])  # progressive
    assert s.stiffness(0.01) == pytest.approx(2e4) and s.stiffness(0.2) == pytest.approx(6e4)
    assert s.travel_at(s.force(0.083)) == pytest.approx(0.083)
    assert Spring.linear(2e4).force(0.3) == pytest.approx(6000.0)


def test_bad_tables_name_the_argument():
    with pytest.raises(ValueError, match="velocities must be strictly increasing"):
        Damper([0.0, 1.0, 0.5], [0.0, 100.0, 50.0])
    with pytest.raises(ValueError, match="sign of the velocity"):
        Damper([-1.0, 0.0, 1.0], [100.0, 0.0, 100.0])
    with pytest.raises(ValueError, match="must not decrease"):
        Damper([0.0, 0.5, 1.0], [0.0, 800.0, 600.0])
    with pytest.raises(ValueError, match="0 at velocity 0"):
        Damper([0.1, 1.0], [100.0, 900.0])
    with pytest.raises(ValueError, match="travels must be strictly increasing"):
        Spring([0.0, 0.1, 0.1], [0.0, 100.0, 200.0])
    with pytest.raises(ValueError, match="forces must be strictly increasing"):
        Spring([0.0, 0.1, 0.2], [0.0, 100.0, 100.0])
    with pytest.raises(ValueError, match="motion_ratio"):
        Spring.linear(1e4, motion_ratio=0.0)
    with pytest.raises(ValueError, match="knee"):
        Damper.asymmetric(1000.0, 2000.0, knee=-0.1)
    with pytest.raises(TypeError, match="dampers"):
        bb.simulate("C", duration=1.0, tire_contact="unilateral", dampers=LINEAR_DAMPERS[0])
    with pytest.raises(ValueError, match="tire_contact"):
        bb.simulate("C", duration=1.0, dampers=LINEAR_DAMPERS)


def test_a_progressive_spring_rests_at_its_static_travel():
    air = (Spring([0.0, 0.05, 0.1, 0.15], [0.0, 500.0, 1500.0, 4000.0]),) * 2
    # Gd(n0) = 1e-30 m^3: a road flat to 1e-14 m; the car stays at rest at its static point
    result = bb.simulate(1e-30, 10.0, duration=1.0, tire_contact="unilateral", springs=air)
    assert np.abs(result.u).max() < 1e-12
    assert np.allclose(result.tire_force, bb.static_wheel_loads(P), rtol=1e-12, atol=0)
    links, _, _ = bb.shocks.car_shock_links(P, springs=air)
    assert np.all((links.spring_travel > 0.05) & (links.spring_travel < 0.1))  # 2nd segment


def test_newton_failure_names_the_step_and_the_regime():
    m, k = 10.0, 4e4
    shocks = ShockLinks(
        np.array([[1.0]]),
        (Spring([0.0, 0.01, 1.0], [0.0, 100.0, 1e5]),),
        (Damper.linear(50.0),),
        np.zeros(1),
        np.zeros(1),
    )
    steps = 50
    road = np.zeros((steps, 1))
    named = r"at step \d+ \(t = [0-9.]+ s\).*regime: tires in contact .*spring table segments"
    with pytest.raises(ConvergenceError, match=named):
        newmark_contact(
            np.eye(1) * m, np.zeros((1, 1)), np.zeros((1, 1)), 1e-3, [0], [k], [0.0], [0.0],
            road, road, u0=[-0.05], v0=[-3.0], shocks=shocks, max_iterations=1,
        )  # fmt: skip


def test_fast_path_treats_table_segments_as_regimes():
    real = (Damper.asymmetric(1520.0, 3040.0, 0.2, 500.0, 1500.0),) * 2
    air = (Spring([0.0, 0.06, 0.12, 0.2], [0.0, 700.0, 2200.0, 6000.0]),) * 2
    kwargs = dict(tire_contact="unilateral", bump_stops=bb.BumpStops(), dampers=real, springs=air)
    book = bb.simulate("E", 10.0, 3.0, method="textbook", **kwargs)
    fast = bb.simulate("E", 10.0, 3.0, method="fast", **kwargs)
    assert np.abs(fast.u - book.u).max() < 1e-10 * np.abs(book.u).max()
    assert np.abs(fast.tire_force - book.tire_force).max() < 1e-9 * book.tire_force.max()
    # and the dampers really work on several segments
    shaft = -(book.v @ bb.fullcar._links(P)[0][1:].T)
    assert np.abs(shaft).max() > 0.2 and (shaft < -0.2).any()


def test_bump_rebound_ratio_never_returns_nan():
    with pytest.raises(ValueError, match="no bump force"):
        Damper.linear(0.0).bump_rebound_ratio(0.5)
    with pytest.raises(ValueError, match="speed"):
        Damper.linear(1000.0).bump_rebound_ratio(0.0)
