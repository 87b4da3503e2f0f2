"""Part loads, heaps and empty compartments: the pattern is laid over the stretch of the length
where grain was seen deep enough, never over bare floor; custom positions stay where the depot
wrote them; an empty compartment is refused as empty."""

from __future__ import annotations

import numpy as np
import pytest
from sampling_clouds import C1, FLOOR, LENGTH, WIDTH, Compartment

from core.reasons import Reason
from core.sampling_config import SamplingConfig
from core.sampling_load import load_extent
from core.sampling_plan import EMPTY, SHALLOW, SamplingPlan3D, plan_sampling
from core.sampling_surface import CELL, INSET

GRAIN = 2.2
SLOPE = np.tan(np.radians(25.0))  # a part load's free end, at grain's angle of repose
RUNOUT = (GRAIN - FLOOR) / SLOPE  # m: how far the free end's slope reaches past the flat top


def _part_load(l0: float, l1: float, seed: int = 1) -> Compartment:
    """Grain at GRAIN over l0..l1 (its free ends sloping down to the floor), the bare floor
    seen elsewhere (everywhere when l1 <= l0), and the scanned side panel's face."""
    comp = Compartment(rng=np.random.default_rng(seed))
    rng = comp.rng
    n = 20_000 * int(LENGTH * WIDTH)
    wl = rng.uniform([0.05, 0.05], [WIDTH - 0.05, LENGTH - 0.05], (n, 2))
    a = wl[:, 1]
    out = np.maximum(np.maximum(l0 - a, a - l1), 0.0)
    out = np.where(l0 <= 0.0, np.maximum(a - l1, 0.0), out)  # a load against the rear panel
    out = np.where(l1 >= LENGTH, np.maximum(l0 - a, 0.0), out)  # against the front panel
    if l1 <= l0:  # no grain: the floor alone
        out = np.full(n, np.inf)
    z = np.maximum(GRAIN - SLOPE * out, FLOOR) + rng.normal(0.0, 0.01, n)
    comp.parts.append(np.column_stack([C1[0] + wl[:, 0], C1[1] + a, z]))
    return comp.add_side_face()


def _cfg(**kw) -> SamplingConfig:
    kw.setdefault("pattern", "stratified")
    kw.setdefault("seed", 5)
    kw.setdefault("floor_above_edge", FLOOR - 1.12)
    return SamplingConfig(**kw)


def _plan(comp: Compartment, **kw) -> SamplingPlan3D | Reason:
    return plan_sampling(comp.cloud(), comp.corners, _cfg(**kw))


def _l(points: np.ndarray) -> np.ndarray:
    return points[:, 1] - C1[1]


@pytest.mark.parametrize(
    ("name", "l0", "l1"),
    [("rear part", 0.0, 2.5), ("front part", 3.2, LENGTH), ("middle", 2.0, 4.2)],
)
@pytest.mark.parametrize("pattern", ["stratified", "random", "five-point", "grid"])
def test_a_part_load_is_planned_over_its_grain(name: str, l0: float, l1: float, pattern: str):
    comp = _part_load(l0, l1)
    kw = {"rows": 3, "columns": 1} if pattern == "grid" else {}
    plan = _plan(comp, pattern=pattern, **kw)
    assert isinstance(plan, SamplingPlan3D), f"{name}: {plan}"
    # every point on grain at full depth (within the flat top, or on its repose slope)
    assert np.all(plan.surface_z > FLOOR + 0.1 + 0.05), plan.surface_z
    assert np.all(_l(plan.points) >= l0 - RUNOUT) and np.all(_l(plan.points) <= l1 + RUNOUT)
    e0, e1 = plan.info["load_extent"]
    assert e0 <= max(l0, INSET) + 0.05 + 0.1 and e0 >= l0 - RUNOUT - 0.1
    assert e1 >= min(l1, LENGTH - INSET) - 0.05 - 0.1 and e1 <= l1 + RUNOUT + 0.1
    p0, p1 = plan.info["pattern_extent"]
    assert p0 >= 0.2 - 1e-6 and p1 <= LENGTH - 0.2 + 1e-6 and p0 >= e0 - 1e-6 and p1 <= e1 + 1e-6


def test_the_stratified_cells_spread_over_the_load_not_the_compartment() -> None:
    plan = _plan(_part_load(3.0, LENGTH), count=4)
    assert isinstance(plan, SamplingPlan3D), plan
    l_pos = np.sort(_l(plan.points))
    p0, p1 = plan.info["pattern_extent"]
    cells = np.linspace(p0, p1, 5)
    assert np.all((l_pos >= cells[:-1] - 1e-6) & (l_pos <= cells[1:] + 1e-6)), (l_pos, cells)


def test_custom_positions_stay_over_the_whole_compartment() -> None:
    """The depot's own places are not moved onto the load: one over bare floor is refused."""
    comp = _part_load(3.0, LENGTH)
    plan = _plan(comp, pattern="custom", positions=[(0.1, 0.5), (0.8, 0.5)], max_move=0.3)
    assert isinstance(plan, Reason) and plan.id == SHALLOW and "point 1" in plan.text
    ok = _plan(comp, pattern="custom", positions=[(0.7, 0.5), (0.9, 0.5)], max_move=0.3)
    assert isinstance(ok, SamplingPlan3D), ok
    zone = LENGTH - 0.4
    assert np.allclose(_l(ok.points), 0.2 + zone * np.array([0.7, 0.9]), atol=0.31)


def test_an_empty_compartment_is_refused_as_empty() -> None:
    comp = _part_load(0.0, 0.0)  # the floor alone
    plan = _plan(comp)
    assert isinstance(plan, Reason) and plan.id == EMPTY, plan
    assert plan.text.startswith("The compartment looks empty: no grain deeper than 0.05 m")


def test_a_spill_on_the_floor_is_not_a_load() -> None:
    """A few centimetres of grain left on the floor is not deep enough to sample: still empty;
    a heap a probe can take is a load."""
    comp = _part_load(0.0, 0.0)
    comp.add_box((0.3, 2.0, FLOOR), (2.0, 3.0, FLOOR + 0.1), n=20_000)
    plan = _plan(comp)
    assert isinstance(plan, Reason) and plan.id == EMPTY, plan


def test_load_extent_leaves_out_specks() -> None:
    loaded = np.zeros((100, 40), dtype=bool)
    loaded[10:60, 5:10] = True
    loaded[80:82, :] = True  # a speck shorter than MIN_RUN
    e0, e1 = load_extent(loaded)
    assert e0 == pytest.approx(INSET + 10 * CELL) and e1 == pytest.approx(INSET + 60 * CELL)
    assert load_extent(np.zeros((10, 10), dtype=bool)) is None
