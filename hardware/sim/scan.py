"""The simulated scan: fire the VLP-16 on its motor into the scene, keep what comes back, either
as one 40 s scan or as the 0.1 s slices a live scanner delivers; both give the same points."""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from core.cloud import Cloud, make_cloud
from core.errors import InputError
from core.site import Site
from hardware.mount import lidar_to_scanner
from hardware.scanslice import ScanSlice
from hardware.sim import counter_rng as crng
from hardware.sim.lidar import (
    LASER_RING,
    detection_probability,
    downward_beams,
    fire,
    intensity_of,
)
from hardware.sim.raycast import MISS, cast_rays
from hardware.sim.scene import Scene
from hardware.sim.truth import Truth, site_of, truth_of

DUST_SURFACE = -2
BLOCK_SEQUENCES = 2048  # sequences cast together by simulate_scan (0.11 s; arrays stay in cache)


@dataclass(frozen=True)
class SimScan:
    """A whole simulated scan with what is known about it."""

    cloud: Cloud
    truth: Truth
    site: Site
    scene: Scene


@dataclass(frozen=True)
class Returns:
    """The returns of a run of firings, in firing order."""

    xyz: np.ndarray  # (M, 3) float32 scanner frame (assembled with the scene's assembly mount)
    lidar_xyz: np.ndarray  # (M, 3) float32 LiDAR frame, as the sensor measured it
    intensity: np.ndarray  # (M,) float32
    ring: np.ndarray  # (M,) uint16
    time: np.ndarray  # (M,) float64 s since the scan started
    azimuth: np.ndarray  # (M,) rad, LiDAR head
    range: np.ndarray  # (M,) m, as reported (noise, 2 mm steps)
    motor_angle: np.ndarray  # (M,) rad
    laser: np.ndarray  # (M,) uint8 laser id (firing order)
    surface: np.ndarray  # (M,) int32 what was hit: 0 ground, k + 1 box k, -2 dust
    firings: int  # firings tried (after the density cut)


def _check_density(density: float) -> float:
    density = float(density)
    if not (0.0 < density <= 1.0) or math.isnan(density):
        raise InputError(f"density must be in (0, 1], got {density:g}")
    return density


def _kept_firings(seq0: int, seq1: int, density: float, seed: int) -> np.ndarray:
    """Firing numbers of sequences [seq0, seq1) kept by the density cut (uniform over the scan)."""
    index = np.arange(seq0 * 16, seq1 * 16, dtype=np.int64)
    if density >= 1.0:
        return index
    return index[crng.uniform(seed, crng.KEEP, index) < density]


def _dust_hits(scene: Scene, origins: np.ndarray, dirs: np.ndarray, t: np.ndarray,
               index: np.ndarray, seed: int) -> np.ndarray:  # fmt: skip
    """Distance to a dust return per ray (inf where the beam passes the dust)."""
    dust = scene.dust
    out = np.full(t.shape, np.inf)
    if dust is None:
        return out
    with np.errstate(divide="ignore", invalid="ignore"):
        a = (dust.lo - origins) / dirs
        b = (dust.hi - origins) / dirs
    t0 = np.nanmax(np.minimum(a, b), axis=1).clip(min=0.0)
    t1 = np.minimum(np.nanmin(np.maximum(a, b), axis=1), t)
    inside = t1 > t0
    if not inside.any():
        return out
    u_hit, u_at = crng.uniform_pair(seed, crng.DUST, index[inside])
    length = t1[inside] - t0[inside]
    hit = u_hit < -np.expm1(-dust.extinction * length)
    sel = np.flatnonzero(inside)[hit]
    out[sel] = t0[sel] + u_at[hit] * length[hit]
    return out


def simulate_firings(scene: Scene, index: np.ndarray, seed: int) -> Returns:
    """Cast the given firings into the scene and keep the returns (vectorised over firings)."""
    lidar = scene.lidar
    f = fire(lidar, index)

    def spread(sel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        # Gaussian footprint: the full divergence spans about four sigma
        gh, gv = crng.normal_pair(seed, crng.SPREAD, f.index[sel])
        return gh * (lidar.divergence_h / 4.0), gv * (lidar.divergence_v / 4.0)

    beams = downward_beams(
        f, scene.mount, scene.scanner_rotation, scene.scanner_origin, spread=spread
    )
    origins, dirs = beams.origin, beams.direction
    hits = cast_rays(
        scene.objects,
        origins,
        dirs,
        reflectivity_ground=scene.ground_reflectivity,
        max_t=lidar.max_range + 1.0,
    )
    t, surface, refl, cos_inc = hits.t, hits.surface, hits.reflectivity, hits.cos_incidence
    kept = hits.returns
    idx = f.index[beams.sel]
    if scene.dust is not None:
        t_dust = _dust_hits(scene, origins, dirs, t, idx, seed)
        dusty = t_dust < t
        t = np.where(dusty, t_dust, t)
        surface = np.where(dusty, DUST_SURFACE, surface)
        refl = np.where(dusty, scene.dust.reflectivity, refl)
        cos_inc = np.where(dusty, 1.0, cos_inc)
        kept = np.where(dusty, 1.0, kept)
    hit = np.flatnonzero(surface != MISS)
    t, surface, refl, cos_inc, idx = t[hit], surface[hit], refl[hit], cos_inc[hit], idx[hit]
    kept = kept[hit]

    measured = t + lidar.range_noise * crng.normal(seed, crng.NOISE, idx)
    measured = np.round(measured / lidar.range_resolution) * lidar.range_resolution
    u_det, u_int = crng.uniform_pair(seed, crng.DETECT, idx)
    keep = (
        (measured >= lidar.min_range)
        & (measured <= lidar.max_range)
        & (u_det < kept * detection_probability(lidar, refl, cos_inc, t))
    )
    keep = np.flatnonzero(keep)
    back = f.take(beams.sel[hit[keep]])
    rng_m = measured[keep]
    inten = intensity_of(refl[keep], cos_inc[keep]) + 4.0 * (u_int[keep] - 0.5)
    inten = np.clip(np.round(inten), 0.0, 255.0).astype(np.float32)
    motor = back.motor_angle(lidar)
    q = back.dir_lidar() * rng_m[:, None]
    xyz = lidar_to_scanner(q, motor, scene.assembly_mount)
    return Returns(
        xyz=xyz.astype(np.float32),
        lidar_xyz=q.astype(np.float32),
        intensity=inten,
        ring=LASER_RING[back.laser],
        time=back.time(lidar),
        azimuth=back.azimuth(lidar),
        range=rng_m,
        motor_angle=motor,
        laser=back.laser.astype(np.uint8),
        surface=surface[keep].astype(np.int32),
        firings=int(index.size),
    )


def _returns_between(scene: Scene, seq0: int, seq1: int, density: float, seed: int) -> Returns:
    return simulate_firings(scene, _kept_firings(seq0, seq1, density, seed), seed)


def scan_metadata(scene: Scene, density: float, seed: int, firings: int, returns: int) -> dict:
    """What the scan's file header records about where it came from."""
    return {
        "source": "truckloc simulator",
        "truck": scene.truck_name,
        "scene_seed": scene.seed,
        "scan_seed": seed,
        "density": density,
        "hard": list(scene.hard),
        "side": scene.side,
        "rear": scene.rear,
        "duration": scene.lidar.duration,
        "firings": firings,
        "returns": returns,
    }


def simulate_scan(scene: Scene, *, density: float = 1.0, seed: int | None = None) -> SimScan:
    """One full motor revolution (40 s) as a Cloud, with its truth and the technician's site."""
    density = _check_density(density)
    seed = scene.seed if seed is None else int(seed)
    n_seq = scene.lidar.n_sequences
    block = max(BLOCK_SEQUENCES, int(BLOCK_SEQUENCES / density))  # about as many kept firings
    cols: dict[str, list[np.ndarray]] = {"xyz": [], "intensity": [], "ring": [], "time": []}
    firings = 0
    for s in range(0, n_seq, block):
        r = _returns_between(scene, s, min(s + block, n_seq), density, seed)
        firings += r.firings
        for name, parts in cols.items():
            parts.append(getattr(r, name))
        del r  # keep only the cloud's columns of each block
    merged = {name: np.concatenate(parts) for name, parts in cols.items()}
    cols.clear()
    xyz = merged.pop("xyz")
    cloud = make_cloud(xyz, merged, metadata=scan_metadata(scene, density, seed, firings, len(xyz)))
    return SimScan(cloud=cloud, truth=truth_of(scene), site=site_of(scene, seed), scene=scene)


def simulate_lidar_turn(
    scene: Scene, *, density: float = 1.0, seed: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """One motor turn as the LiDAR saw it, for the mount fit: LiDAR-frame points (N, 3) float32
    and each one's motor angle (N,) rad (the same returns as ``simulate_scan``)."""
    density = _check_density(density)
    seed = scene.seed if seed is None else int(seed)
    n_seq = scene.lidar.n_sequences
    block = max(BLOCK_SEQUENCES, int(BLOCK_SEQUENCES / density))
    q: list[np.ndarray] = []
    theta: list[np.ndarray] = []
    for s in range(0, n_seq, block):
        r = _returns_between(scene, s, min(s + block, n_seq), density, seed)
        q.append(r.lidar_xyz)
        theta.append(r.motor_angle)
    return np.concatenate(q), np.concatenate(theta)


def stream_slices(
    scene: Scene, *, density: float = 1.0, seed: int | None = None, slice_seconds: float = 0.1
) -> Iterator[ScanSlice]:
    """The scan as a live scanner delivers it: time-ordered slices of ``slice_seconds``."""
    density = _check_density(density)
    if not (slice_seconds > 0.0) or not math.isfinite(slice_seconds):
        raise InputError(f"slice length must be a positive number of seconds, got {slice_seconds}")
    seed = scene.seed if seed is None else int(seed)
    lidar = scene.lidar
    n_slices = max(1, math.ceil(round(lidar.duration / slice_seconds, 6)))
    return _slices(scene, density, seed, slice_seconds, n_slices)


def _slices(
    scene: Scene, density: float, seed: int, slice_seconds: float, n_slices: int
) -> Iterator[ScanSlice]:
    lidar = scene.lidar
    n_seq = lidar.n_sequences
    for k in range(n_slices):
        t0 = k * slice_seconds
        seq0 = lidar.sequence_at(t0)
        seq1 = n_seq if k == n_slices - 1 else lidar.sequence_at(t0 + slice_seconds)
        r = _returns_between(scene, seq0, seq1, density, seed)
        yield ScanSlice(
            index=k,
            t=t0,
            motor_angle=lidar.motor_angle_at(t0),
            progress=seq1 / n_seq,
            xyz=r.xyz,
            intensity=r.intensity,
            ring=r.ring,
            time=r.time,
            info={
                "azimuth": r.azimuth,
                "range": r.range,
                "motor_angle": r.motor_angle,
                "mount": scene.assembly_mount,
                "laser": r.laser,
                "firings": r.firings,
            },
        )
