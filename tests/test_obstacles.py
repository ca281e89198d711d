"""Obstacles as road profiles, tire enveloping, and obstacles on a lap."""

import numpy as np
import pytest

from bajanb.course import (
    BAJA_ENDURANCE_LAP,
    Course,
    Section,
    course_road,
)
from bajanb.obstacles import Bump, Jump, LogObstacle, Pothole, Step, envelope

DX = 0.01


def test_profiles_closed_forms():
    s = np.arange(-50, 600) * DX
    bump = Bump(0.1, 0.5).profile(s)
    assert bump.max() == pytest.approx(0.1) and s[np.argmax(bump)] == pytest.approx(0.25)
    assert np.trapezoid(bump, s) == pytest.approx(0.1 * 0.5 / 2, rel=1e-9)  # mean of 1 - cos
    half_sine = Bump(0.1, 0.5, shape="half_sine").profile(s)
    assert np.trapezoid(half_sine, s) == pytest.approx(0.1 * 0.5 * 2 / np.pi, rel=1e-3)
    hole = Pothole(0.08, 0.6, shape="box").profile(s)
    assert hole.min() == -0.08 and np.sum(hole < 0) == 60
    log = LogObstacle(0.2).profile(s)  # top half of a circle of radius 0.1 on the ground
    assert log.max() == pytest.approx(0.2) and s[np.argmax(log)] == pytest.approx(0.1)
    fine = np.arange(-10, 3000) * 1e-4
    area = np.sum(LogObstacle(0.2).profile(fine)) * 1e-4  # r * 2r + half the circle
    assert area == pytest.approx(0.1 * 0.2 + np.pi * 0.1**2 / 2, rel=1e-3)
    step = Step(0.1, plateau=2.0, ramp=1.0).profile(s)
    assert step[(s >= 0) & (s < 2)].min() == 0.1 and step[s > 3].max() == 0.0
    assert np.abs(np.diff(step[s > 2.05])).max() <= 0.1 * DX / 1.0 + 1e-12
    down = Step(0.1, down=True, plateau=2.0, ramp=1.0).profile(s)
    assert np.array_equal(down, -step)
    jump = Jump(0.4, 2.5).profile(s)
    assert jump[(s > 0) & (s < 2.5)] == pytest.approx(0.4 * s[(s > 0) & (s < 2.5)] / 2.5)
    assert jump[s >= 2.5].max() == 0.0  # the drop


def test_enveloping_filters():
    s = np.arange(-100, 300) * DX
    step = np.where(s >= 0, 0.1, 0.0)
    mean = envelope(step, DX, 0.2)
    ramp = (s > -0.09) & (s < 0.09)
    # a ramp over l (the sampled step, read linearly between samples, rises at -dx / 2)
    assert mean[ramp] == pytest.approx(0.1 * (s[ramp] + DX / 2 + 0.1) / 0.2)
    two = envelope(step, DX, 0.2, method="two_point")
    assert set(np.round(two, 12)) == {0.0, 0.05, 0.1}  # half the step at each end
    assert np.array_equal(envelope(step, DX, 0.2, method=None), step)
    log = LogObstacle(0.15).profile(s)
    for method in ("moving_average", "two_point"):
        assert envelope(log, DX, 0.2, method).sum() == pytest.approx(log.sum())  # area kept
    assert envelope(log, DX, 0.2).max() < log.max()  # the patch spans the log
    with pytest.raises(ValueError, match="method"):
        envelope(step, DX, 0.2, method="box")
    with pytest.raises(ValueError, match="contact_length"):
        envelope(step, DX, 0.0)


def test_bad_obstacles_name_the_argument():
    with pytest.raises(ValueError, match="height"):
        Bump(-0.1, 1.0)
    with pytest.raises(ValueError, match="length"):
        Bump(0.1, -1.0)
    with pytest.raises(ValueError, match="diameter"):
        LogObstacle(0.0)
    with pytest.raises(ValueError, match="depth"):
        Pothole(-0.05, 0.5)
    with pytest.raises(ValueError, match="side"):
        LogObstacle(0.1, side="middle")
    with pytest.raises(ValueError, match="position"):
        LogObstacle(0.1, position=-1.0)
    with pytest.raises(TypeError, match="height"):
        Jump("high", 2.0)
    with pytest.raises(ValueError, match="outside the section"):
        Section("s", "C", 10.0, 5.0, obstacles=(Bump(0.1, 2.0, position=9.0),))
    with pytest.raises(ValueError, match="overlap"):
        Section(
            "s", "C", 10.0, 5.0, obstacles=(LogObstacle(0.2, 1.0), Bump(0.1, 1.0, position=1.1))
        )
    with pytest.raises(TypeError, match="obstacles"):
        Section("s", "C", 10.0, 5.0, obstacles=("log",))
    # one under each side does not overlap
    Section(
        "s",
        "C",
        10.0,
        5.0,
        obstacles=(LogObstacle(0.2, 1.0, "right"), LogObstacle(0.2, 1.0, "left")),
    )


def test_course_road_adds_obstacles_to_the_random_road():
    rough = Section("s", "D", 30.0, 5.0)
    bare = course_road(Course((rough,)), seed=3)
    logs = Section("s", "D", 30.0, 5.0, obstacles=(LogObstacle(0.15, 10.0, side="left"),))
    road = course_road(Course((logs,)), seed=3)
    added = road.height - bare.height
    assert np.abs(added[0]).max() == 0.0  # the right track does not see a left-side log
    x = np.arange(added.shape[1]) * road.dx
    assert np.all(added[1][(x < 9.8) | (x > 10.35)] == 0)
    # the 0.2 m patch spans the whole log: the enveloped peak is its area over l
    area = 0.15**2 / 2 + np.pi * 0.075**2 / 2
    assert added[1].max() == pytest.approx(area / 0.2, rel=0.02)
    point = course_road(Course((logs,)), seed=3, enveloping=None).height - bare.height
    assert point[1].max() == pytest.approx(0.15, abs=1e-3)  # the top is between samples
    assert added[1].sum() == pytest.approx(point[1].sum(), rel=1e-9)
    # the slope is the height's derivative
    assert np.abs(np.gradient(added[1], road.dx) - (road.slope - bare.slope)[1]).max() < 1e-9


def test_the_example_lap_holds_one_jump_and_one_log():
    kinds = [type(o) for s in BAJA_ENDURANCE_LAP.sections for o in s.obstacles]
    assert sorted(k.__name__ for k in kinds) == ["Jump", "LogObstacle"]
    bare = BAJA_ENDURANCE_LAP.without_obstacles()
    assert all(section.obstacles == () for section in bare.sections)
    assert [s.name for s in bare.sections] == [s.name for s in BAJA_ENDURANCE_LAP.sections]
    plain = course_road(bare, seed=1)
    assert np.array_equal(plain.height, course_road(bare, seed=1, enveloping=None).height)
    with_obstacles = course_road(BAJA_ENDURANCE_LAP, seed=1)
    changed = np.nonzero(np.any(with_obstacles.height != plain.height, axis=0))[0] * plain.dx
    assert changed.min() > 709.7 and changed.max() < 890.4  # the jump at 710 m, the log at 890 m


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_example_lap_jump_and_log_stay_inside_the_small_angle_model(seed):
    """The lap's obstacles are sized for the model: over the jump (lands in the air time) and
    the log, with unilateral tires, |pitch| and |roll| stay below ANGLE_LIMIT."""
    import warnings

    from bajanb.simulation import ANGLE_LIMIT, simulate_course

    sections = BAJA_ENDURANCE_LAP.sections
    at = {s.name: sum(p.length / p.speed for p in sections[:i]) for i, s in enumerate(sections)}
    jump = at["gravel sweepers"] + 120.0 / sections[4].speed
    log = at["mud and logs"] + 50.0 / sections[5].speed
    for start in (jump - 2.0, log - 2.0):
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # no small-angle warning
            r = simulate_course(BAJA_ENDURANCE_LAP, 5.0, start=start, seed=seed)
        assert r.validity.small_angles
        assert max(r.validity.max_pitch, r.validity.max_roll) < ANGLE_LIMIT
        assert r.validity.fraction_beyond == 0.0
    # and the jump does fly: every wheel leaves the ground after the lip
    r = simulate_course(BAJA_ENDURANCE_LAP, 5.0, start=jump - 2.0, seed=seed)
    assert np.all(np.any(r.tire_force <= 0.0, axis=0))


def test_a_log_under_one_side_rolls_the_car():
    from bajanb.simulation import simulate_course

    left = Course(
        (Section("log", "A", 30.0, 4.0, obstacles=(LogObstacle(0.15, 10.0, side="left"),)),)
    )
    r = simulate_course(left, 4.0, start=1.5)
    assert r.u[:, 3].min() < -0.01  # positive roll lowers the left side: a left log rolls it -
    assert r.u[:, 3].min() < -2 * abs(r.u[:, 3].max())  # the first swing is the largest
    assert np.all(r.tire_force >= 0) and np.all(np.isfinite(r.u))
    with pytest.raises(TypeError, match="course"):
        simulate_course("H", 1.0)
    with pytest.raises(ValueError, match="duration"):
        simulate_course(left, -1.0)
    with pytest.raises(ValueError, match="start"):
        simulate_course(left, 1.0, start=-2.0)
