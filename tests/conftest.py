"""Every test: while the window's collector holds Python's automatic garbage collection off
(truckloc_gui.gui_gc), the test thread collects the young generations after each test, so
tests that run no event loop after the window's tests still free their cycles, in this thread."""

from __future__ import annotations

import gc
import sys
from collections.abc import Iterator

import pytest


@pytest.fixture(autouse=True)
def _collect_in_the_test_thread() -> Iterator[None]:
    yield
    if "truckloc_gui.gui_gc" in sys.modules and not gc.isenabled():
        gc.collect(1)
