"""Whether the controller holds the DEPTH block (registers 300 + 4k ..), and what a plan sends
without it: an older controller whose map ends before 300 still works, as the contract says,
unless the station requires the block ([arm] depth_block)."""

from __future__ import annotations

import logging

import numpy as np

from core.errors import DeviceError
from core.reasons import REASONS, register
from hardware.arm import registers as rm
from hardware.modbus_line import ILLEGAL_DATA_ADDRESS, ModbusLine, RefusedRequestError

log = logging.getLogger("truckloc.arm")
log.addHandler(logging.NullHandler())  # a program that keeps a log configures it (the window)

AUTO, REQUIRED, OFF = "auto", "required", "off"

# what a plan did with its depths: PlanOutcome.info["depth_block"]
SENT = "sent"  # written and read back with the points
NOT_HELD = "not held"  # the controller has no DEPTH block: the plan went without it
SENT_OFF = "off"  # [arm] depth_block = "off": never written
NO_DEPTHS = "none"  # the result has no depths (made before them)

_SPAN = f"registers {rm.DEPTH}..{rm.DEPTH + rm.DEPTH_WORDS - 1} answer 'illegal data address'"
M_NOT_HELD = register(
    "arm_depth_not_held",
    f"arm controller does not take the DEPTH block ({_SPAN}): depth limits are not sent; "
    "the controller's own depth logic applies",
)
M_REQUIRED = register(
    "arm_depth_required",
    f"arm controller does not take the DEPTH block ({_SPAN}) and [arm] depth_block is "
    '"required": nothing was sent; load the controller program with the DEPTH block '
    '(docs/contract.md) or set depth_block = "auto"',
)
M_OFF = register(
    "arm_depth_off",
    'depth limits are not sent ([arm] depth_block = "off"); the controller\'s own depth logic '
    "applies",
)
NOTES = {NOT_HELD: M_NOT_HELD, SENT_OFF: M_OFF}  # the outcomes a person is told about


def probe_depth_block(line: ModbusLine) -> bool:
    """True when the controller answers a read of DEPTH 0; False when it answers it with
    'illegal data address' (its map ends before the block). Any other failure is raised."""
    try:
        line.read(rm.DEPTH, rm.DEPTH_WORDS)
    except RefusedRequestError as err:
        if err.code == ILLEGAL_DATA_ADDRESS:
            return False
        raise
    return True


def depths_to_send(
    mode: str, held: bool | None, depth_mm: np.ndarray | None
) -> tuple[np.ndarray | None, str]:
    """The DEPTH block a plan writes (None for none) and what became of it; ``held`` is the
    probe's answer (None when it was not needed). DeviceError when the block is required and
    the controller lacks it."""
    if mode == OFF:
        return None, SENT_OFF
    if held is False and mode == REQUIRED:
        raise DeviceError.of(M_REQUIRED)
    if depth_mm is None:
        return None, NO_DEPTHS
    if held is False:
        log.warning("%s", note_text(NOT_HELD))
        return None, NOT_HELD
    return depth_mm, SENT


def needs_probe(mode: str, depth_mm: np.ndarray | None) -> bool:
    """Whether the plan must know if the controller holds the block before it is written: a
    plan without depths must too, to clear the last plan's (``cleared_block``)."""
    return mode in (REQUIRED, AUTO)


def cleared_block(held: bool | None, status: str, count: int) -> np.ndarray | None:
    """All zeros for a plan that goes without depths to a controller that holds the block
    (zero is 'no limit', the contract's): its registers outlive a plan, and the last truck's
    limits must never stand for this one's points. None when nothing is to be written."""
    if held and status == NO_DEPTHS:
        return np.zeros((count, 2), dtype=np.int64)
    return None


def note_text(status: str) -> str:
    """The English sentence for a plan's depth status a person is told about ('' for none)."""
    msg = NOTES.get(status)
    return REASONS[msg] if msg else ""
