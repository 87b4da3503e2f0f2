"""A pymodbus RTU server in a background thread that behaves like a device on a serial line:
requests are framed by silence, and when the line goes away and comes back (a cable pulled and
plugged in, a pty re-created behind the same path) the server opens the port again."""

from __future__ import annotations

import asyncio
import contextlib
import logging
import os
import threading
import time
from collections.abc import Callable
from typing import Protocol

from pymodbus.server import ModbusSerialServer
from pymodbus.server.requesthandler import ServerRequestHandler
from pymodbus.simulator import DataType, SimData, SimDevice


class RegisterModel(Protocol):
    """A simulated device's behaviour behind its holding registers."""

    lock: threading.RLock
    regs: list[int]

    def on_write(self, address: int, values: list[int]) -> None: ...

    def advance(self) -> None: ...


def model_device(model: RegisterModel, unit: int, count: int) -> SimDevice:
    """A pymodbus SimDevice whose holding registers are ``model.regs``: reads advance the model's
    clock first, writes go through ``model.on_write``, and the model has the last word on what the
    registers hold afterwards (a controller resets COMMAND once it takes it)."""

    async def action(
        func_code: int,
        start: int,
        address: int,
        count: int,
        registers: list[int],
        values: list[int] | list[bool] | None,
    ) -> None:
        with model.lock:
            if model.regs is not registers:
                registers[:] = model.regs[: len(registers)]
                model.regs = registers
            if values:
                offset = address - start
                registers[offset : offset + len(values)] = [int(v) for v in values]
                model.on_write(address, [int(v) for v in values])
                values[:] = registers[offset : offset + len(values)]  # type: ignore[index]
            else:
                model.advance()

    data = SimData(address=0, count=count, values=0, datatype=DataType.REGISTERS)
    return SimDevice(id=unit, simdata=[data], action=action)


class _RtuHandler(ServerRequestHandler):
    """pymodbus's server handler with RTU's rule that a silence ends a frame, so bytes of a
    corrupted request are dropped instead of spoiling the next one, as a real device does."""

    gap = 0.005

    def data_received(self, data: bytes) -> None:
        now = time.monotonic()
        if now - getattr(self, "_last_rx", 0.0) > self.gap:
            self.recv_buffer = b""
        self._last_rx = now
        super().data_received(data)


class _RtuServer(ModbusSerialServer):
    def callback_new_connection(self) -> ServerRequestHandler:
        return _RtuHandler(self, self.trace_packet, self.trace_pdu, self.trace_connect)


def _target(port: str) -> str | None:
    try:
        return os.path.realpath(port, strict=True)
    except OSError:
        return None


class RtuServerThread:
    """Serve one SimDevice on ``port`` from a thread with its own event loop."""

    def __init__(
        self,
        device: Callable[[], SimDevice],
        port: str,
        *,
        baudrate: int = 19200,
        parity: str = "N",
        bytesize: int = 8,
        stopbits: int = 1,
        trace_packet: Callable[[bool, bytes], bytes] | None = None,
    ) -> None:
        self.device = device
        self.port = port
        self.baudrate = baudrate
        self.serial = {"parity": parity, "bytesize": bytesize, "stopbits": stopbits}
        self.trace_packet = trace_packet
        self._loop: asyncio.AbstractEventLoop | None = None
        self._server: ModbusSerialServer | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self._error: BaseException | None = None
        self._served: str | None = None
        self.reopened = 0

    def start(self) -> None:
        """Serve in the background; returns once the port is open (raises if it cannot be)."""
        self._thread = threading.Thread(target=self._run, daemon=True, name=f"rtu-{self.port}")
        self._thread.start()
        self._ready.wait(5.0)
        if self._error is not None:
            raise self._error

    def stop(self) -> None:
        loop = self._loop
        if loop is not None and loop.is_running():
            loop.call_soon_threadsafe(loop.stop)
        if self._thread is not None:
            self._thread.join(timeout=3.0)

    async def _open(self) -> None:
        _RtuHandler.gap = max(3.5 * 11 / self.baudrate, 0.005)
        self._served = _target(self.port)
        self._server = _RtuServer(
            self.device(),
            port=self.port,
            baudrate=self.baudrate,
            reconnect_delay=0,
            trace_packet=self.trace_packet,
            **self.serial,  # type: ignore[arg-type]
        )
        await self._server.serve_forever(background=True)

    async def _close(self) -> None:
        if self._server is not None:
            with contextlib.suppress(Exception):
                await self._server.shutdown()
        self._server = None

    async def _watch(self) -> None:
        """Reopen the port when the device behind its path changed or the line dropped."""
        while True:
            await asyncio.sleep(0.1)
            target = _target(self.port)
            server = self._server
            transport = getattr(server, "transport", None)
            alive = transport is not None and getattr(transport, "sync_serial", None) is not None
            if target is None:
                continue
            if target != self._served or not alive:
                await self._close()
                with contextlib.suppress(Exception):
                    await self._open()
                    self.reopened += 1

    def _run(self) -> None:
        logging.getLogger("pymodbus").setLevel(logging.CRITICAL)
        loop = asyncio.new_event_loop()
        self._loop = loop
        asyncio.set_event_loop(loop)
        try:
            loop.run_until_complete(self._open())
        except BaseException as err:  # handed to start()
            self._error = err
            self._ready.set()
            loop.close()
            return
        self._ready.set()
        watcher = loop.create_task(self._watch())
        loop.run_forever()
        watcher.cancel()
        with contextlib.suppress(BaseException):
            loop.run_until_complete(self._close())
        loop.close()
