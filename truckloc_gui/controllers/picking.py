"""A picking session as a transaction (CloudCompare's point-list picking): numbered picks,
undo the last, move one, cancel restores what was there, apply commits."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


class PickSession:
    """Picks of 3-D points for one purpose (ROI corners, ground patch, arm marks).

    ``original`` is what the site held before the session; ``cancel`` gives it back unchanged
    and ``apply`` hands the picks to ``on_apply``. ``max_picks`` caps the list (4 for an ROI);
    ``min_picks`` is what ``apply`` needs.
    """

    def __init__(
        self,
        purpose: str,
        *,
        original: np.ndarray | None,
        min_picks: int,
        max_picks: int | None = None,
        on_apply: Callable[[np.ndarray], None] | None = None,
    ) -> None:
        self.purpose = purpose
        self.original = None if original is None else np.array(original, dtype=np.float64)
        self.min_picks = min_picks
        self.max_picks = max_picks
        self._on_apply = on_apply
        self._picks: list[np.ndarray] = []
        self.closed = False
        self.applied: np.ndarray | None = None

    @property
    def picks(self) -> np.ndarray:
        """(K, 3) picks so far, in pick order."""
        if not self._picks:
            return np.empty((0, 3))
        return np.vstack(self._picks)

    def __len__(self) -> int:
        return len(self._picks)

    @property
    def full(self) -> bool:
        return self.max_picks is not None and len(self._picks) >= self.max_picks

    @property
    def can_apply(self) -> bool:
        return not self.closed and len(self._picks) >= self.min_picks

    def add(self, point: np.ndarray) -> int:
        """Add a pick; returns its number (1-based), or 0 when the list is already full."""
        self._check_open()
        if self.full:
            return 0
        self._picks.append(np.asarray(point, dtype=np.float64).reshape(3))
        return len(self._picks)

    def undo(self) -> bool:
        """Remove the last pick; False when there was none."""
        self._check_open()
        if not self._picks:
            return False
        self._picks.pop()
        return True

    def move(self, index: int, point: np.ndarray) -> None:
        """Move pick ``index`` (0-based) to ``point`` (a dragged corner)."""
        self._check_open()
        self._picks[index] = np.asarray(point, dtype=np.float64).reshape(3)

    def cancel(self) -> np.ndarray | None:
        """Close without changing anything; returns what was there before."""
        self._check_open()
        self.closed = True
        return self.original

    def apply(self) -> np.ndarray:
        """Commit the picks; raises ValueError when too few were made."""
        self._check_open()
        if len(self._picks) < self.min_picks:
            raise ValueError(f"{self.purpose} needs at least {self.min_picks} points")
        self.closed = True
        self.applied = self.picks
        if self._on_apply is not None:
            self._on_apply(self.applied)
        return self.applied

    def _check_open(self) -> None:
        if self.closed:
            raise RuntimeError("this picking session is closed")
