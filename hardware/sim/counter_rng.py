"""Random numbers tied to the firing, not to the order of computation: the noise of firing i is a
hash of (seed, stream, i), so a scan cut into slices of any length equals the whole scan."""

from __future__ import annotations

import numpy as np

_MASK = (1 << 64) - 1
_GOLDEN = 0x9E3779B97F4A7C15

# One stream per kind of draw.
KEEP, DETECT, NOISE, DUST, SPREAD = 1, 2, 3, 4, 5


def _mix_int(x: int) -> int:
    x = (x + _GOLDEN) & _MASK
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & _MASK
    return x ^ (x >> 31)


def _mix(z: np.ndarray) -> np.ndarray:
    """splitmix64 finaliser, vectorised on uint64 (wrap-around multiply is intended)."""
    z = z ^ (z >> np.uint64(30))
    z *= np.uint64(0xBF58476D1CE4E5B9)
    z ^= z >> np.uint64(27)
    z *= np.uint64(0x94D049BB133111EB)
    z ^= z >> np.uint64(31)
    return z


def hashed_bits(seed: int, stream: int, index: np.ndarray) -> np.ndarray:
    """64 random bits per firing number (uint64)."""
    key = _mix_int(_mix_int(seed & _MASK) ^ stream)
    z = np.asarray(index, dtype=np.int64).astype(np.uint64) * np.uint64(_GOLDEN)
    z += np.uint64(key)
    return _mix(z)


def uniform_pair(seed: int, stream: int, index: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two independent uniforms in (0, 1) per firing, from one hash (32 bits each)."""
    z = hashed_bits(seed, stream, index)
    scale = 1.0 / 4294967296.0
    u1 = ((z >> np.uint64(32)).astype(np.float64) + 0.5) * scale
    u2 = ((z & np.uint64(0xFFFFFFFF)).astype(np.float64) + 0.5) * scale
    return u1, u2


def uniform(seed: int, stream: int, index: np.ndarray) -> np.ndarray:
    """One uniform in [0, 1) per firing, 53 bits."""
    z = hashed_bits(seed, stream, index)
    return (z >> np.uint64(11)).astype(np.float64) * (1.0 / 9007199254740992.0)


def normal(seed: int, stream: int, index: np.ndarray) -> np.ndarray:
    """One standard normal per firing (Box-Muller on a uniform pair)."""
    u1, u2 = uniform_pair(seed, stream, index)
    return np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * np.pi * u2)


def normal_pair(seed: int, stream: int, index: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two independent standard normals per firing (both halves of Box-Muller)."""
    u1, u2 = uniform_pair(seed, stream, index)
    rad = np.sqrt(-2.0 * np.log(u1))
    phase = 2.0 * np.pi * u2
    return rad * np.cos(phase), rad * np.sin(phase)
