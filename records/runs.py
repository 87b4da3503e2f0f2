"""The record of one located truck, in and out of the database, so a depot can show months
later where each truck was sampled and with which calibration."""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from datetime import datetime
from typing import Any

import numpy as np

# "located": a command-line run (truckloc scan, locate --record) whose result was written and
# not sent by that command.
DECISIONS = ("sent", "refused", "aborted", "located")
# Older histories filed a truck the method refused as "failed"; it reads as "refused" (the
# window's and the report's word), and a filter on "refused" finds those rows too.
LEGACY_DECISIONS = {"failed": "refused"}


def decision_of(stored: str) -> str:
    """The decision a stored row means today."""
    return LEGACY_DECISIONS.get(stored, stored)


def stored_decisions(decisions: Sequence[str]) -> list[str]:
    """The stored spellings that mean ``decisions`` (old rows included)."""
    wanted = {decision_of(d) for d in decisions}
    return sorted(wanted | {old for old, new in LEGACY_DECISIONS.items() if new in wanted})


ARM_STATUSES = ("sampled", "not_sampled", "aborted", "fault")


@dataclass(frozen=True)
class ArmPointReport:
    """What the arm reported for one sampling point of a plan (arm frame, metres)."""

    k: int
    xyz: tuple[float, float, float]
    status: str  # sampled | not_sampled | aborted | fault
    reported_at: datetime | None = None
    fault: int = 0


def arm_points_from_plan(
    points_arm: np.ndarray,
    progress: Sequence[tuple[datetime, Any]],
    outcome: Any | None,
) -> list[ArmPointReport]:
    """Per-point reports from a plan's timed PlanProgress steps and its PlanOutcome.

    ``progress`` holds ``(time, PlanProgress)`` pairs in arrival order; a point counts as
    sampled when DONE_COUNT first passed it, and the outcome's state names the rest.
    """
    pts = np.asarray(points_arm, dtype=float).reshape(-1, 3)
    done = int(outcome.done_count) if outcome is not None else 0
    state = int(outcome.state) if outcome is not None else None
    fault = int(getattr(outcome, "fault", 0) or 0) if outcome is not None else 0
    stamps = [t for t, _ in progress]
    counts = np.array([int(p.done_count) for _, p in progress], dtype=int)
    reports = []
    for k, xyz in enumerate(pts.tolist()):
        passed = np.flatnonzero(counts > k)
        at = stamps[int(passed[0])] if passed.size else None
        if k < done:
            status, f = "sampled", 0
        elif state == 4:
            status, f = "aborted", 0
        elif state == 5:
            status, f = "fault", fault
        else:
            status, f = "not_sampled", 0
        reports.append(ArmPointReport(k=k, xyz=tuple(xyz), status=status, reported_at=at, fault=f))
    return reports


@dataclass(frozen=True)
class RunSummary:
    """One row of the history table."""

    id: int
    started_at: datetime
    station: str
    operator: str
    decision: str
    ok: bool
    length: float | None
    width: float | None
    seed: int | None
    scan_kept: bool
    recording_kept: bool = False  # the scan's raw recording is kept beside it
    truck_id: str | None = None


@dataclass(frozen=True)
class RunRecord:
    """Everything the history holds about one run."""

    id: int
    started_at: datetime
    recorded_at: datetime
    station: str
    operator: str
    decision: str
    ok: bool
    error: str | None
    length: float | None
    width: float | None
    corners: np.ndarray | None  # (4,3) scanner frame
    corners_site: np.ndarray | None  # (4,2)
    sampling_points: np.ndarray | None  # (K,3) scanner frame
    sampling_points_arm: np.ndarray | None  # (K,3) arm frame
    seed: int | None
    result: dict[str, Any]
    overlay: dict[str, np.ndarray]
    levelling: dict[str, np.ndarray] | None  # rotation (3,3), translation (3,): p_site = R p + t
    site_hash: str
    site_text: str
    site_path: str | None
    scan_path: str | None
    scan_pruned: bool
    plan_id: int | None
    arm_state: int | None
    arm_points: list[ArmPointReport] = field(default_factory=list)
    recording_path: str | None = None  # the scan's raw recording (a directory), if kept
    truck_id: str | None = None  # the truck's registration or ticket number, as typed

    @property
    def quality(self) -> dict[str, Any]:
        return dict(self.result.get("quality") or {})


@dataclass(frozen=True)
class RunFilter:
    """Which runs to show: by date, dimensions, outcome, station and truck; None means any.
    ``truck_id`` matches the stored id exactly once normalized (records.truck_id)."""

    since: datetime | None = None
    until: datetime | None = None
    min_length: float | None = None
    max_length: float | None = None
    min_width: float | None = None
    max_width: float | None = None
    decisions: tuple[str, ...] | None = None
    ok: bool | None = None
    station: str | None = None
    truck_id: str | None = None


def to_json_text(value: Any) -> str | None:
    """JSON text of arrays, numbers and dicts of them; None stays None."""
    if value is None:
        return None
    return json.dumps(json_ready(value), separators=(",", ":"))


def json_ready(value: Any) -> Any:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):  # a count table's row
        return json_ready(dataclasses.asdict(value))
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Mapping):
        return {str(k): json_ready(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_ready(v) for v in value]
    return value


def array_or_none(text: str | None) -> np.ndarray | None:
    if text is None:
        return None
    value = json.loads(text)
    return None if value is None else np.asarray(value, dtype=float)
