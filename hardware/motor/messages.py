"""The motor drive's and its encoder's failures an operator meets, as registered messages
(core.reasons), so the window says them in the operator's language while the CLI keeps the
English; ``{err}`` is the line's own error, said in turn."""

from __future__ import annotations

from typing import Any

from core.reasons import register

M_SPEED_RANGE = register(
    "motor_speed_range",
    "motor speed {rpm} rpm does not fit the drive's speed register (speed_scale {scale})",
)
M_FAULT = register("motor_fault", "motor drive reports a fault; check the drive and its display")
M_SPINUP = register(
    "motor_spinup_timeout",
    "motor did not reach {rpm:g} rpm within {timeout:g} s (measured {measured:.3f} rpm)",
)
M_ENCODER_UNREADABLE = register(
    "motor_encoder_unreadable", "motor encoder could not be read: {err}"
)
M_ENCODER_STOPPED = register("motor_encoder_stopped", "motor encoder readings stopped arriving")
M_ENCODER_TOO_FEW = register(
    "motor_encoder_too_few", "the motor encoder gave fewer than two readings"
)
M_JUMPED = register("motor_encoder_jumped", "motor encoder jumped {deg:+.1f} degrees in {dt:.2f} s")
M_STALLED = register(
    "motor_encoder_stalled", "motor encoder stalled (moved {moved:.0f} counts in {seconds:g} s)"
)
M_NOT_AT_SPEED = register(
    "motor_not_at_speed", "motor not at speed: {rpm:.3f} rpm measured, {expected:g} rpm set"
)
M_SCAN_STOPPED = register("scan_stopped", "scan stopped: {problems}")


class Problems(tuple[Any, ...]):
    """Several problems (core.reasons.Reason) quoted as one figure: '; '-joined in English; the
    window says each in its language."""

    def __str__(self) -> str:
        return "; ".join(map(str, self))

    def __format__(self, spec: str) -> str:
        return format(str(self), spec)
