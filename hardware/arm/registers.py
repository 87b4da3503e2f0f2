"""The sampling arm's Modbus register map (contract.md), shared by the link and the simulated
controller so both sides read the same table."""

from __future__ import annotations

import numpy as np

PROTOCOL = 0
STATE = 1
FAULT = 2
DONE_COUNT = 3
ACK_PLAN = 4
PLAN_ID = 10
COUNT = 11
COMMAND = 12
HEARTBEAT = 13
POINTS = 100
POINT_WORDS = 6
MAX_POINTS = 32
DEPTH = 300  # added: surface z, depth limit z of point k at 300 + 4k (a controller may ignore it)
DEPTH_WORDS = 4
REGISTER_SPAN = DEPTH + DEPTH_WORDS * MAX_POINTS  # 428 holding registers, 0..427

STATE_READY = 0
STATE_MOVING = 1
STATE_SAMPLING = 2
STATE_DONE = 3
STATE_ABORTED = 4
STATE_FAULT = 5
STATE_NAMES = {0: "ready", 1: "moving", 2: "sampling", 3: "done", 4: "aborted", 5: "fault"}
FINAL_STATES = (STATE_DONE, STATE_ABORTED, STATE_FAULT)

COMMAND_NONE = 0
COMMAND_START = 1
COMMAND_ABORT = 2

PROTOCOL_VERSION = 1
MAX_PLAN_ID = 65535
INT32_MM_LIMIT = 2**31 - 1


def next_plan_id(plan_id: int) -> int:
    """The plan id after ``plan_id``: 1..65535, wrapping past 65535 to 1 (0 is never used)."""
    return 1 if plan_id >= MAX_PLAN_ID or plan_id < 1 else plan_id + 1


def points_to_mm(points: np.ndarray) -> np.ndarray:
    """(K, 3) metres -> (K, 3) int64 millimetres, rounded; ValueError when out of int32 range."""
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"sampling points must be a (K, 3) array, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError("sampling points hold a non-finite coordinate")
    mm = np.rint(p * 1000.0)
    if np.any(np.abs(mm) > INT32_MM_LIMIT):
        raise ValueError("a sampling point lies beyond the int32 millimetre range")
    return mm.astype(np.int64)


def mm_to_words(mm: np.ndarray) -> list[int]:
    """(K, n) int millimetres -> 2nK register words, each int32 high word first."""
    u = np.asarray(mm, dtype=np.int64).reshape(-1) & 0xFFFFFFFF
    words = np.empty((u.size, 2), dtype=np.int64)
    words[:, 0] = u >> 16
    words[:, 1] = u & 0xFFFF
    return [int(w) for w in words.reshape(-1)]


def words_to_mm(words: list[int] | np.ndarray) -> np.ndarray:
    """6K register words (int32 high word first) -> (K, 3) int64 millimetres."""
    w = np.asarray(words, dtype=np.int64).reshape(-1, 2)
    u = (w[:, 0] << 16) | w[:, 1]
    s = np.where(u >= 2**31, u - 2**32, u)
    return s.reshape(-1, 3)


def depths_to_mm(surface_z: np.ndarray, depth_limit_z: np.ndarray) -> np.ndarray:
    """(K,) surface and depth-limit heights in metres -> (K, 2) int64 mm; ValueError when a
    height is not finite, out of int32 range, or the limit is not below the surface."""
    d = np.column_stack([np.asarray(surface_z, np.float64), np.asarray(depth_limit_z, np.float64)])
    if not np.all(np.isfinite(d)):
        raise ValueError("a surface or depth-limit height is not a finite number")
    if np.any(d[:, 1] >= d[:, 0]):
        raise ValueError("a depth limit is not below its grain surface")
    mm = np.rint(d * 1000.0)
    if np.any(np.abs(mm) > INT32_MM_LIMIT):
        raise ValueError("a height lies beyond the int32 millimetre range")
    return mm.astype(np.int64)


def words_to_depths(words: list[int] | np.ndarray) -> np.ndarray:
    """4K register words -> (K, 2) int64 mm: surface z, depth limit z."""
    return _words_to_int32(words).reshape(-1, 2)


def _words_to_int32(words: list[int] | np.ndarray) -> np.ndarray:
    w = np.asarray(words, dtype=np.int64).reshape(-1, 2)
    u = (w[:, 0] << 16) | w[:, 1]
    return np.where(u >= 2**31, u - 2**32, u)
