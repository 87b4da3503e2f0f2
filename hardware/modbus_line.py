"""One Modbus RTU client line with truckloc's own retries, backoff and reconnects, so every
library failure becomes a DeviceError the user can read and the arm link stays in control of
what is retried (a start command never is, blindly)."""

from __future__ import annotations

import contextlib
import logging
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeVar

import serial
from pymodbus.client import ModbusSerialClient
from pymodbus.exceptions import ConnectionException, ModbusException, ModbusIOException
from pymodbus.framer import FramerType

from core.errors import DeviceDisconnected, DeviceError, DeviceTimeout, ProtocolError
from core.reasons import register

T = TypeVar("T")
MAX_READ = 120
MAX_WRITE = 120
ILLEGAL_DATA_ADDRESS = 2  # Modbus exception code: the device holds no such register

# the device errors an operator meets most, as registered messages (translated in the window)
_OPEN_HINT = "; check the cable and the port name ('truckloc ports' lists them)"
M_PORT_FAILED = register("port_open_failed", "{device}: cannot open {port}: {detail}" + _OPEN_HINT)
M_PTY_PARITY = register(
    "port_pty_parity",
    "{device}: cannot open {port}: {detail} (a Linux pseudo-terminal refuses even/odd parity: "
    "use parity N)" + _OPEN_HINT,
)
M_PORT_ERROR = register("port_open_error", "{device}: cannot open {port} ({detail})" + _OPEN_HINT)
M_PORT_HELD = register(
    "port_held",
    "{device}: cannot open {port}; check the cable, the port name ('truckloc ports' lists "
    "them) and that no other program holds it",
)
M_NO_ANSWER = register(
    "device_no_answer", "{device}: no valid answer within {timeout:g} s on {port}"
)
M_REFUSED_READ = register(
    "device_refused_read", "{device}: refused to read registers {first}..{last} ({reply})"
)
M_REFUSED_WRITE = register(
    "device_refused_write", "{device}: refused to write registers from {address} ({reply})"
)
_LATE = "a late answer to an earlier request"
M_LATE_READ = register(
    "device_late_read", "{device}: answered {got} registers, asked for {count} (" + _LATE + ")"
)
M_LATE_WRITE = register(
    "device_late_write",
    "{device}: the answer to writing {count} registers at {address} was not its echo "
    "(function {function}, address {echo_address}, count {echo_count}): " + _LATE,
)
M_PORT_MISSING = register(
    "port_missing",
    "{device}: cannot open {port}: no such port on this computer (ports here: {ports})",
)
M_LINK_LOST = register("device_link_lost", "{device}: link to {port} lost ({detail})")
M_MODBUS = register("device_modbus_error", "{device}: {detail}")


class RefusedRequestError(ProtocolError):
    """The device answered a request with a Modbus exception; ``code`` says which."""

    code: int = 0


def _refused(msg_id: str, reply: object, **figures: object) -> RefusedRequestError:
    err = RefusedRequestError.of(msg_id, reply=str(reply), **figures)
    err.code = int(getattr(reply, "exception_code", 0) or 0)
    return err


@dataclass
class LineSettings:
    """Serial line and Modbus settings of one device."""

    port: str
    baudrate: int = 19200
    parity: str = "E"
    bytesize: int = 8
    stopbits: int = 1
    unit: int = 1
    timeout: float = 0.5  # s to wait for each response
    retries: int = 3  # extra attempts per transaction
    backoff: float = 0.1  # s before the first retry, doubled each time


def machine_ports() -> list[str]:
    """Serial ports this computer has (pyserial's list), by device name."""
    from serial.tools import list_ports

    return sorted(p.device for p in list_ports.comports())


def missing_port(port: str) -> bool:
    """A device path (not a COM name or a pyserial URL) that is not on this computer."""
    return port.startswith("/") and "://" not in port and not os.path.exists(port)


def ports_text(limit: int = 8) -> str:
    """The computer's ports for a message: 'none found', or the first ``limit`` of them."""
    ports = machine_ports()
    if not ports:
        return "none found"
    more = f", and {len(ports) - limit} more" if len(ports) > limit else ""
    return ", ".join(ports[:limit]) + more


class ModbusLine:
    """A thread-safe Modbus RTU client that reconnects and retries on its own."""

    def __init__(self, settings: LineSettings, name: str = "device") -> None:
        self.settings = settings
        self.name = name
        self._lock = threading.RLock()
        self._client: ModbusSerialClient | None = None
        self.errors = 0
        self.reconnects = 0
        logging.getLogger("pymodbus").setLevel(logging.CRITICAL)

    @property
    def connected(self) -> bool:
        return self._client is not None

    def connect(self) -> None:
        """Open the port; DeviceDisconnected when it cannot be opened."""
        with self._lock:
            if self._client is not None:
                return
            s = self.settings
            if missing_port(s.port):
                raise DeviceDisconnected.of(
                    M_PORT_MISSING, device=self.name, port=s.port, ports=ports_text()
                )
            try:
                probe = serial.serial_for_url(
                    s.port,
                    baudrate=s.baudrate,
                    parity=s.parity,
                    bytesize=s.bytesize,
                    stopbits=s.stopbits,
                    timeout=s.timeout,
                    write_timeout=s.timeout,
                    exclusive=True,
                )
                try:
                    probe.inter_byte_timeout = 0.002  # re-applies termios as pymodbus will
                finally:
                    probe.close()
            except Exception as err:  # pyserial raises termios.error and others, undocumented
                pty = s.parity != "N" and ("22" in str(err) or "Invalid argument" in str(err))
                raise DeviceDisconnected.of(
                    M_PTY_PARITY if pty else M_PORT_FAILED,
                    device=self.name,
                    port=s.port,
                    detail=str(err),
                ) from err
            client = ModbusSerialClient(
                s.port,
                framer=FramerType.RTU,
                baudrate=s.baudrate,
                parity=s.parity,
                bytesize=s.bytesize,
                stopbits=s.stopbits,
                timeout=s.timeout,
                retries=0,
            )
            try:
                ok = client.connect()
            except (serial.SerialException, OSError, ValueError) as err:
                raise DeviceDisconnected.of(
                    M_PORT_ERROR, device=self.name, port=s.port, detail=str(err)
                ) from err
            if not ok:
                raise DeviceDisconnected.of(M_PORT_HELD, device=self.name, port=s.port)
            self._client = client

    def close(self) -> None:
        with self._lock:
            if self._client is not None:
                with contextlib.suppress(Exception):
                    self._client.close()
            self._client = None

    def reconnect(self) -> None:
        with self._lock:
            self.close()
            self.connect()
            self.reconnects += 1

    def read(self, address: int, count: int) -> list[int]:
        """Read ``count`` holding registers from ``address`` (split in chunks), with retries."""
        out: list[int] = []
        for start in range(address, address + count, MAX_READ):
            n = min(MAX_READ, address + count - start)
            out += self._retry(lambda c, a=start, k=n: self._read_once(c, a, k))
        return out

    def write(self, address: int, values: list[int], *, retry: bool = True) -> None:
        """Write holding registers (function 16, split in chunks); ``retry=False`` tries once."""
        for start in range(0, len(values), MAX_WRITE):
            chunk = [int(v) & 0xFFFF for v in values[start : start + MAX_WRITE]]

            def op(c: ModbusSerialClient, a: int = address + start, v: list[int] = chunk) -> None:
                self._write_once(c, a, v)

            if retry:
                self._retry(op)
            else:
                self._once(op)

    def _read_once(self, client: ModbusSerialClient, address: int, count: int) -> list[int]:
        rr = client.read_holding_registers(address, count=count, device_id=self.settings.unit)
        if rr.isError():
            raise _refused(
                M_REFUSED_READ, rr, device=self.name, first=address, last=address + count - 1
            )
        regs = list(rr.registers)
        if len(regs) != count:  # RTU has no transaction ids: a late answer to an earlier request
            self.errors += 1
            raise DeviceTimeout.of(M_LATE_READ, device=self.name, got=len(regs), count=count)
        return regs

    def _write_once(self, client: ModbusSerialClient, address: int, values: list[int]) -> None:
        rr = client.write_registers(address, values, device_id=self.settings.unit)
        if rr.isError():
            raise _refused(M_REFUSED_WRITE, rr, device=self.name, address=address)
        echo = tuple(getattr(rr, k, None) for k in ("function_code", "address", "count"))
        if echo != (16, address, len(values)):  # RTU has no transaction ids: not this write's
            self.errors += 1
            raise DeviceTimeout.of(
                M_LATE_WRITE,
                device=self.name,
                count=len(values),
                address=address,
                function=echo[0],
                echo_address=echo[1],
                echo_count=echo[2],
            )

    def _once(self, op: Callable[[ModbusSerialClient], T]) -> T:
        with self._lock:
            if self._client is None:
                self.connect()
            assert self._client is not None
            try:
                return op(self._client)
            except ProtocolError:
                raise
            except ModbusIOException as err:
                self.errors += 1
                raise DeviceTimeout.of(
                    M_NO_ANSWER,
                    device=self.name,
                    timeout=self.settings.timeout,
                    port=self.settings.port,
                ) from err
            except (ConnectionException, serial.SerialException, OSError) as err:
                self.errors += 1
                self.close()
                raise DeviceDisconnected.of(
                    M_LINK_LOST, device=self.name, port=self.settings.port, detail=str(err)
                ) from err
            except ModbusException as err:
                self.errors += 1
                raise ProtocolError.of(M_MODBUS, device=self.name, detail=str(err)) from err

    def _retry(self, op: Callable[[ModbusSerialClient], T]) -> T:
        delay = self.settings.backoff
        last: DeviceError | None = None
        for attempt in range(self.settings.retries + 1):
            if attempt:
                time.sleep(delay)
                delay *= 2
            try:
                if self._client is None:
                    self.connect()
                    if attempt:
                        self.reconnects += 1
                return self._once(op)
            except (DeviceTimeout, DeviceDisconnected) as err:
                last = err
                if isinstance(err, DeviceTimeout) and attempt:
                    self.close()  # a dead port (pty or USB adapter gone) only times out: reopen it
        assert last is not None
        raise last
