"""The sampling arm: connect, send one approved plan in a worker and follow it point by point,
abort at any time; a plan is sent only from a passed result (checked here, not just in the UI)."""

from __future__ import annotations

import contextlib
import logging
import threading
from typing import Any

import numpy as np
from PySide6.QtCore import QObject, QTimer, Signal, Slot

from core.errors import DeviceDisconnected, DeviceError, InputError
from hardware.arm.depth_block import M_REQUIRED, NOTES, OFF
from hardware.protocols import Arm, DeviceState, PlanOutcome, PlanProgress
from truckloc_gui.controllers.device import DeviceController
from truckloc_gui.controllers.jobs import Job
from truckloc_gui.i18n import translate_message

log = logging.getLogger("truckloc_gui")


def depth_note(outcome: PlanOutcome) -> str:
    """' ' and what became of the plan's depth limits when a person must know (sent without
    them: an older controller, or [arm] depth_block = "off"), in the UI's language; else ''."""
    msg = NOTES.get(str(outcome.info.get("depth_block", "")))
    if msg is None:
        return ""
    return " " + translate_message(msg, {}, str(outcome.info.get("depth_note", "")))


class RefusedPlanError(InputError):
    """A refused (or missing) result can never be sent to the arm."""


class ArmController(DeviceController):
    progress = Signal(object)  # PlanProgress
    finished = Signal(object)  # PlanOutcome
    failed = Signal(object)  # exception while a plan was being sent or followed
    link_lost = Signal(object)  # PlanProgress with link_lost_s > 0: the line is waited for
    depth_known = Signal(object)  # bool: the controller holds the DEPTH block (asked at connect)

    kind = "arm"
    idle_poll_ms = 2000  # status registers read this often while connected and idle

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.arm: Arm | None = None
        self._plan_job: Job | None = None
        self._poll_job: Job | None = None
        self.depth_held: bool | None = None  # None until asked after a connect
        self._stop: threading.Event | None = None
        self._poll_timer = QTimer(self)
        self._poll_timer.timeout.connect(self._poll_idle)
        self._poll_timer.start(self.idle_poll_ms)

    @property
    def device(self) -> Arm | None:
        return self.arm

    @property
    def sending(self) -> bool:
        return self._plan_job is not None

    @property
    def depth_mode(self) -> str | None:
        """The station's [arm] depth_block ("auto", "required", "off"), None for no arm."""
        settings = getattr(self.arm, "settings", None)
        return getattr(settings, "depth_block", None)

    def set_arm(self, arm: Arm | None) -> None:
        self.arm = arm
        self.depth_held = None
        self._set_state(DeviceState.DISCONNECTED)
        if not self._poll_timer.isActive():  # stopped by shutdown when a station is reopened
            self._poll_timer.start(self.idle_poll_ms)

    def send(self, result: Any) -> None:
        """Send ``result``'s arm-frame sampling points; refuses anything but a passed result."""
        if result is None or not getattr(result, "ok", False):
            raise RefusedPlanError("a refused result cannot be sent to the arm")
        points = getattr(result, "sampling_points_arm", None)
        if points is None:
            raise RefusedPlanError(
                "the site has no arm transform; a technician must calibrate the arm first"
            )
        if self.arm is None:
            raise DeviceDisconnected("no sampling arm is configured")
        if self._plan_job is not None:
            return
        arm = self.arm
        pts = np.array(points, dtype=np.float64)
        surface = getattr(result, "sampling_surface_arm", None)
        limit = getattr(result, "sampling_depth_limit_arm", None)
        depths = None
        if surface is not None and limit is not None:
            depths = np.column_stack([np.asarray(surface)[:, 2], np.asarray(limit)[:, 2]])
        stop = threading.Event()
        self._stop = stop

        def work(report: Any) -> PlanOutcome:
            if arm.state != DeviceState.CONNECTED:
                arm.connect()
            return arm.send_plan(pts, report, stop, depths_arm=depths)

        job = Job("arm-plan", work, stop)
        job.progress.connect(self._on_progress)
        job.done.connect(self._on_done)
        job.error.connect(self._on_error)
        self._plan_job = job
        self._set_state(DeviceState.BUSY)
        self._jobs.start(job)

    def abort(self) -> None:
        """Stop the plan: the worker stops following and the controller is told to abort."""
        if self._stop is not None:
            self._stop.set()
        if self.arm is not None and self._plan_job is not None:
            arm = self.arm
            self._jobs.start(Job("arm-abort", lambda report: arm.abort()))

    def _set_state(self, state: DeviceState) -> None:
        if state == DeviceState.DISCONNECTED:
            self.depth_held = None
        super()._set_state(state)
        if state == DeviceState.CONNECTED and self.depth_held is None:
            self._ask_depth_block()

    def _ask_depth_block(self) -> None:
        """Whether the controller takes depth limits, asked once per connection in a worker,
        so the operator is told before a plan goes down without them."""
        arm = self.arm
        ask = getattr(arm, "holds_depth_block", None)
        if ask is None or self.depth_mode == OFF or self.sending:
            return
        job = Job("arm-depth-block", lambda report: ask())
        job.done.connect(self._on_depth_known)
        job.error.connect(lambda err: log.warning("arm DEPTH block probe: %s", err))
        self._jobs.start(job)

    @Slot(object)
    def _on_depth_known(self, held: object) -> None:
        if self.state in (DeviceState.CONNECTED, DeviceState.BUSY):
            self.depth_held = bool(held)
            self.depth_known.emit(self.depth_held)

    @Slot()
    def _poll_idle(self) -> None:
        """A controller gone while nothing runs shows as disconnected within a few seconds,
        not at the next Send; the read runs in a worker, never on the UI thread."""
        arm = self.arm
        if arm is None or self.state != DeviceState.CONNECTED or self.sending:
            return
        if self._poll_job is not None or self._jobs.busy:
            return
        job = Job("arm-poll", lambda report: arm.read_status())
        job.done.connect(self._on_poll_done)
        job.error.connect(self._on_poll_error)
        self._poll_job = job
        self._jobs.start(job)

    @Slot(object)
    def _on_poll_done(self, _regs: object) -> None:
        self._poll_job = None

    @Slot(object)
    def _on_poll_error(self, err: object) -> None:
        self._poll_job = None
        if (
            isinstance(err, DeviceError)
            and not self.sending
            and self.state == DeviceState.CONNECTED
        ):
            log.warning("arm status poll: %s", err)
            self._set_state(DeviceState.DISCONNECTED)

    @Slot(object)
    def _on_progress(self, p: object) -> None:
        if isinstance(p, PlanProgress):
            (self.link_lost if p.link_lost else self.progress).emit(p)

    @Slot(object)
    def _on_done(self, outcome: object) -> None:
        self._plan_job = None
        self._stop = None
        if isinstance(outcome, PlanOutcome):
            if outcome.info.get("depth_note"):  # the log file keeps it, in English
                log.warning("plan %d: %s", outcome.plan_id, outcome.info["depth_note"])
            self._set_state(DeviceState.FAULT if outcome.state == 5 else DeviceState.CONNECTED)
            self.finished.emit(outcome)

    @Slot(object)
    def _on_error(self, err: object) -> None:
        self._plan_job = None
        self._stop = None
        if isinstance(err, DeviceDisconnected):
            self._set_state(DeviceState.DISCONNECTED)
        elif isinstance(err, DeviceError) and err.msg_id == M_REQUIRED:
            self._set_state(DeviceState.CONNECTED)  # the link is sound; a setting refused it
        elif isinstance(err, DeviceError):
            self._set_state(DeviceState.FAULT)
        self.failed.emit(err)

    def shutdown(self) -> None:
        self._poll_timer.stop()
        self.abort()
        self._jobs.shutdown()
        self._plan_job = None
        if self.arm is not None:
            with contextlib.suppress(Exception):  # a dead link must not stop closing
                self.arm.disconnect()
