"""The operator's flow, one step at a time: Scan -> Locate -> review -> Send -> follow -> Next.
The step decides which single action is allowed; the checks live here, not only in the buttons."""

from __future__ import annotations

import enum
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QObject, Signal

from truckloc_gui.controllers.arm import RefusedPlanError


class Step(enum.Enum):
    READY = "ready"  # waiting for a truck: scan (or open a recorded scan)
    SCANNING = "scanning"
    SCANNED = "scanned"  # a cloud is there: locate
    LOCATING = "locating"
    PASSED = "passed"  # review: send to the arm
    REFUSED = "refused"  # review: cannot be sent; rescan or next truck
    SENDING = "sending"  # the arm is sampling
    DONE = "done"  # every point sampled: next truck
    STOPPED = "stopped"  # a step was aborted or failed: next truck or retry


ACTIONS: dict[Step, frozenset[str]] = {
    Step.READY: frozenset({"scan", "open"}),
    Step.SCANNING: frozenset({"abort"}),
    Step.SCANNED: frozenset({"locate", "scan", "open", "save", "next"}),
    Step.LOCATING: frozenset({"abort"}),
    Step.PASSED: frozenset({"send", "save", "next", "locate"}),
    Step.REFUSED: frozenset({"scan", "save", "next", "locate", "open"}),
    Step.SENDING: frozenset({"abort"}),
    Step.DONE: frozenset({"next", "save"}),
    Step.STOPPED: frozenset({"scan", "open", "next", "locate", "save"}),
}

PRIMARY: dict[Step, str] = {
    Step.READY: "scan",
    Step.SCANNED: "locate",
    Step.PASSED: "send",
    Step.REFUSED: "next",
    Step.DONE: "next",
    Step.STOPPED: "next",
}


class OperatorFlow(QObject):
    """State of the truck at hand: its cloud, its result, the arm's progress."""

    changed = Signal(object)  # Step

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.step = Step.READY
        self.cloud: Any = None
        self.result: Any = None
        self.done_count = 0
        self.message = ""
        self.plan_cut = False  # the arm link was lost mid-plan: check the machine, Connect
        self.cut_at: tuple[int, int] | None = None  # (done, count) of the plan cut on this result
        self.truck_id: str | None = None  # typed by the operator before Scan / Locate
        self.say: Callable[[], str] | None = None  # says ``message`` again in a new language
        self.needs_technician = False  # stopped on the site (the ROI misses the scan)

    def allowed(self, action: str) -> bool:
        if action == "locate" and self.cloud is None:
            return False
        if action == "save" and self.cloud is None:
            return False
        return action in ACTIONS[self.step]

    def primary(self) -> str | None:
        if self.plan_cut and self.step == Step.STOPPED:
            return "connect"
        if self.needs_technician and self.step == Step.STOPPED:
            return None  # no operator button cures it: a technician sets the site
        return PRIMARY.get(self.step)

    def require(self, action: str) -> None:
        if not self.allowed(action):
            raise RuntimeError(f"'{action}' is not allowed while {self.step.value}")

    def go(self, step: Step, message: str = "", say: Callable[[], str] | None = None) -> None:
        """Enter ``step`` with its status line; ``say`` (when given) makes the line, now and
        again after a language switch (a line put together from parts)."""
        if step != Step.STOPPED:
            self.plan_cut = False
            self.needs_technician = False
        self.step = step
        self.say = say
        self.message = say() if say is not None else message
        self.changed.emit(step)

    def set_cloud(self, cloud: Any) -> None:
        self.cloud = cloud
        self.result = None
        self.cut_at = None
        self.done_count = 0
        self.go(Step.SCANNED)

    def set_result(self, result: Any) -> None:
        self.result = result
        self.cut_at = None
        self.go(Step.PASSED if getattr(result, "ok", False) else Step.REFUSED)

    def check_sendable(self) -> Any:
        """The result to send; raises RefusedPlanError for a refused or missing result."""
        if self.step != Step.PASSED or self.result is None or not self.result.ok:
            raise RefusedPlanError("a refused result cannot be sent to the arm")
        return self.result

    def next_truck(self) -> None:
        self.cloud = None
        self.result = None
        self.done_count = 0
        self.truck_id = None
        self.plan_cut = False
        self.cut_at = None
        self.go(Step.READY)
