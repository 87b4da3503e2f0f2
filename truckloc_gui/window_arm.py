"""What the window does when the arm link goes while a plan runs (a mixin of ``MainWindow``): the
status line counts the wait, then the panel says the truck is not fully sampled and leads to the
machine and Connect, never to Next truck."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import Slot

from core.errors import DeviceDisconnected
from hardware.arm import messages as arm_msg
from hardware.arm.depth_block import M_REQUIRED as M_DEPTH_REQUIRED
from hardware.protocols import DeviceState, PlanProgress
from truckloc_gui.controllers.flow import Step
from truckloc_gui.plan_rows import plan_heights, plan_points
from truckloc_gui.widgets.operator_panel import PLAN_CUT


def cut_mid_plan(err: BaseException) -> bool:
    """The link was lost after the plan started: the machine may still be running it."""
    return isinstance(err, DeviceDisconnected) and err.msg_id == arm_msg.M_LOST_DURING


class WindowArm:
    """Mixed into MainWindow; wired by ``_build_arm_watch``."""

    def _build_arm_watch(self) -> None:
        self.arm_ctl.link_lost.connect(self._on_arm_link_lost)
        self.arm_ctl.state_changed.connect(self._on_arm_back)
        self.arm_ctl.depth_known.connect(self._on_arm_depth_known)

    def depth_advice(self) -> str:
        """What the operator must know before Send when the controller takes no depth limits
        (asked at connect), in the UI's language; else ''."""
        if self.arm_ctl.depth_held is not False:
            return ""
        if self.arm_ctl.depth_mode == "required":
            return self.tr(
                "The station requires depth limits, but this arm controller does not take them: "
                "Send will be refused. A technician loads the controller program with depth "
                'limits, or sets [arm] depth_block = "auto" in the station file.'
            )
        return self.tr(
            "This arm controller is an older program without depth limits: how deep the probe "
            "goes is left to the controller's own logic. Have a technician load the controller "
            "program with depth limits."
        )

    def arm_lamp_suffix(self) -> str:
        return self.tr(" (no depth limits)") if self.arm_ctl.depth_held is False else ""

    @Slot(object)
    def _on_arm_depth_known(self, held: object) -> None:
        self._on_arm_state(self.arm_ctl.state)
        if held is False:
            self.statusBar().showMessage(self.depth_advice(), 30_000)
        if self.flow.step == Step.PASSED and not self.previewing:
            self.flow.go(Step.PASSED, say=self.review_line)

    def review_line(self) -> str:
        """The status line of a passed truck under review."""
        line = self.tr("Review the result, then press Send to arm.")
        advice = self.depth_advice()
        return f"{line} {advice}" if advice else line

    @Slot(object)
    def _on_arm_link_lost(self, p: PlanProgress) -> None:
        if self.flow.step != Step.SENDING:
            return
        self.operator.status_line.setText(
            self.tr(
                "Arm link lost after %d of %d points, for %d s; waiting up to %d s for it. "
                "The machine may still be running: keep clear."
            )
            % (p.done_count, p.count, round(p.link_lost_s), round(p.link_wait_s))
        )

    @Slot(object)
    def _on_plan_failed(self, err: BaseException) -> None:
        if getattr(err, "msg_id", None) == M_DEPTH_REQUIRED:  # a setting, not the link
            self.flow.go(
                Step.STOPPED,
                self.tr(
                    "Nothing was sent: this arm controller takes no depth limits and the station "
                    "requires them. A technician changes the controller program or the station "
                    "file (see the message)."
                ),
            )
            self.reporter.report(err, self.tr("Sampling arm"))
            return
        if not cut_mid_plan(err):
            self.flow.go(Step.STOPPED, self.tr("Sampling stopped: the arm link failed."))
            self.reporter.report(err, self.tr("Sampling arm"))
            return
        figures: dict[str, Any] = getattr(err, "figures", {}) or {}
        done, count = int(figures.get("done", 0)), int(figures.get("count", 0))
        self.flow.done_count = done
        self.flow.plan_cut = True
        self.flow.cut_at = (done, count)
        self.flow.go(
            Step.STOPPED,
            self.tr(
                "Plan cut after %d of %d points: the arm link was lost. Check the machine (it "
                "may still be running the plan), then press Connect."
            )
            % (done, count),
        )
        self._show_plan_cut(done, count)
        self.reporter.report(err, self.tr("Sampling arm"))

    def _show_plan_cut(self, done: int, count: int) -> None:

        result = self.flow.result
        self.operator.show_plan(plan_points(result), done, PLAN_CUT, plan_heights(result))
        self.operator.show_plan_cut(done, count)

    @Slot(object)
    def _on_arm_back(self, state: DeviceState) -> None:
        """Connect after a cut plan: say what was sampled and how to go on."""
        if state != DeviceState.CONNECTED or not self.flow.plan_cut:
            return
        self.flow.plan_cut = False
        self.flow.go(
            Step.STOPPED,
            self.tr(
                "Arm connected again. %d of the plan's points were sampled: press Locate to "
                "send the plan again, or Next truck."
            )
            % self.flow.done_count,
        )
