"""A simulated sampling-arm controller: a pymodbus RTU server on a serial port that honours the
contract's register map and behaves like a machine (time per point, faults, silence, restarts,
a safe stop when the heartbeat stalls), so the real arm link can be tested and tried without one."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from pymodbus.simulator import SimDevice

from hardware.arm import registers as rm
from hardware.rtu_server import RtuServerThread, model_device

if TYPE_CHECKING:
    from hardware.sim.probe_check import TruckGeometry

FAULT_HEARTBEAT_LOST = 2
FAULT_INJECTED = 7


@dataclass
class ControllerSettings:
    """How the simulated machine behaves; defaults are a slow real arm, tests speed it up."""

    seconds_per_point: float = 3.0  # travel + sampling per point
    move_fraction: float = 0.6  # share of a point's time spent moving (STATE 1), rest sampling (2)
    accept_delay: float = 0.05  # s before a COMMAND is taken
    heartbeat_timeout: float = 5.0  # s of stalled HEARTBEAT before a safe stop
    settle_seconds: float = 1.0  # s that done/aborted shows before STATE returns to ready
    boot_seconds: float = 0.5  # s of silence after a restart
    fault_hold_seconds: float | None = None  # a fault clears itself after this (None: stays)
    truck: TruckGeometry | None = None  # when set, every probe is checked against it first
    depth_block: bool = True  # False: an older map that ends before 300 (exception 2 past it)

    @property
    def register_span(self) -> int:
        """Holding registers it answers, 0..span-1; a request past them is an illegal address."""
        return rm.REGISTER_SPAN if self.depth_block else rm.DEPTH


@dataclass
class SampledPoint:
    """One point the simulated arm sampled: what a test compares with what was sent."""

    plan_id: int
    index: int
    mm: tuple[int, int, int]
    at: float
    depth_mm: tuple[int, int] | None = None  # surface z, depth limit z from the DEPTH block


@dataclass
class ProbeFault:
    """A probe the simulated arm refused to drive: which point, the code and what it met."""

    plan_id: int
    index: int
    code: int
    what: str


@dataclass
class _Plan:
    plan_id: int
    mm: list[tuple[int, int, int]]
    started: float
    stopped: bool = False
    depths: list[tuple[int, int] | None] = field(default_factory=list)


@dataclass
class ControllerModel:
    """The controller's state machine over its holding registers, advanced lazily on each access."""

    settings: ControllerSettings = field(default_factory=ControllerSettings)
    clock: Callable[[], float] = time.monotonic
    regs: list[int] = field(default_factory=lambda: [0] * (rm.REGISTER_SPAN + 1))
    starts: list[int] = field(default_factory=list)  # plan ids started, in order
    sampled: list[SampledPoint] = field(default_factory=list)
    probe_faults: list[ProbeFault] = field(default_factory=list)
    silent_until: float = 0.0
    silent: bool = False

    def __post_init__(self) -> None:
        self.lock = threading.RLock()
        self._plan: _Plan | None = None
        self._command_at: float | None = None
        self._last_heartbeat = self.clock()
        self._final_at: float | None = None
        self._fault_at: float | None = None
        self.boot()

    def boot(self) -> None:
        """Power-on state: every register 0 but PROTOCOL; any plan in progress is lost."""
        with self.lock:
            self.regs[:] = [0] * len(self.regs)
            self.regs[rm.PROTOCOL] = rm.PROTOCOL_VERSION
            self._plan = None
            self._command_at = None
            self._final_at = None
            self._fault_at = None
            self._last_heartbeat = self.clock()

    # ----- controls for tests and the technician's simulator -----
    def restart(self) -> None:
        """Power-cycle the controller: registers reset, plan lost, silent while it boots."""
        with self.lock:
            self.boot()
            self.silent_until = self.clock() + self.settings.boot_seconds

    def fault(self, code: int = FAULT_INJECTED) -> None:
        with self.lock:
            self.advance()
            self._stop_plan()
            self.regs[rm.STATE] = rm.STATE_FAULT
            self.regs[rm.FAULT] = code
            self._fault_at = self.clock()

    def clear_fault(self) -> None:
        with self.lock:
            if self.regs[rm.STATE] == rm.STATE_FAULT:
                self.regs[rm.STATE] = rm.STATE_READY
                self.regs[rm.FAULT] = 0
                self._fault_at = None

    def answering(self) -> bool:
        with self.lock:
            return not self.silent and self.clock() >= self.silent_until

    # ----- register access (called by the server) -----
    def on_write(self, address: int, values: list[int]) -> None:
        """Apply a client write (values already stored) and react to COMMAND / HEARTBEAT."""
        with self.lock:
            self.advance()
            span = range(address, address + len(values))
            if rm.HEARTBEAT in span:
                self._last_heartbeat = self.clock()
            if rm.COMMAND in span:
                command = values[rm.COMMAND - address]
                if command == rm.COMMAND_ABORT:
                    self._abort()
                elif command == rm.COMMAND_START:
                    self._command_at = self.clock()

    def advance(self) -> None:
        """Bring the registers up to the present: commands taken, points done, safe stops."""
        with self.lock:
            now = self.clock()
            if (
                self._command_at is not None
                and now - self._command_at >= self.settings.accept_delay
            ):
                # taken on the machine's own clock, not when somebody next asks
                taken_at = self._command_at + self.settings.accept_delay
                self._command_at = None
                self._take_start(taken_at)
            plan = self._plan
            if plan is not None and not plan.stopped:
                stall_at = self._last_heartbeat + self.settings.heartbeat_timeout
                self._run_plan(plan, min(now, stall_at))
                if not plan.stopped and now >= stall_at:
                    self._stop_plan()
                    self.regs[rm.STATE] = rm.STATE_FAULT
                    self.regs[rm.FAULT] = FAULT_HEARTBEAT_LOST
                    self._fault_at = now
            state = self.regs[rm.STATE]
            if (
                state in (rm.STATE_DONE, rm.STATE_ABORTED)
                and self._final_at is not None
                and now - self._final_at >= self.settings.settle_seconds
            ):
                self.regs[rm.STATE] = rm.STATE_READY
                self._final_at = None
            hold = self.settings.fault_hold_seconds
            faulted = state == rm.STATE_FAULT and self._fault_at is not None
            if faulted and hold is not None and now - self._fault_at >= hold:  # type: ignore[operator]
                self.clear_fault()

    def _take_start(self, now: float) -> None:
        regs = self.regs
        regs[rm.COMMAND] = rm.COMMAND_NONE
        plan_id, count = regs[rm.PLAN_ID], regs[rm.COUNT]
        if regs[rm.STATE] != rm.STATE_READY or plan_id == 0 or plan_id == regs[rm.ACK_PLAN]:
            return  # not ready, or this plan was already taken: never start it twice
        if not 1 <= count <= rm.MAX_POINTS:
            return
        words = regs[rm.POINTS : rm.POINTS + rm.POINT_WORDS * count]
        mm = [tuple(int(v) for v in row) for row in rm.words_to_mm(words)]
        depths: list[tuple[int, int] | None] = [None] * count
        if self.settings.depth_block:
            block = regs[rm.DEPTH : rm.DEPTH + rm.DEPTH_WORDS * count]
            depths = [
                None if (s == 0 and d == 0) else (int(s), int(d))  # all zero: a plan without them
                for s, d in rm.words_to_depths(block)
            ]
        self._plan = _Plan(plan_id=plan_id, mm=mm, started=now, depths=depths)  # type: ignore[arg-type]
        self.starts.append(plan_id)
        regs[rm.ACK_PLAN] = plan_id
        regs[rm.DONE_COUNT] = 0
        regs[rm.STATE] = rm.STATE_MOVING

    def _run_plan(self, plan: _Plan, now: float) -> None:
        per = self.settings.seconds_per_point
        elapsed = max(0.0, now - plan.started)
        done = min(len(plan.mm), int(elapsed // per) if per > 0 else len(plan.mm))
        for k in range(self.regs[rm.DONE_COUNT], done):
            code = self._probe_fault(plan, k)
            if code:
                plan.stopped = True
                self.regs[rm.DONE_COUNT] = k
                self.regs[rm.STATE] = rm.STATE_FAULT
                self.regs[rm.FAULT] = code
                self._fault_at = now
                return
            self.sampled.append(
                SampledPoint(
                    plan.plan_id, k, plan.mm[k], plan.started + (k + 1) * per, plan.depths[k]
                )
            )
        self.regs[rm.DONE_COUNT] = done
        if done >= len(plan.mm):
            plan.stopped = True
            self.regs[rm.STATE] = rm.STATE_DONE
            self._final_at = now
            return
        into = elapsed - done * per
        moving = into < per * self.settings.move_fraction
        self.regs[rm.STATE] = rm.STATE_MOVING if moving else rm.STATE_SAMPLING

    def _probe_fault(self, plan: _Plan, k: int) -> int:
        """The truck check of point k before the probe goes down: 0, or the fault's code."""
        truck = self.settings.truck
        if truck is None:
            return 0
        x, y, _z = (v / 1000.0 for v in plan.mm[k])
        depth = plan.depths[k]
        code, what = truck.check(x, y, None if depth is None else depth[1] / 1000.0)
        if code:
            self.probe_faults.append(ProbeFault(plan.plan_id, k, code, what))
        return code

    def _stop_plan(self) -> None:
        if self._plan is not None:
            self._plan.stopped = True

    def _abort(self) -> None:
        self.regs[rm.COMMAND] = rm.COMMAND_NONE
        self._command_at = None
        if self._plan is not None and not self._plan.stopped:
            self._stop_plan()
            self.regs[rm.STATE] = rm.STATE_ABORTED
            self._final_at = self.clock()


class SimController:
    """The simulated controller served over a real serial port (a pty end, or a device path)."""

    def __init__(
        self,
        port: str,
        *,
        baudrate: int = 19200,
        parity: str = "N",
        bytesize: int = 8,
        stopbits: int = 1,
        unit: int = 1,
        settings: ControllerSettings | None = None,
    ) -> None:
        self.port = port
        self.unit = unit
        self.model = ControllerModel(settings or ControllerSettings())
        self._server = RtuServerThread(
            self._device,
            port,
            baudrate=baudrate,
            parity=parity,
            bytesize=bytesize,
            stopbits=stopbits,
            trace_packet=self._trace,
        )

    def _device(self) -> SimDevice:
        return model_device(self.model, self.unit, self.model.settings.register_span)

    def _trace(self, sending: bool, data: bytes) -> bytes:
        return data if self.model.answering() else b""

    def start(self) -> SimController:
        """Serve in a background thread; returns once the port is open."""
        self._server.start()
        return self

    def stop(self) -> None:
        self._server.stop()

    def __enter__(self) -> SimController:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()
