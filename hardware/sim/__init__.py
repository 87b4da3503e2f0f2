"""The simulated station: a truck parked under a rotating VLP-16, ray-cast into honest scans."""

from hardware.sim.output import write_outputs
from hardware.sim.scan import SimScan, simulate_scan, stream_slices
from hardware.sim.scene import HARD_CASES, Scene, make_scene
from hardware.sim.trucks import TRUCK_PRESETS, TruckSpec
from hardware.sim.truth import Truth

__all__ = [
    "HARD_CASES",
    "TRUCK_PRESETS",
    "Scene",
    "SimScan",
    "TruckSpec",
    "Truth",
    "make_scene",
    "simulate_scan",
    "stream_slices",
    "write_outputs",
]
