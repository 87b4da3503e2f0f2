"""Build the arm link from the station's settings: the real link on a serial port, or the real
link wired to the simulated controller over a pty pair (port "sim")."""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

from hardware.arm.link import ArmLink, ArmSettings
from hardware.modbus_line import LineSettings

if TYPE_CHECKING:
    from hardware.sim.controller import SimController
    from hardware.station_settings import ArmStationSettings, SimSettings


def arm_settings(arm: ArmStationSettings) -> ArmSettings:
    """The link's settings from the station's [arm] table."""
    line = LineSettings(
        port=arm.port,
        baudrate=arm.baud,
        parity=arm.parity,
        bytesize=arm.bytesize,
        stopbits=arm.stopbits,
        unit=arm.unit,
        timeout=arm.timeout,
        retries=arm.retries,
        backoff=arm.backoff,
    )
    return ArmSettings(
        line=line,
        heartbeat_s=arm.heartbeat_s,
        poll_s=arm.poll_s,
        ack_timeout=arm.ack_timeout,
        plan_timeout=arm.plan_timeout,
        link_lost_timeout=arm.link_lost_timeout,
        depth_block=arm.depth_block,
    )


class SimulatedArm(ArmLink):
    """The real ArmLink talking to a simulated controller over a pty pair it owns."""

    def __init__(
        self, settings: ArmSettings, seconds_per_point: float = 3.0, depth_block: bool = True
    ) -> None:
        from hardware.ptycable import PtyCable

        self.cable = PtyCable()
        line = dataclasses.replace(settings.line, port=self.cable.a_path, parity="N")
        super().__init__(dataclasses.replace(settings, line=line), name="simulated arm")
        self.seconds_per_point = seconds_per_point
        self.controller_depth_block = depth_block
        self.controller: SimController | None = None

    def connect(self) -> None:
        from hardware.sim.controller import ControllerSettings, SimController

        if not self.cable.plugged:
            self.cable.plug()
        if self.controller is None:
            line = self.settings.line
            self.controller = SimController(
                self.cable.b_path,
                baudrate=line.baudrate,
                parity="N",
                unit=line.unit,
                settings=ControllerSettings(
                    seconds_per_point=self.seconds_per_point,
                    depth_block=self.controller_depth_block,
                ),
            ).start()
        super().connect()

    def disconnect(self) -> None:
        super().disconnect()
        if self.controller is not None:
            self.controller.stop()
            self.controller = None
        self.cable.pull()


def arm_from_settings(arm: ArmStationSettings, sim: SimSettings | None = None) -> ArmLink:
    """The Arm for the station's [arm] table (not yet connected)."""
    settings = arm_settings(arm)
    if arm.port == "sim":
        return SimulatedArm(
            settings,
            seconds_per_point=sim.seconds_per_point if sim else 3.0,
            depth_block=sim.arm_depth_block if sim else True,
        )
    return ArmLink(settings)
