import sys
from pathlib import Path

import pytest

from verify.core.laurent import Laurent

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))


@pytest.fixture
def dd4():
    """Dubuc-Deslauriers 4-point: textbook mask (-1, 0, 9, 16, 9, 0, -1)/16."""
    return Laurent.from_coeffs([-1, 0, 9, 16, 9, 0, -1], -3) / 16


@pytest.fixture
def chaikin():
    return Laurent.from_coeffs([1, 3, 3, 1], -2) / 4


@pytest.fixture
def ko_mask():
    """Table 1 of Ko, Lee, Yoon (2007), hand-checked against eq. (3)."""
    return Laurent.from_coeffs([-35, -81, -55, 231, 729, 1155, 1155, 729, 231, -55, -81, -35], -6) / 1296


def pytest_addoption(parser):
    parser.addoption("--update-golden", action="store_true",
                     help="rewrite the golden files of the rendered reports")


@pytest.fixture
def update_golden(request):
    return request.config.getoption("--update-golden")


# Reproducible property tests: the same examples on every run and in CI.
from hypothesis import settings as _hypothesis_settings  # noqa: E402

_hypothesis_settings.register_profile("repeatable", derandomize=True, deadline=None)
# `make fuzz`: many random examples for tests/core/test_fuzz.py (HYPOTHESIS_PROFILE=fuzz)
_hypothesis_settings.register_profile("fuzz", max_examples=5000, deadline=None)
import os as _os  # noqa: E402

_hypothesis_settings.load_profile(_os.environ.get("HYPOTHESIS_PROFILE", "repeatable"))
