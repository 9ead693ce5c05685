"""Dense clutter layouts (packed, rings, rows): deterministic, on the table, graspable, gaps as asked."""

from __future__ import annotations

import math

import pytest

from tmp_idan_cli.schema.clutter import TableFull, generate_clutter
from tmp_idan_cli.schema.scenario import (
    DEFAULT_TABLE,
    MAX_GRASP_WIDTH,
    OVERLAP_CLEARANCE,
    Clutter,
    Layout,
    TargetPlacement,
    usable_area,
)
from tmp_idan_cli.schema.scenario_geometry import footprint, gap, inside

LATTICES = (Layout.PACKED, Layout.RINGS, Layout.ROWS)
GAP = (0.006, 0.012)


def _nearest_gaps(objects) -> list[float]:  # type: ignore[no-untyped-def]
    prints = [footprint(o) for o in objects]
    return [min(gap(a, b) for b in prints if b is not a) for a in prints]


@pytest.mark.parametrize("layout", LATTICES)
@pytest.mark.parametrize("count", (7, 20, 64))
def test_lattices_are_deterministic_on_table_graspable_and_apart(layout: Layout, count: int) -> None:
    spec = Clutter(count=count, layout=layout, gap=GAP, target=TargetPlacement.CENTER)
    first = generate_clutter(spec, 5, DEFAULT_TABLE)
    assert first == generate_clutter(spec, 5, DEFAULT_TABLE)
    assert first != generate_clutter(spec, 6, DEFAULT_TABLE)
    assert len({o.id for o in first.objects}) == count
    xs, ys = usable_area(DEFAULT_TABLE)
    assert all(inside(footprint(o), xs, ys) and o.grasp_width <= MAX_GRASP_WIDTH for o in first.objects)
    # no two closer than the smallest gap asked for (less 1 mm: positions are rounded to 0.1 mm)
    assert min(_nearest_gaps(first.objects)) >= GAP[0] - 0.001
    assert [o.id for o in first.objects if o.color == "red"] == [first.target]


def test_packed_objects_stand_their_drawn_gap_from_a_neighbour() -> None:
    generated = generate_clutter(Clutter(count=40, layout=Layout.PACKED, gap=GAP), 3, DEFAULT_TABLE)
    # each object slid in until it stood its gap from one already placed: nearest gaps in range
    nearest = _nearest_gaps(generated.objects)
    assert all(GAP[0] - 0.001 <= g <= GAP[1] + 0.0015 for g in nearest), nearest


def test_packed_grows_outward_from_a_centred_target() -> None:
    generated = generate_clutter(Clutter(count=30, layout=Layout.PACKED, target=TargetPlacement.CENTER), 2,
                                 DEFAULT_TABLE)
    (x0, x1), (y0, y1) = usable_area(DEFAULT_TABLE)
    target = next(o for o in generated.objects if o.id == generated.target)
    assert target.position == ((x0 + x1) / 2, (y0 + y1) / 2)
    # 30 objects in a lattice of ~5 cm pitch: all within three rings of the target
    assert max(math.dist(o.position, target.position) for o in generated.objects) < 0.2


def test_rings_hold_six_k_objects_with_gaps_widening_outward() -> None:
    spec = Clutter(count=1 + 6 + 12, layout=Layout.RINGS, gap=(0.005, 0.03), target=TargetPlacement.CENTER)
    generated = generate_clutter(spec, 4, DEFAULT_TABLE)
    target = next(o for o in generated.objects if o.id == generated.target)
    distances = sorted(math.dist(o.position, target.position) for o in generated.objects if o is not target)
    inner, outer = distances[:6], distances[6:]
    assert max(inner) - min(inner) < 1e-3 and max(outer) - min(outer) < 1e-3  # two circles
    assert min(outer) - max(inner) > max(inner)  # the second ring's gap is the wider one


def test_rows_fill_from_the_back_with_the_target_in_the_back_row() -> None:
    spec = Clutter(count=40, layout=Layout.ROWS, gap=GAP, target=TargetPlacement.BACK)
    generated = generate_clutter(spec, 8, DEFAULT_TABLE)
    xs = [o.position[0] for o in generated.objects]
    assert xs == sorted(xs, reverse=True) or max(xs[:5]) > min(xs[-5:])  # id order is back to front
    target = next(o for o in generated.objects if o.id == generated.target)
    assert target.position[0] >= max(xs) - 0.01 and abs(target.position[1]) <= 0.15


def test_rows_that_cannot_fit_raise_table_full() -> None:
    with pytest.raises(TableFull) as full:
        generate_clutter(Clutter(count=150, layout=Layout.ROWS, gap=(0.05, 0.06)), 1, DEFAULT_TABLE)
    assert 0 < full.value.placed < 150


def test_scatter_ignores_the_lattice_default_gap_and_keeps_its_clearance() -> None:
    spec = Clutter(count=20, target=TargetPlacement.CENTER)
    generated = generate_clutter(spec, 1, DEFAULT_TABLE)
    assert min(_nearest_gaps(generated.objects)) >= spec.clearance > OVERLAP_CLEARANCE
    target = next(o for o in generated.objects if o.id == generated.target)
    (x0, x1), (y0, y1) = usable_area(DEFAULT_TABLE)
    assert target.position == ((x0 + x1) / 2, (y0 + y1) / 2)


@pytest.mark.parametrize("count", (4, 20, 64))
def test_columns_put_the_target_at_the_back_with_finger_wide_lanes(count: int) -> None:
    spec = Clutter(count=count, layout=Layout.COLUMNS)
    first = generate_clutter(spec, 7, DEFAULT_TABLE)
    assert first == generate_clutter(spec, 7, DEFAULT_TABLE) and len(first.objects) == count
    xs, ys = usable_area(DEFAULT_TABLE)
    assert all(inside(footprint(o), xs, ys) for o in first.objects)
    target = next(o for o in first.objects if o.id == first.target)
    # the target in the back row: nothing stands behind it
    assert all(o.position[0] <= target.position[0] + 0.005 for o in first.objects)
    in_front = [o for o in first.objects if o is not target and abs(o.position[1] - target.position[1]) < 0.01]
    assert len(in_front) >= {4: 1, 20: 3, 64: 4}[count]  # more objects, more of them in front of the target
    # beside one another, objects stand a lane apart (a finger fits); behind one another, the clearance
    for a in first.objects:
        for b in first.objects:
            if a is not b and abs(a.position[0] - b.position[0]) < 0.01:
                assert gap(footprint(a), footprint(b)) >= 0.025 - 0.007
            elif a is not b:
                assert gap(footprint(a), footprint(b)) >= 0.02 - 0.007


def test_columns_refuse_a_count_the_table_cannot_hold() -> None:
    with pytest.raises(TableFull):
        generate_clutter(Clutter(count=150, layout=Layout.COLUMNS), 1, DEFAULT_TABLE)
