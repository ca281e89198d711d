"""The package's names: ``bajanb.<module>`` is always that module, never a function."""

import importlib
import pathlib
import re
import types

import bajanb

PACKAGE = pathlib.Path(bajanb.__file__).parent
MODULE_STEMS = sorted(path.stem for path in PACKAGE.glob("*.py") if path.stem != "__init__")


def test_every_module_file_is_an_attribute_that_is_the_module():
    assert len(MODULE_STEMS) >= 14
    for stem in MODULE_STEMS:
        module = importlib.import_module(f"bajanb.{stem}")
        attribute = getattr(bajanb, stem)
        assert isinstance(attribute, types.ModuleType), f"bajanb.{stem} is {attribute!r}"
        assert attribute is module


def test_no_public_name_shadows_a_module():
    assert not set(bajanb.__all__) & set(MODULE_STEMS)


def test_every_public_name_exists():
    for name in bajanb.__all__:
        assert hasattr(bajanb, name), name


def test_renamed_modules_hold_their_functions():
    assert bajanb.integration.newmark_textbook is bajanb.newmark_textbook
    assert bajanb.simulation.SimulationResult is bajanb.SimulationResult
    assert bajanb.wheelhop.BumpStops is bajanb.BumpStops
    assert issubclass(bajanb.ConvergenceError, RuntimeError)


def test_only_fullcar_reads_its_private_link_table():
    for path in PACKAGE.glob("*.py"):
        if path.stem != "fullcar":
            calls = re.findall(r"(?<![A-Za-z0-9_])_links\b", path.read_text())
            assert not calls, f"{path.name} calls fullcar._links"
