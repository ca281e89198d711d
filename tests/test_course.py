"""Lap roads: one line generator with the road in time; obstacles on the lap."""

import numpy as np
import pytest

from bajanb.course import Course, Section, course_road, course_wheel_inputs
from bajanb.road import CLASSES, road_lines, road_profile, spatial_lines


def test_lap_road_is_the_time_road_read_at_x_equals_v_t():
    # one section, so no roughness ramp: the lap is the road of road_profile in space
    speed, length, dt = 10.0, 200.0, 1e-3
    course = Course((Section("only", "C", length, speed),), transition=0.0)
    road = course_road(course, seed=5, dx=0.01)
    t = np.arange(round(length / speed / dt)) * dt
    z, z_rate, _ = course_wheel_inputs(road, t, wheelbase=1.4)
    profile = road_profile("C", speed, length / speed, dt, seed=5)
    scale = np.abs(profile.right).max()
    assert np.abs(z[:, 0] - profile.right).max() < 1e-12 * scale
    assert np.abs(z[:, 1] - profile.left).max() < 1e-12 * scale
    assert np.abs(z_rate[:, 0] - profile.right_rate).max() < 1e-9 * np.abs(profile.right_rate).max()


def test_spatial_lines_are_the_time_lines():
    time = road_lines("F", 8.0, 12.5, 1e-3, seed=3)
    space = spatial_lines("F", 100.0, seed=3)
    assert np.array_equal(time.index, space.index)
    assert np.allclose(time.right, space.right, rtol=1e-13, atol=0)
    assert np.allclose(time.left, space.left, rtol=1e-13, atol=0)
    # and the unit-roughness road scales to a class by sqrt(Gd(n0))
    unit = spatial_lines(1.0, 100.0, seed=3)
    assert np.allclose(unit.left * np.sqrt(CLASSES["F"]), space.left, rtol=1e-13, atol=0)


def test_spatial_lines_bad_input_names_the_argument():
    with pytest.raises(ValueError, match="length"):
        spatial_lines("C", -1.0)
    with pytest.raises(ValueError, match="length"):
        spatial_lines("C", 1.0, band=(0.011, 0.5))
    with pytest.raises(ValueError, match="eq5"):
        spatial_lines("C", 100.0, eq5="typo")
