"""Display decimation: what the view draws is a budgeted subset, while the method keeps every
point. Pure numpy, so it is cheap to test and never touches VTK."""

from __future__ import annotations

import math

import numpy as np

CHUNK_POINTS = 20_000  # one actor per chunk: old chunks are never re-uploaded
FOCUS_SHARE = 0.8  # of the live budget, for points over the parking area


def stride_decimate(n: int, budget: int) -> slice:
    """A stride slice keeping at most ``budget`` of ``n`` points (stride is ~55 ms on 12 M points,
    a voxel grid would take seconds)."""
    return slice(None, None, max(1, math.ceil(n / max(budget, 1))))


class LiveCloud:
    """The growing cloud of a scan in progress, decimated to about ``budget`` points in all.

    Points go into preallocated float32 chunks; ``append`` returns the chunk numbers that changed,
    which the view redraws on its render timer. The stride is chosen from the first batch's
    ``progress`` (fraction of the scan it completes), so the whole scan fits the budget.
    """

    def __init__(
        self,
        budget: int,
        chunk_points: int = CHUNK_POINTS,
        focus: tuple[float, float, float, float] | None = None,
    ) -> None:
        self.budget = budget
        self.chunk_points = chunk_points
        self.focus = focus  # (xmin, xmax, ymin, ymax): the parking area gets most of the budget
        self.stride: int | None = None
        self.stride_far: int | None = None
        self._phase = 0
        self._phase_far = 0
        self._xyz: list[np.ndarray] = []
        self._inten: list[np.ndarray] = []
        self._fill: list[int] = []
        self.received = 0

    @property
    def count(self) -> int:
        return sum(self._fill)

    def _new_chunk(self) -> None:
        self._xyz.append(np.zeros((self.chunk_points, 3), np.float32))
        self._inten.append(np.zeros(self.chunk_points, np.float32))
        self._fill.append(0)

    def append(self, xyz: np.ndarray, intensity: np.ndarray, progress: float) -> list[int]:
        m = len(xyz)
        if m == 0:
            return []
        xyz = np.asarray(xyz, np.float32)
        near = self._in_focus(xyz)
        near_idx = np.flatnonzero(near)
        far_idx = np.flatnonzero(~near)
        if self.stride is None:
            scale = 1.0 / max(progress, 1e-3)
            share = FOCUS_SHARE if self.focus is not None else 1.0
            self.stride = max(1, math.ceil(len(near_idx) * scale / (share * self.budget)))
            self.stride_far = max(
                1, math.ceil(len(far_idx) * scale / ((1.01 - share) * self.budget))
            )
        assert self.stride_far is not None
        take_near = near_idx[(-self._phase) % self.stride :: self.stride]
        take_far = far_idx[(-self._phase_far) % self.stride_far :: self.stride_far]
        self._phase = (self._phase + len(near_idx)) % self.stride
        self._phase_far = (self._phase_far + len(far_idx)) % self.stride_far
        take = np.sort(np.concatenate([take_near, take_far]))
        self.received += m
        sel_xyz = xyz[take]
        sel_int = np.asarray(intensity, np.float32)[take]
        changed: list[int] = []
        start = 0
        while start < len(sel_xyz):
            if not self._fill or self._fill[-1] == self.chunk_points:
                self._new_chunk()
            k = len(self._fill) - 1
            room = self.chunk_points - self._fill[k]
            n = min(room, len(sel_xyz) - start)
            f = self._fill[k]
            self._xyz[k][f : f + n] = sel_xyz[start : start + n]
            self._inten[k][f : f + n] = sel_int[start : start + n]
            self._fill[k] = f + n
            start += n
            changed.append(k)
        return changed

    def _in_focus(self, xyz: np.ndarray) -> np.ndarray:
        if self.focus is None:
            return np.ones(len(xyz), bool)
        x0, x1, y0, y1 = self.focus
        return (xyz[:, 0] >= x0) & (xyz[:, 0] <= x1) & (xyz[:, 1] >= y0) & (xyz[:, 1] <= y1)

    @property
    def chunks(self) -> int:
        return len(self._fill)

    def buffers(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """The whole preallocated buffers of chunk ``k`` (for VTK to share, no copy)."""
        return self._xyz[k], self._inten[k]

    def chunk(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Views (no copy) of chunk ``k``'s filled part."""
        f = self._fill[k]
        return self._xyz[k][:f], self._inten[k][:f]

    def all_points(self) -> np.ndarray:
        if not self._fill:
            return np.empty((0, 3), np.float32)
        return np.concatenate([x[:f] for x, f in zip(self._xyz, self._fill, strict=True)])
