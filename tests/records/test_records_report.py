"""The per-run PDF report: pages, the figures as text, and the top-down picture present."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta
from pathlib import Path

import numpy as np
import pytest
from pypdf import PdfReader
from recordsdata import T0, make_result

from core.cloud import make_cloud
from core.errors import InputError
from core.pcd import save_pcd
from records import ArmPointReport, get_run, load_run_scan, record_run
from records.database import HistoryDatabase
from records.report import height_image, render_report
from records.report_text import all_texts, sampling_table, verification_at, verification_text


def _truck_scan(path: Path, length: float, width: float) -> None:
    """Ground plus the four compartment walls, in the scanner frame of make_result's levelling."""
    rng = np.random.default_rng(0)
    ground = np.column_stack(
        [rng.uniform(-2, width + 2, 20000), rng.uniform(-2, length + 2, 20000), np.zeros(20000)]
    )
    t = rng.uniform(0, 1, 8000)
    h = rng.uniform(0, 2.2, 8000)
    walls = np.vstack(
        [
            np.column_stack([np.zeros(2000), t[:2000] * length, h[:2000]]),
            np.column_stack([np.full(2000, width), t[2000:4000] * length, h[2000:4000]]),
            np.column_stack([t[4000:6000] * width, np.zeros(2000), h[4000:6000]]),
            np.column_stack([t[6000:] * width, np.full(2000, length), h[6000:]]),
        ]
    )
    site = np.vstack([ground, walls])
    save_pcd(path, make_cloud(site - np.array([-3.0, -4.0, 2.1])))


def _text(pdf: Path) -> str:
    return "\n".join(page.extract_text() for page in PdfReader(pdf).pages)


CHECKS = [
    {"name": "sampling_density", "figure": 55.0, "threshold": 40.0, "fired": False},
    {"name": "side_line_rms", "figure": 0.0178, "threshold": 0.05, "fired": False},
    {"name": "rear_coverage", "figure": 0.31, "threshold": 0.5, "fired": True},
    {"name": "side_end_at_roi", "figure": None, "threshold": None, "fired": False},
    {"name": "a_new_check", "figure": 2.5, "threshold": 3.0, "fired": False},
]


def _sent_run(db: HistoryDatabase, scan: Path | None, *, depth: bool, **kw: object) -> int:
    """A sent run with the checks table, and (``depth``) the result's ``sampling`` list; the
    arm sampled every point but the last, which faulted."""
    result = make_result(12.96, 2.55, seed=42)
    result["quality"] = {"checks": CHECKS, "inliers": 5321}
    if depth:
        result["sampling"] = [
            {"site": p, "surface_z": 2.1 + 0.1 * k, "depth_limit_z": 1.25, "cell": k, "moved": None}
            for k, p in enumerate(result["overlay"]["sampling"].tolist())
        ]
    n = len(result["sampling_points_arm"])
    arm = [
        ArmPointReport(
            k=k, xyz=tuple(p), status="fault" if k == n - 1 else "sampled", fault=7 * (k == n - 1)
        )
        for k, p in enumerate(result["sampling_points_arm"])
    ]
    args = dict(station="lane-2", site_text="x", decision="sent", operator="Ann", arm_points=arm)
    args.update({"started_at": T0, **kw})
    return record_run(db, result, scan_path=scan, **args)  # type: ignore[arg-type]


def test_report_reads_as_the_depot_record(sqlite_db: HistoryDatabase, tmp_path: Path) -> None:
    scan = tmp_path / "scan.pcd"
    _truck_scan(scan, 12.96, 2.55)
    now = datetime.now(UTC)  # a kept scan younger than the retention
    run_id = _sent_run(sqlite_db, scan, depth=True, truck_id="lu b 12345", started_at=now)
    record = get_run(sqlite_db, run_id)
    cloud = load_run_scan(record)
    assert cloud is not None and len(cloud) == 28000  # the past run's cloud can be shown again
    state = verification_at(sqlite_db, now)
    out = render_report(record, tmp_path / "run.pdf", verification=state)
    reader = PdfReader(out)
    assert len(reader.pages) == 1
    assert len(reader.pages[0].images) >= 1  # the top-down height picture
    text = _text(out)
    for needle in (
        "Grain truck sampling record",
        "Run 1",
        "Station",
        "lane-2",
        "Time (UTC)",
        f"{now:%Y-%m-%d %H:%M:%S}",
        "Operator",
        "Ann",
        "Truck id",
        "LU B 12345",
        "PASS",
        "Length 12.96 m",
        "Width 2.55 m",
        "Top view",
        "compartment outline",
        "safe zone",
        "surface (m)",
        "depth limit (m)",
        "2.10 1.25 sampled",  # point 1: surface, depth limit, the arm's word
        "fault 7",  # the last point
        "NOT VERIFIED",
        "Quality checks",
        "scanner returns per square degree 55 ≥ 40 ok",
        "side panel: line RMS (m) 0.0178 ≤ 0.05 ok",
        "rear panel: covered share of its length 0.31 ≥ 0.5 did not pass",
        "a_new_check 2.5 ≤ 3 ok",  # a check this report has no words for: its name
        "Inspector",
        "Page 1 of 1",
    ):
        assert needle in text, needle
    assert "side panel: walk ends" not in text  # a check with nothing to show is left out
    assert "inliers" not in text  # no raw key=value dump of quality any more
    assert not list(tmp_path.glob(".*.part"))


def test_sampling_columns_only_when_the_result_has_them(
    sqlite_db: HistoryDatabase, tmp_path: Path
) -> None:
    record = get_run(sqlite_db, _sent_run(sqlite_db, None, depth=False))
    text = _text(render_report(record, tmp_path / "a.pdf"))
    assert "Sampling points" in text and "sampled" in text and "fault 7" in text
    assert "surface (m)" not in text and "depth limit" not in text
    assert "Truck id" in text and "not given" in text
    assert "not known:" in text  # no verification state was given
    header, rows = sampling_table(record, lambda s: s)
    assert header == ["#", "x (m)", "y (m)", "Arm"] and len(rows) == 5
    np.testing.assert_allclose(
        [[float(r[1]), float(r[2])] for r in rows], record.overlay["sampling"], atol=0.006
    )


def test_the_report_in_chinese(sqlite_db: HistoryDatabase, tmp_path: Path) -> None:
    from truckloc_gui.report_i18n import report_translator

    zh = report_translator("zh_CN")
    run_id = _sent_run(sqlite_db, None, depth=True, truck_id="京A12345", operator="李明")
    out = render_report(get_run(sqlite_db, run_id), tmp_path / "zh.pdf", translate=zh)
    text = _text(out)
    for needle in (
        "粮食车辆扦样记录",
        "第 1 次作业",
        "站点",
        "操作员",
        "李明",
        "车牌号/票号",
        "京A12345",
        "合格",
        "长度 12.96 m",
        "宽度 2.55 m",
        "俯视图",
        "粮面 (m)",
        "深度极限 (m)",
        "已扦样",
        "故障 7",
        "站点校验",
        "未知",
        "质量检查",
        "侧板：直线均方根 (m) 0.0178 ≤ 0.05 通过",
        "未通过",
        "检验员",
        "第 1 页，共 1 页",
    ):
        assert needle in text, needle
    assert "Grain truck" not in text and "Quality checks" not in text


def test_every_report_text_has_its_chinese() -> None:
    from truckloc_gui.i18n_zh import ZH_CN
    from truckloc_gui.report_i18n import report_translator

    zh = report_translator("zh_CN")
    texts = all_texts()
    assert set(texts) <= set(ZH_CN)
    assert [t for t in texts if zh(t) != ZH_CN[t]] == []  # the shipped .qm holds them all
    assert report_translator("en")("Station") == "Station"


def test_the_refusal_reason_in_chinese(sqlite_db: HistoryDatabase, tmp_path: Path) -> None:
    """A refused run's reason is said from its registered id and figures (core.reasons);
    without a translation the English sentence stands."""
    import core.checks  # noqa: F401  (registers the reasons)
    from core.reasons import REASONS
    from truckloc_gui.report_i18n import report_translator

    failed = make_result(ok=False)
    failed["error_id"], failed["error_args"] = "too_sparse", {"found": 21.6, "need": 40.0}
    failed["error"] = REASONS["too_sparse"].format(found=21.6, need=40.0)
    run = record_run(
        sqlite_db, failed, station="l", site_text="x", decision="failed", operator="Bo"
    )
    zh = _text(render_report(get_run(sqlite_db, run), tmp_path / "zh.pdf",
                             translate=report_translator("zh_CN")))  # fmt: skip
    assert "拒绝：扫描点太稀疏" in zh and "21.6" in zh and "40" in zh
    en = _text(render_report(get_run(sqlite_db, run), tmp_path / "en.pdf"))
    assert "REFUSED: The scan is too sparse to judge: 21.6 returns" in en
    failed["error_id"] = "no_such_reason"
    other = record_run(
        sqlite_db, failed, station="l", site_text="x", decision="failed", operator="Bo"
    )
    zh2 = _text(render_report(get_run(sqlite_db, other), tmp_path / "zh2.pdf",
                              translate=report_translator("zh_CN")))  # fmt: skip
    assert "拒绝：The scan is too sparse" in zh2


def test_verification_state_at_the_runs_time(db: HistoryDatabase, technician: object) -> None:
    from records import record_verification

    assert verification_at(db, T0).last is None
    record_verification(
        db, technician, reference="REF-1", tape_length=12.0, tape_width=2.5,
        measured_length=12.012, measured_width=2.5, at=T0 - timedelta(days=10),
    )  # fmt: skip
    record_verification(
        db,
        technician,
        reference="REF-2",
        tape_length=12.0,
        tape_width=2.5,
        measured_length=12.5,
        measured_width=2.5,
        at=T0 - timedelta(days=5),
    )  # fmt: skip  (a failed one: the passing one before it still counts)
    state = verification_at(db, T0)
    assert state.current and state.last is not None and state.last.reference == "REF-1"
    text, good = verification_text(state, lambda s: s)
    assert good and "REF-1" in text and "deviation 1.2 cm" in text and "Tech One" in text
    late = verification_at(db, T0 + timedelta(days=200))
    text, good = verification_text(late, lambda s: s)
    assert not late.current and not good and text.startswith("OVERDUE")
    assert verification_at(db, T0 - timedelta(days=20)).last is None  # none before it yet


def test_report_without_scan_and_for_a_failed_run(
    sqlite_db: HistoryDatabase, tmp_path: Path
) -> None:
    ok = record_run(
        sqlite_db, make_result(), station="l", site_text="x", decision="refused", operator="Bo"
    )
    failed = record_run(
        sqlite_db,
        make_result(ok=False),
        station="l",
        site_text="x",
        decision="failed",
        operator="Bo",
    )
    assert load_run_scan(get_run(sqlite_db, ok)) is None
    out = render_report(get_run(sqlite_db, ok), tmp_path / "a.pdf")
    text = _text(out)
    assert "outline only" in text and len(PdfReader(out).pages[0].images) == 0
    assert "not sent" in text and "refused" in text
    assert "Quality figures" in text  # an older result: its plain figures
    out2 = render_report(get_run(sqlite_db, failed), tmp_path / "b.pdf")
    text2 = _text(out2)
    assert "REFUSED: no rear panel found" in text2 and "refused" in text2
    assert "no sampling points: the truck was not located" in text2
    with pytest.raises(InputError, match=r"\.pdf"):
        render_report(get_run(sqlite_db, ok), tmp_path / "a.png")


def test_height_image_keeps_the_highest_point_per_cell() -> None:
    pts = np.array([[0.01, 0.01, 0.5], [0.02, 0.02, 1.5], [0.12, 0.01, 0.2]])
    img = height_image(pts, (0.0, 0.2, 0.0, 0.1), cell=0.1)
    assert img.shape == (1, 2)
    np.testing.assert_allclose(img, [[1.5, 0.2]])


def test_a_long_plan_and_table_go_on_to_a_second_page(
    sqlite_db: HistoryDatabase, tmp_path: Path
) -> None:
    result = make_result(count=32)
    result["quality"] = {
        "checks": [
            {"name": f"check_{i:02d}", "figure": 0.01 * i, "threshold": 1.0, "fired": False}
            for i in range(40)
        ]
    }
    run_id = record_run(
        sqlite_db, result, station="l", site_text="x", decision="refused", operator="Bo"
    )
    out = render_report(get_run(sqlite_db, run_id), tmp_path / "long.pdf")
    reader = PdfReader(out)
    assert len(reader.pages) == 2
    text = _text(out)
    assert "check_00" in text and "check_39" in text and "(continued)" in text
    assert "Page 2 of 2" in text
    rows = [line for line in text.splitlines() if line.endswith("not sent")]
    assert len(rows) == 32  # every sampling point once
