"""Shared test fixtures: the paper's class-H case, built once per duration and step."""

from __future__ import annotations

import functools
import pathlib
from dataclasses import dataclass

import numpy as np
import pytest

from bajanb import BAJA, matrices, road_forces
from bajanb.road import RoadProfile, road_profile, wheel_inputs


@dataclass(frozen=True)
class RoadCase:
    """A road profile and the Table 2 car's Eq. 7 on it (arrays read-only)."""

    profile: RoadProfile
    z: np.ndarray
    z_rate: np.ndarray
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    F: np.ndarray


@functools.lru_cache(maxsize=8)
def _class_h(duration, dt):
    profile = road_profile("H", 10.0, duration, dt, seed=0)
    z, z_rate = wheel_inputs(profile, BAJA.wheelbase)
    M, C, K = matrices()
    F = road_forces(BAJA, z, z_rate)
    for array in (z, z_rate, M, C, K, F):
        array.setflags(write=False)  # shared between tests: nobody may change it
    return RoadCase(profile, z, z_rate, M, C, K, F)


@pytest.fixture(scope="session")
def class_h():
    """``class_h(duration=20.0, dt=1e-3)``: the paper's case, class H at 10 m/s, seed 0."""

    def build(duration=20.0, dt=1e-3):
        return _class_h(float(duration), float(dt))

    return build


BROWSER_TESTS = pathlib.Path(__file__).parent / "browser"


def pytest_collection_modifyitems(items):
    """Every test in tests/browser drives a real JupyterLab in Chromium: marked ``browser``."""
    for item in items:
        if BROWSER_TESTS in pathlib.Path(str(item.fspath)).parents:
            item.add_marker(pytest.mark.browser)
