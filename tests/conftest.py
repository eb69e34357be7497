"""Shared pytest configuration: the `--update-golden` flag regenerates golden output files."""

from __future__ import annotations

import os
import tempfile

import pytest
from hypothesis import settings

# No per-example deadline (shared machines are noisy), and in CI the same examples every run, so
# that a red build always means a real failure that the next run reproduces.
settings.register_profile("vnav", deadline=None, derandomize=bool(os.environ.get("CI")))
settings.load_profile("vnav")

# The tests' own PDB cache (vnav_cli/pdb/cache.py), so that a test run never writes to ~/.cache.
os.environ.setdefault("VNAV_CACHE_DIR", tempfile.mkdtemp(prefix="vnav-test-cache-"))


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--update-golden",
        action="store_true",
        default=False,
        help="rewrite tests/golden/ from the current output instead of comparing with it",
    )


@pytest.fixture
def update_golden(request: pytest.FixtureRequest) -> bool:
    return bool(request.config.getoption("--update-golden"))
