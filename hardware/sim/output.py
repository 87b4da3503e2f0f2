"""A simulated scan on disk: the scan, the technician's site file and the truth, written so that
`truckloc locate` can run on them and a benchmark can score the answer."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

from core.errors import InputError
from core.pcd import save_pcd
from core.site import save_site
from hardware.sim.scan import SimScan

SCAN_NAME, SITE_NAME, TRUTH_NAME = "scan.pcd", "site.toml", "truth.json"


def truth_document(sim: SimScan) -> dict[str, Any]:
    """truth.json: the truth in the scanner frame plus how the scene was made."""
    scene, spec = sim.scene, sim.scene.spec
    doc: dict[str, Any] = {"schema_version": 1, **sim.truth.to_json_dict()}
    doc["panel_top_height"] = spec.panel_top
    doc["scene"] = {
        "truck": scene.truck_name,
        "seed": scene.seed,
        "hard": list(scene.hard),
        "spec": {k: getattr(spec, k) for k in spec.__dataclass_fields__},
        "mount": {
            "offset": list(scene.mount.offset),
            "roll": scene.mount.roll,
            "pitch": scene.mount.pitch,
            "yaw": scene.mount.yaw,
        },
        "scanner_rotation": scene.scanner_rotation.tolist(),
        "scanner_origin": scene.scanner_origin.tolist(),
        **scene.params,
    }
    doc["scan"] = dict(sim.cloud.metadata)
    return doc


def prepare_out_dir(out_dir: Path) -> Path:
    """Create the output folder and prove it takes files, before any time is spent simulating."""
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(f"{out_dir}: exists and is not a folder")
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix=".truckloc-probe-", dir=out_dir)
        os.close(fd)
        os.unlink(probe)
    except OSError as err:
        raise InputError(
            f"{out_dir}: cannot write the output folder ({err.strerror or err})"
        ) from err
    return out_dir


def _write_json(path: Path, doc: dict[str, Any]) -> None:
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=2)
            fh.write("\n")
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _umask() -> int:
    """The process umask, read without setting it (os.umask would race other threads)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    return 0o022


def write_outputs(sim: SimScan, out_dir: Path) -> dict[str, Path]:
    """Write scan.pcd (binary, with intensity, ring, time), site.toml and truth.json: all three
    are written aside first and moved in together, so a failure leaves no mixed set."""
    out_dir = prepare_out_dir(Path(out_dir))
    names = {"scan": SCAN_NAME, "site": SITE_NAME, "truth": TRUTH_NAME}
    paths = {key: out_dir / name for key, name in names.items()}
    try:
        with tempfile.TemporaryDirectory(prefix=".truckloc-sim-", dir=out_dir) as tmp:
            staged = {key: Path(tmp) / name for key, name in names.items()}
            save_pcd(staged["scan"], sim.cloud, encoding="binary")
            save_site(sim.site, staged["site"])
            _write_json(staged["truth"], truth_document(sim))
            mode = 0o666 & ~_umask()  # temp files are private; outputs are ordinary files
            for key in names:
                os.chmod(staged[key], mode)
                os.replace(staged[key], paths[key])
    except OSError as err:
        raise InputError(f"{out_dir}: cannot write the outputs ({err.strerror or err})") from err
    return paths
