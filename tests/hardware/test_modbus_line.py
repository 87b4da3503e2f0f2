"""The Modbus RTU line against a peer that answers out of turn, on a real pty pair: RTU has no
transaction ids, so an answer is only this request's when it echoes it."""

from __future__ import annotations

import threading
from collections.abc import Iterator

import pytest
import serial

from core.errors import DeviceTimeout
from hardware.modbus_line import LineSettings, ModbusLine
from hardware.ptycable import PtyCable


def _crc(body: bytes) -> bytes:
    crc = 0xFFFF
    for byte in body:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0xA001 if crc & 1 else crc >> 1
    return crc.to_bytes(2, "little")


def _frame(body: bytes) -> bytes:
    return body + _crc(body)


STALE_READ_ANSWER = _frame(bytes([1, 3, 4, 0, 7, 0, 9]))  # two registers, 7 and 9


class OutOfTurnPeer:
    """Answers the first ``stale`` write requests with a late read answer, the rest properly."""

    def __init__(self, path: str, stale: int) -> None:
        self.port = serial.Serial(path, 19200, parity="N", timeout=0.02)
        self.stale = stale
        self.requests: list[bytes] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            req = self.port.read(64)
            if len(req) < 8:
                continue
            self.requests.append(req)
            if self.stale > 0:
                self.stale -= 1
                self.port.write(STALE_READ_ANSWER)
            elif req[1] == 16:
                self.port.write(_frame(req[:6]))  # the echo: unit, 16, address, count

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2)
        self.port.close()


@pytest.fixture
def line_and_peer(cable: PtyCable, request: pytest.FixtureRequest) -> Iterator[tuple]:
    peer = OutOfTurnPeer(cable.b_path, stale=request.param)
    line = ModbusLine(
        LineSettings(port=cable.a_path, parity="N", timeout=0.3, retries=2, backoff=0.01), "arm"
    )
    line.connect()
    yield line, peer
    line.close()
    peer.close()


@pytest.mark.parametrize("line_and_peer", [1], indirect=True)
def test_a_late_read_answer_is_not_taken_for_a_write_and_the_write_is_retried(
    line_and_peer: tuple,
) -> None:
    line, peer = line_and_peer
    line.write(10, [1, 2])
    assert len(peer.requests) == 2  # the first answer was refused, the retry echoed
    assert line.errors == 1


@pytest.mark.parametrize("line_and_peer", [5], indirect=True)
def test_a_write_never_echoed_is_a_timeout_that_names_the_late_answer(
    line_and_peer: tuple,
) -> None:
    line, _ = line_and_peer
    with pytest.raises(DeviceTimeout, match=r"not its echo.*late answer"):
        line.write(10, [1, 2])
