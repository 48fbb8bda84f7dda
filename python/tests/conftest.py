"""Shared fixtures of the ltlmp module's tests: the repository's folders."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(os.environ.get("LTLMP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def scenarios():
    return ROOT / "data" / "scenarios"
