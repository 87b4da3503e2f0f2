"""The sensor's own microsecond clock mapped onto the host clock. A packet arrives at its send time
plus a delay that is never negative and, on a loaded computer, sometimes long; the smallest recent
(arrival - sensor time) is the offset, so a packet handed over late does not move its points."""

from __future__ import annotations

from collections import deque

HOUR_US = 3_600_000_000


class SensorClock:
    """Sensor stamps (microseconds past the hour) -> host seconds, by the lower envelope of the
    arrival stamps over the last ``window_s`` seconds of sensor time."""

    def __init__(self, window_s: float = 2.0, restart_s: float = 1.0) -> None:
        self.window_s = window_s
        self.restart_s = restart_s  # an offset this far above the floor: the clocks were reset
        self._last_us: int | None = None
        self._floor: deque[tuple[float, float]] = deque()  # (sensor s, offset), offsets rising
        self.latest_delay = 0.0  # how late the last packet arrived, s (beyond the floor)

    def sensor_seconds(self, stamp_us: int) -> float:
        """The stamp unwrapped across the sensor's hour wrap (steps under half an hour)."""
        if self._last_us is None:
            self._last_us = int(stamp_us)
        else:
            step = (int(stamp_us) - self._last_us) % HOUR_US
            if step > HOUR_US // 2:
                step -= HOUR_US
            self._last_us += step
        return self._last_us * 1e-6

    def observe(self, host: float, stamp_us: int) -> float:
        """Take one packet's arrival; returns its sensor time (unwrapped seconds)."""
        s = self.sensor_seconds(stamp_us)
        offset = host - s
        floor = self._floor
        if floor and offset > floor[0][1] + self.restart_s:
            floor.clear()  # the sensor restarted or the host clock stepped back
        while floor and floor[-1][1] >= offset:
            floor.pop()
        floor.append((s, offset))
        while s - floor[0][0] > self.window_s:
            floor.popleft()
        self.latest_delay = offset - floor[0][1]
        return s

    def host_time(self, sensor_s: float) -> float:
        """Host time at which the sensor's clock read ``sensor_s`` (seconds, as from observe)."""
        if not self._floor:
            raise ValueError("no packet observed yet")
        return sensor_s + self._floor[0][1]
