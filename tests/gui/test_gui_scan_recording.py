"""A scan from the real scanner in the window (simulated VLP-16 packets over UDP loopback, the
simulated drive on a pty pair) hands its raw recording on with the cloud, and the run's record
keeps it beside the kept scan: ``truckloc replay`` on it gives the window's cloud back."""

from __future__ import annotations

import dataclasses
import threading
from datetime import UTC, datetime
from pathlib import Path

import numpy as np

from core.locate import locate
from hardware.check.simsensor import free_udp_port, sim_packets
from hardware.lidar.simsensor import send_packets
from hardware.ptycable import PtyCable
from hardware.recording import assemble_recording, load_recording
from hardware.scanner import RotatingScanner
from hardware.sim import make_scene
from hardware.sim.drive import SimDrive
from hardware.sim.truth import site_of
from hardware.station_settings import Station
from records import HistoryDatabase, get_run
from truckloc_gui.controllers.scan import ScanController
from truckloc_gui.records_view.location import HistoryLocation
from truckloc_gui.records_view.recorder import PendingRun, RunToRecord, write_record


def test_a_recorded_run_keeps_the_recording(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    port = free_udp_port()
    st = Station()
    st.lidar = dataclasses.replace(st.lidar, source="udp", host="127.0.0.1", port=port)
    with PtyCable() as cable:
        st.motor = dataclasses.replace(
            st.motor, port=cable.a_path, parity="N", baud=115200, speed_rpm=40.0, poll_s=0.02,
            timeout=0.2, spinup_timeout=3.0,
        )  # fmt: skip
        sim = SimDrive(cable.b_path, st.motor, accel_rpm_s=400.0).start()
        packets, packet_t = sim_packets(st, 3.5)
        stop = threading.Event()
        ctl = ScanController()
        scanner = RotatingScanner(st)
        ctl.set_scanner(scanner)
        scanner.connect()
        sender = threading.Thread(target=send_packets, args=(packets, packet_t, "127.0.0.1", port),
                                  kwargs={"stop": stop}, daemon=True)  # fmt: skip
        sender.start()
        try:
            with qtbot.waitSignal(ctl.finished, timeout=30_000) as got:
                ctl.start()
            cloud = got.args[0]
            recording = ctl.recording_for(cloud)
            assert recording is not None and (recording / "lidar.pcap").is_file()
            db = HistoryDatabase(tmp_path / "history.sqlite3", scan_dir=tmp_path / "scans")
            site = site_of(make_scene(st.sim.truck, seed=st.sim.seed), st.sim.seed)
            result = locate(cloud, site)
            pending = PendingRun(result=result, cloud=cloud, site=site, site_path=None,
                                 started_at=datetime.now(UTC), recording=recording)  # fmt: skip
            loc = HistoryLocation(url=db.url, scan_dir=None, keep_scans=True, station="lane")
            decision = "refused"  # by the operator, or by the checks
            run_id = write_record(db, RunToRecord(pending, decision, "Ann", loc, None))
            record = get_run(db, run_id)
            db.close()
        finally:
            stop.set()
            sender.join()
            ctl.shutdown()
            sim.stop()
    assert not recording.exists()  # moved beside the kept scan
    kept = Path(record.recording_path or "")
    assert kept.is_dir() and kept.parent == tmp_path / "scans"
    again = assemble_recording(load_recording(kept))
    assert np.array_equal(again.xyz, cloud.xyz)
    assert np.array_equal(again.fields["time"], cloud.fields["time"])
