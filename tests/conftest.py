"""Shared test fixtures (the published reference values of MODEL.md are in refdata.py)."""

import pytest
from refdata import DATA


@pytest.fixture
def data_dir():
    return DATA
