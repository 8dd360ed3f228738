"""Shared test configuration: the ``--update-goldens`` switch for golden-file tests."""

from __future__ import annotations

import pytest


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--update-goldens",
        action="store_true",
        default=False,
        help="rewrite golden files under tests/data/golden from the current output",
    )


@pytest.fixture
def update_goldens(request: pytest.FixtureRequest) -> bool:
    return bool(request.config.getoption("--update-goldens"))


@pytest.fixture(autouse=True)
def _compiled_cache(
    tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Compiled libraries of the simulate backend go to one cache per test session, not ~/.cache
    (a test that sets LAGRANGE_CACHE_DIR itself overrides this)."""
    import os

    if "LAGRANGE_CACHE_DIR" not in os.environ:
        shared = tmp_path_factory.getbasetemp() / "lagrange-cache"
        monkeypatch.setenv("LAGRANGE_CACHE_DIR", str(shared))


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Start the tests that install into fresh virtual environments (the ``setup`` marker:
    minutes each, mostly waiting on pip) first, so that with ``-n 2`` the rest of the suite runs
    beside them instead of both workers waiting on them at the end."""
    items.sort(key=lambda item: item.get_closest_marker("setup") is None)
