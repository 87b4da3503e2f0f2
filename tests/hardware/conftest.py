"""Fixtures for the hardware tests (real ptys, real pymodbus peers)."""

from hwrig import arm_rig, cable

__all__ = ["arm_rig", "cable"]
