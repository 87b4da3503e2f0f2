"""One way for the bench scripts to run their cases: in worker processes, or in this one."""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from typing import Any


class _Serial:
    """Stands in for a process pool with one job (same map, no processes)."""

    def __enter__(self) -> _Serial:
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def map(self, fn, *iterables):  # type: ignore[no-untyped-def]
        return map(fn, *iterables)


def case_pool(jobs: int) -> Any:
    """A process pool of ``jobs`` workers, or this process alone for one job (easier to debug)."""
    return ProcessPoolExecutor(max_workers=jobs) if jobs > 1 else _Serial()
