"""A station file whose arm port is not on this computer: opening it says so and where the port is
set, and Connect's dialog names the port, says it does not exist here, lists the ports that do
and says where to set it (not "check the cable and power")."""

from __future__ import annotations

from guihelpers import fast_station

from hardware.modbus_line import machine_ports
from hardware.protocols import DeviceState
from truckloc_gui.session import open_station

WHERE = "Technician mode → Settings → Serial ports (station file)"


def test_missing_arm_port_is_said_on_open_and_at_connect(window, qtbot):  # type: ignore[no-untyped-def]
    station = fast_station()
    station.arm.port = "/dev/ttyUSB-truckloc-none"
    open_station(window, station=station)
    said = window.statusBar().currentMessage()
    assert "Sampling arm port /dev/ttyUSB-truckloc-none does not exist on this computer." in said
    assert WHERE in said
    window.operator.connect_button.click()
    qtbot.waitUntil(lambda: any(t == "Serial port not found" for t, _ in window.reporter.history))
    message = next(m for t, m in window.reporter.history if t == "Serial port not found")
    assert "the serial port /dev/ttyUSB-truckloc-none does not exist on this computer" in message
    ports = ", ".join(machine_ports()) or "none found"
    assert f"Ports on this computer: {ports}." in message
    assert WHERE in message and "Apply ports and reconnect" in message
    assert "cable and power" not in message
    assert window.arm_ctl.state == DeviceState.DISCONNECTED
