"""What a Scanner and an Arm can do: small protocols that real drivers and simulators both obey,
so the GUI and the command line cannot tell them apart."""

from __future__ import annotations

import enum
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from hardware.scanslice import ScanSlice


class DeviceState(enum.Enum):
    """What the status bar shows for each device."""

    DISCONNECTED = "disconnected"
    CONNECTED = "connected"
    BUSY = "busy"  # scanning, or running a plan
    FAULT = "fault"


@runtime_checkable
class Scanner(Protocol):
    """A rotating LiDAR assembly (LiDAR + motor), real or simulated.

    ``scan_slices`` blocks and is meant for a worker thread; it yields slices as they arrive and
    returns when one motor revolution is complete or ``stop`` is set. It raises
    ``core.errors.DeviceError`` (or a subclass) when the devices fail.
    """

    name: str

    @property
    def state(self) -> DeviceState: ...

    def connect(self) -> None: ...

    def disconnect(self) -> None: ...

    def scan_slices(self, stop: threading.Event) -> Iterator[ScanSlice]: ...


@dataclass(frozen=True)
class PlanProgress:
    """One step of a running plan, as the controller reports it."""

    plan_id: int
    state: int  # contract STATE: 0 ready, 1 moving, 2 sampling, 3 done, 4 aborted, 5 fault
    done_count: int
    count: int
    fault: int = 0
    link_lost_s: float = 0.0  # > 0: the line has not answered for this long; waited for
    link_wait_s: float = 0.0  # how long it is waited for before the plan is given up

    @property
    def link_lost(self) -> bool:
        return self.link_lost_s > 0.0


@dataclass(frozen=True)
class PlanOutcome:
    """How a plan ended: done, aborted or fault, with what was sampled."""

    plan_id: int
    state: int
    done_count: int
    count: int
    fault: int = 0
    info: dict[str, Any] = field(default_factory=dict)

    @property
    def done(self) -> bool:
        return self.state == 3


@runtime_checkable
class Arm(Protocol):
    """The sampling arm's controller link (contract register map), real or simulated."""

    name: str

    @property
    def state(self) -> DeviceState: ...

    def connect(self) -> None: ...

    def disconnect(self) -> None: ...

    def read_status(self) -> dict[str, int]: ...

    def send_plan(
        self,
        points_arm: np.ndarray,
        on_progress: Callable[[PlanProgress], None] | None = None,
        stop: threading.Event | None = None,
        depths_arm: np.ndarray | None = None,
    ) -> PlanOutcome: ...

    def abort(self) -> None: ...
