"""The arm link: sends a sampling plan to the controller exactly as the contract's sequence says
(ready check, write, read back and compare, start once, acknowledge, follow), keeps the heartbeat
going, and survives a bad line without ever starting a plan twice."""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from core.errors import DeviceDisconnected, DeviceError, DeviceTimeout, InputError, ProtocolError
from hardware.arm import depth_block as db
from hardware.arm import messages as msg
from hardware.arm import registers as rm
from hardware.modbus_line import LineSettings, ModbusLine
from hardware.protocols import DeviceState, PlanOutcome, PlanProgress


@dataclass
class ArmSettings:
    """The arm link's line and timing settings (station file table [arm])."""

    line: LineSettings
    heartbeat_s: float = 1.0  # HEARTBEAT write period
    poll_s: float = 0.2  # status poll period while following a plan
    ack_timeout: float = 5.0  # s for the controller to take a start command
    plan_timeout: float = 900.0  # s for a whole plan
    link_lost_timeout: float = 30.0  # s to wait for the line to come back mid-plan
    verify_attempts: int = 3  # write + read-back rounds before a mismatch is reported
    depth_block: str = db.AUTO  # "auto" probe the controller, "required", "off" never write it
    names: dict[str, str] = field(default_factory=dict)


def status_figures(regs: dict[str, int]) -> dict[str, object]:
    """The registers a status line quotes, by the names its message gives them."""
    return {
        "state": rm.STATE_NAMES.get(regs["STATE"], f"unknown({regs['STATE']})"),
        "fault": regs["FAULT"],
        "done": regs["DONE_COUNT"],
        "ack": regs["ACK_PLAN"],
        "plan": regs["PLAN_ID"],
        "count": regs["COUNT"],
    }


def status_names(regs: dict[str, int]) -> str:
    """One line for a person: state name, fault, done count, plan ids."""
    return msg.STATUS.format(**status_figures(regs))


class ArmLink:
    """The real Modbus RTU arm link (Arm protocol)."""

    def __init__(self, settings: ArmSettings, name: str = "arm") -> None:
        self.settings = settings
        self.name = name
        self.line = ModbusLine(settings.line, name="arm controller")
        self._state = DeviceState.DISCONNECTED
        self._hb_stop = threading.Event()
        self._hb_thread: threading.Thread | None = None
        self._hb_value = 0
        self.heartbeat_errors = 0
        self._abort_requested = threading.Event()
        self._depth_held: bool | None = None  # probed once per connection
        self.depth_status = ""  # what the last plan did with its depths (depth_block.SENT, ...)

    @property
    def state(self) -> DeviceState:
        return self._state

    def connect(self) -> None:
        """Open the line, check the controller speaks the contract, start the heartbeat."""
        self.line.connect()
        try:
            regs = self.line.read(rm.PROTOCOL, 1)
        except DeviceError:
            self.line.close()
            raise
        if regs[0] != rm.PROTOCOL_VERSION:
            self.line.close()
            raise ProtocolError.of(msg.M_PROTOCOL, got=regs[0], need=rm.PROTOCOL_VERSION)
        self._state = DeviceState.CONNECTED
        self._depth_held = None
        self._start_heartbeat()

    def holds_depth_block(self) -> bool:
        """Whether the controller holds the DEPTH block; asked once per connection."""
        if self._depth_held is None:
            self._depth_held = db.probe_depth_block(self.line)
        return self._depth_held

    def disconnect(self) -> None:
        self._hb_stop.set()
        if self._hb_thread is not None:
            self._hb_thread.join(timeout=2.0)
        self._hb_thread = None
        self.line.close()
        self._state = DeviceState.DISCONNECTED

    def __enter__(self) -> ArmLink:
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.disconnect()

    def _start_heartbeat(self) -> None:
        if self._hb_thread is not None and self._hb_thread.is_alive():
            return
        self._hb_stop.clear()
        self._hb_thread = threading.Thread(
            target=self._heartbeat, daemon=True, name="arm-heartbeat"
        )
        self._hb_thread.start()

    def _heartbeat(self) -> None:
        while not self._hb_stop.is_set():
            self._hb_value = (self._hb_value + 1) & 0xFFFF
            try:
                self.line.write(rm.HEARTBEAT, [self._hb_value], retry=False)
            except DeviceError:
                self.heartbeat_errors += 1
                if not self.line.connected:
                    with contextlib.suppress(DeviceError):
                        self.line.connect()
            self._hb_stop.wait(self.settings.heartbeat_s)

    def _beat_now(self) -> None:
        """One heartbeat right before a start: after a reconnect the heartbeat thread may still
        be waiting out its period, and a machine whose heartbeat is stale stops the plan."""
        self._hb_value = (self._hb_value + 1) & 0xFFFF
        self.line.write(rm.HEARTBEAT, [self._hb_value])

    def read_status(self) -> dict[str, int]:
        """Every controller and truckloc register of the map, by name."""
        head = self.line.read(0, 5)
        plan = self.line.read(rm.PLAN_ID, 4)
        return {
            "PROTOCOL": head[rm.PROTOCOL],
            "STATE": head[rm.STATE],
            "FAULT": head[rm.FAULT],
            "DONE_COUNT": head[rm.DONE_COUNT],
            "ACK_PLAN": head[rm.ACK_PLAN],
            "PLAN_ID": plan[0],
            "COUNT": plan[1],
            "COMMAND": plan[2],
            "HEARTBEAT": plan[3],
        }

    def read_points(self, count: int) -> np.ndarray:
        """The plan's points as the controller holds them, (count, 3) int millimetres."""
        return rm.words_to_mm(self.line.read(rm.POINTS, rm.POINT_WORDS * count))

    def abort(self) -> None:
        """Ask the controller to stop the running plan (COMMAND = 2); safe to repeat."""
        self._abort_requested.set()
        self.line.write(rm.COMMAND, [rm.COMMAND_ABORT])

    # ----- the plan sequence -----
    def send_plan(
        self,
        points_arm: np.ndarray,
        on_progress: Callable[[PlanProgress], None] | None = None,
        stop: threading.Event | None = None,
        depths_arm: np.ndarray | None = None,
    ) -> PlanOutcome:
        """Send one plan and follow it to done, aborted or fault (contract sequence);
        ``depths_arm`` (K, 2): surface z and depth limit z per point, arm frame, for the DEPTH
        block (left out for a plan without them)."""
        mm = self._check_points(points_arm)
        depth_mm = self._check_depths(depths_arm, mm.shape[0])
        self._abort_requested.clear()
        self.depth_status = ""
        plan_id = self._prepare(mm, depth_mm)
        try:
            self._start_once(plan_id, mm)
            outcome = self._follow(plan_id, mm, on_progress, stop)
        finally:
            self._state = DeviceState.CONNECTED if self.line.connected else DeviceState.DISCONNECTED
        outcome.info["depth_block"] = self.depth_status
        outcome.info["depth_note"] = db.note_text(self.depth_status)
        if outcome.state == rm.STATE_FAULT:
            self._state = DeviceState.FAULT
        return outcome

    def _prepare(self, mm: np.ndarray, depth_mm: np.ndarray | None = None) -> int:
        """Ready check, write and read back, one heartbeat; returns the plan id. Nothing is
        started before this returns, so a lost line is waited for (up to link_lost_timeout)
        and the whole preparation done again, as it is during a plan."""
        lost_since: float | None = None
        written = False
        while True:
            try:
                if not self.line.connected or self._state == DeviceState.DISCONNECTED:
                    self.connect()
                self._state = DeviceState.CONNECTED
                status = self._wait_ready()
                if status["STATE"] != rm.STATE_READY:
                    raise DeviceError.of(
                        msg.M_NOT_READY_WRITTEN if written else msg.M_NOT_READY,
                        **status_figures(status),
                    )
                plan_id = rm.next_plan_id(status["ACK_PLAN"])
                mode = self.settings.depth_block
                held = self.holds_depth_block() if db.needs_probe(mode, depth_mm) else None
                sent, self.depth_status = db.depths_to_send(mode, held, depth_mm)
                if sent is None:
                    sent = db.cleared_block(held, self.depth_status, mm.shape[0])
                self._state = DeviceState.BUSY
                written = True
                self._write_verified(plan_id, mm, sent)
                self._beat_now()
                return plan_id
            except (DeviceTimeout, DeviceDisconnected) as err:
                if self._state == DeviceState.BUSY:
                    self._state = DeviceState.CONNECTED
                lost_since = lost_since or time.monotonic()
                lost = time.monotonic() - lost_since
                if lost > self.settings.link_lost_timeout:
                    raise type(err).of(
                        msg.M_LOST_BEFORE_WRITTEN if written else msg.M_LOST_BEFORE_NOTHING,
                        lost=lost,
                        err=err,
                    ) from err
                time.sleep(self.settings.poll_s)
            except BaseException:
                if self._state == DeviceState.BUSY:
                    self._state = DeviceState.CONNECTED
                raise

    def _wait_ready(self) -> dict[str, int]:
        """The controller's registers once it is ready; a plan just done or aborted shows that
        state for a moment before ready, so it is waited for (up to ack_timeout)."""
        deadline = time.monotonic() + self.settings.ack_timeout
        status = self.read_status()
        while status["STATE"] in (rm.STATE_DONE, rm.STATE_ABORTED) and time.monotonic() < deadline:
            time.sleep(self.settings.poll_s)
            status = self.read_status()
        if status["STATE"] == rm.STATE_FAULT:
            self._state = DeviceState.FAULT
        return status

    @staticmethod
    def _check_points(points_arm: np.ndarray) -> np.ndarray:
        p = np.asarray(points_arm, dtype=np.float64)
        if p.ndim != 2 or p.shape[1] != 3 or not 1 <= p.shape[0] <= rm.MAX_POINTS:
            raise InputError(
                f"a plan needs 1..{rm.MAX_POINTS} points of x, y, z; got shape {p.shape}"
            )
        try:
            return rm.points_to_mm(p)
        except ValueError as err:
            raise InputError(str(err)) from err

    @staticmethod
    def _check_depths(depths_arm: np.ndarray | None, count: int) -> np.ndarray | None:
        if depths_arm is None:
            return None
        d = np.asarray(depths_arm, dtype=np.float64)
        if d.shape != (count, 2):
            raise InputError(f"a plan's depths must be {count} pairs of z; got shape {d.shape}")
        try:
            return rm.depths_to_mm(d[:, 0], d[:, 1])
        except ValueError as err:
            raise InputError(str(err)) from err

    def _write_verified(self, plan_id: int, mm: np.ndarray, depth_mm: np.ndarray | None) -> None:
        words = rm.mm_to_words(mm)
        count = mm.shape[0]
        for _attempt in range(self.settings.verify_attempts):
            self.line.write(rm.POINTS, words)
            if depth_mm is not None:
                self.line.write(rm.DEPTH, rm.mm_to_words(depth_mm))
            self.line.write(rm.PLAN_ID, [plan_id, count])
            if self._matches(plan_id, mm) and self._depths_match(depth_mm):
                return
        raise ProtocolError.of(msg.M_VERIFY, attempts=self.settings.verify_attempts, plan=plan_id)

    def _matches(self, plan_id: int, mm: np.ndarray) -> bool:
        back = self.line.read(rm.PLAN_ID, 2)
        held = self.read_points(mm.shape[0])
        return back == [plan_id, mm.shape[0]] and np.array_equal(held, mm)

    def read_depths(self, count: int) -> np.ndarray:
        """(count, 2) int mm surface z and depth limit z the controller holds (DEPTH block)."""
        return rm.words_to_depths(self.line.read(rm.DEPTH, rm.DEPTH_WORDS * count))

    def _depths_match(self, depth_mm: np.ndarray | None) -> bool:
        return depth_mm is None or np.array_equal(self.read_depths(depth_mm.shape[0]), depth_mm)

    def _start_once(self, plan_id: int, mm: np.ndarray) -> None:
        """Write COMMAND = 1 and wait for ACK_PLAN; re-issue only when the controller provably
        has not taken it (COMMAND 0, ACK_PLAN different, ready, plan still held as written).
        Registers 0..12 are read in one transaction so the decision sees one instant."""
        deadline = time.monotonic() + self.settings.ack_timeout
        issued = 0
        while True:
            issued += 1
            with contextlib.suppress(DeviceTimeout, DeviceDisconnected):
                # whether it arrived or not, the registers tell
                self.line.write(rm.COMMAND, [rm.COMMAND_START], retry=False)
            regs: list[int] | None = None
            while time.monotonic() < deadline:
                try:
                    regs = self.line.read(0, rm.COMMAND + 1)
                except (DeviceTimeout, DeviceDisconnected):
                    time.sleep(self.settings.poll_s)
                    continue
                if regs[rm.ACK_PLAN] == plan_id and regs[rm.COMMAND] == rm.COMMAND_NONE:
                    return
                if regs[rm.ACK_PLAN] != plan_id and regs[rm.COMMAND] == rm.COMMAND_NONE:
                    break  # not taken: decide below whether it is safe to ask again
                time.sleep(min(self.settings.poll_s, 0.05))
            else:
                self._give_up_start(plan_id, regs)
            assert regs is not None
            if regs[rm.STATE] != rm.STATE_READY:
                raise DeviceError.of(
                    msg.M_REFUSED,
                    plan=plan_id,
                    state=rm.STATE_NAMES.get(regs[rm.STATE], regs[rm.STATE]),
                    fault=regs[rm.FAULT],
                )
            if not self._matches(plan_id, mm):
                raise ProtocolError.of(msg.M_LOST_PLAN, plan=plan_id)
            if issued >= self.settings.verify_attempts:
                raise DeviceError.of(msg.M_NOT_TAKEN, plan=plan_id)

    def _give_up_start(self, plan_id: int, regs: list[int] | None) -> None:
        """No acknowledgement in time: say what is known, and withdraw a start still pending."""
        wait = self.settings.ack_timeout
        if regs is None:
            raise DeviceTimeout.of(msg.M_NO_ANSWER_AFTER_START, plan=plan_id, wait=wait)
        if regs[rm.ACK_PLAN] == plan_id:
            raise DeviceTimeout.of(msg.M_COMMAND_NOT_CLEARED, plan=plan_id, wait=wait)
        try:
            self.line.write(rm.COMMAND, [rm.COMMAND_ABORT])
            withdrawn = msg.M_START_WITHDRAWN
        except DeviceError:
            withdrawn = msg.M_START_NOT_WITHDRAWN
        raise DeviceTimeout.of(withdrawn, plan=plan_id, wait=wait)

    def _lost_progress(
        self, plan_id: int, state: int, done: int, count: int, lost: float
    ) -> PlanProgress:
        """A progress step that says the line is down (the last state it showed) and for how
        long, so a person waiting sees why nothing moves."""
        return PlanProgress(
            plan_id,
            state,
            done,
            count,
            link_lost_s=max(lost, 1e-3),
            link_wait_s=self.settings.link_lost_timeout,
        )

    def _follow(
        self,
        plan_id: int,
        mm: np.ndarray,
        on_progress: Callable[[PlanProgress], None] | None,
        stop: threading.Event | None,
    ) -> PlanOutcome:
        count = mm.shape[0]
        deadline = time.monotonic() + self.settings.plan_timeout
        last: tuple[int, int] | None = None
        lost_since: float | None = None
        said_lost = -1  # whole seconds of loss last reported
        state_seen = rm.STATE_MOVING
        link_errors = 0
        abort_sent = False
        done = 0
        while True:
            if stop is not None and stop.is_set() and not abort_sent:
                try:
                    self.abort()
                    abort_sent = True
                except DeviceError:
                    pass
            try:
                head = self.line.read(0, 5)
                lost_since, said_lost = None, -1
            except (DeviceTimeout, DeviceDisconnected) as err:
                link_errors += 1
                lost_since = lost_since or time.monotonic()
                lost = time.monotonic() - lost_since
                if lost > self.settings.link_lost_timeout:
                    raise DeviceDisconnected.of(
                        msg.M_LOST_DURING, plan=plan_id, done=done, count=count, err=err
                    ) from err
                if on_progress is not None and int(lost) != said_lost:
                    said_lost = int(lost)
                    last = None  # say the controller's state again once it answers
                    on_progress(self._lost_progress(plan_id, state_seen, done, count, lost))
                time.sleep(self.settings.poll_s)
                continue
            state, fault, done_now, ack = head[1], head[2], head[3], head[4]
            state_seen = state
            if ack != plan_id:
                raise DeviceError.of(
                    msg.M_RESTARTED,
                    plan=plan_id,
                    ack=ack,
                    state=rm.STATE_NAMES.get(state, state),
                    done=done,
                    count=count,
                )
            if done_now < done or done_now > count:
                raise ProtocolError.of(msg.M_DONE_COUNT, done_now=done_now, done=done, count=count)
            done = done_now
            if (state, done) != last:
                last = (state, done)
                if on_progress is not None:
                    on_progress(PlanProgress(plan_id, state, done, count, fault))
            info = {
                "points_mm": mm.tolist(),
                "link_errors": link_errors,
                "reconnects": self.line.reconnects,
                "heartbeat_errors": self.heartbeat_errors,
            }
            if state in rm.FINAL_STATES:
                return PlanOutcome(plan_id, state, done, count, fault, info)
            if state == rm.STATE_READY:
                # done/aborted already settled back to ready between two polls
                final = rm.STATE_DONE if done == count else rm.STATE_ABORTED
                return PlanOutcome(plan_id, final, done, count, fault, info)
            if time.monotonic() > deadline:
                raise DeviceTimeout.of(
                    msg.M_PLAN_TIMEOUT,
                    plan=plan_id,
                    timeout=self.settings.plan_timeout,
                    done=done,
                    count=count,
                )
            time.sleep(self.settings.poll_s)
