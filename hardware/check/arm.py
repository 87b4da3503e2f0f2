"""The arm controller on its own: PROTOCOL, STATE and FAULT read, a heartbeat written and read
back, and whether it holds the DEPTH block. No plan is written or started."""

from __future__ import annotations

import contextlib

from core.errors import DeviceError, ProtocolError
from hardware.arm import depth_block as db
from hardware.arm import registers as rm
from hardware.arm.link import ArmLink
from hardware.check.report import CheckStep, failed, passed, skipped
from hardware.station_settings import Station

DEV = "arm"
NAMES = ("protocol", "state and fault", "heartbeat", "depth block")


def check_arm(station: Station) -> list[CheckStep]:
    from hardware.factory import open_arm

    a = station.arm
    where = f"{a.port} (unit {a.unit}, {a.baud} baud, parity {a.parity})"
    link = open_arm(station)
    try:
        try:
            link.connect()  # reads PROTOCOL; the heartbeat thread starts
        except ProtocolError as err:
            return [
                failed(
                    DEV,
                    "protocol",
                    str(err),
                    "the controller's program does not follow truckloc's register map "
                    "(docs/contract.md): ask the machine's integrator",
                ),
                *[skipped(DEV, n, "wrong protocol") for n in NAMES[1:]],
            ]
        except DeviceError as err:
            return [
                failed(
                    DEV,
                    "protocol",
                    f"no answer on {where}: {err}",
                    "check the cable and adapter, [arm] port, baud, parity and unit "
                    "against the controller's serial settings, and that it is powered",
                ),
                *[skipped(DEV, n, "no answer") for n in NAMES[1:]],
            ]
        steps = [passed(DEV, "protocol", f"PROTOCOL = {rm.PROTOCOL_VERSION} on {where}")]
        regs = link.read_status()
        state = rm.STATE_NAMES.get(regs["STATE"], f"unknown ({regs['STATE']})")
        figure = f"STATE {regs['STATE']} ({state}), FAULT {regs['FAULT']}"
        if regs["FAULT"] != 0 or regs["STATE"] == rm.STATE_FAULT:
            steps.append(
                failed(
                    DEV,
                    "state and fault",
                    figure,
                    "clear the fault on the machine (its panel says why) before a plan is sent",
                )
            )
        elif regs["STATE"] not in (rm.STATE_READY, rm.STATE_DONE, rm.STATE_ABORTED):
            steps.append(
                failed(
                    DEV,
                    "state and fault",
                    figure,
                    "the machine is busy with a plan: wait until it is ready",
                )
            )
        else:
            steps.append(passed(DEV, "state and fault", figure))
        value = back = 0
        for _ in range(3):  # the link's heartbeat thread may beat in between: try again
            value = (regs["HEARTBEAT"] + 1000 + 7 * _) & 0xFFFF or 1
            link.line.write(rm.HEARTBEAT, [value])
            back = link.line.read(rm.HEARTBEAT, 1)[0]
            if back == value:
                break
        figure = f"HEARTBEAT written {value}, read back {back}"
        if back != value:
            steps.append(
                failed(
                    DEV,
                    "heartbeat",
                    figure,
                    "the controller does not keep register 13: check its map",
                )
            )
        else:
            steps.append(passed(DEV, "heartbeat", figure))
        steps.append(_depth_step(link, a.depth_block))
        return steps
    except DeviceError as err:
        return [failed(DEV, "state and fault", str(err), "check the line and try again")]
    finally:
        with contextlib.suppress(Exception):
            link.disconnect()


def _depth_step(link: ArmLink, mode: str) -> CheckStep:
    """Whether plans carry their depth limits: the DEPTH block probed as a plan would."""
    span = f"registers {rm.DEPTH}..{rm.DEPTH + rm.DEPTH_WORDS - 1}"
    if mode == db.OFF:
        return skipped(DEV, "depth block", db.note_text(db.SENT_OFF))
    if link.holds_depth_block():
        return passed(DEV, "depth block", f"{span} answer: depth limits are sent with each plan")
    if mode == db.REQUIRED:
        return failed(
            DEV,
            "depth block",
            f"{span} answer 'illegal data address' and [arm] depth_block is \"required\"",
            "load the controller program with the DEPTH block (docs/contract.md), or set "
            '[arm] depth_block = "auto" to send plans without depth limits',
        )
    return passed(DEV, "depth block", db.note_text(db.NOT_HELD))
