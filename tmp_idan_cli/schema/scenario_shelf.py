"""Schema layer: checks of a shelf board (``table.ceiling``) against the objects and the robot.

Beneath the board a carried object rises ``SHELF_RISE`` off the table and slides out horizontally
before it lifts, so the board must clear the tallest object by that rise and a margin; the board
must also clear Baxter's hands in their home pose, where every run starts.  Top grasps cannot
happen beneath it: asking for them is legal but only side grasps will be used (a warning).
"""

from __future__ import annotations

from tmp_idan_cli.errors import Problem, Severity
from tmp_idan_cli.robot.baxter import HOME_HANDS_AREA, HOME_HANDS_LOWEST_Z
from tmp_idan_cli.schema.scenario import (
    SHELF_BOARD_THICKNESS,
    SHELF_MARGIN,
    SHELF_RISE,
    Box,
    Cylinder,
    GraspKind,
    ScenarioFile,
)
from tmp_idan_cli.schema.yaml_positions import YamlDocument


def _board_over_home_hands(scenario: ScenarioFile) -> bool:
    (x0, x1), (y0, y1) = scenario.table.x_range, scenario.table.y_range
    (hx0, hx1), (ay0, ay1) = HOME_HANDS_AREA
    over_left, over_right = y0 < ay1 and ay0 < y1, y0 < -ay0 and -ay1 < y1
    return x0 < hx1 and hx0 < x1 and (over_left or over_right)


def shelf_problems(scenario: ScenarioFile, objects: tuple[Cylinder | Box, ...], doc: YamlDocument) -> list[Problem]:
    """``objects`` are the materialised ones (none when they could not be generated)."""
    ceiling = scenario.table.ceiling
    if ceiling is None:
        return []
    key = ("table", "ceiling")
    out = []
    needed = SHELF_RISE + SHELF_MARGIN
    too_tall = sorted((o for o in objects if o.height + needed > ceiling + 1e-12),
                      key=lambda o: (-o.height, o.id))
    if too_tall:
        tallest = too_tall[0]
        more = f" ({len(too_tall)} objects are too tall)" if len(too_tall) > 1 else ""
        out.append(doc.problem(key, f"the shelf board {ceiling:g} m above the table is too low for "
                               f"'{tallest.id}' ({tallest.height:g} m tall): carrying an object out beneath it "
                               f"needs its height plus {needed:g} m{more}"))
    top = scenario.table.height + ceiling + SHELF_BOARD_THICKNESS
    if top > HOME_HANDS_LOWEST_Z and _board_over_home_hands(scenario):
        out.append(doc.problem(key, f"the shelf board's top at z = {top:.3f} would cut through Baxter's hands in "
                               f"their home pose (down to z = {HOME_HANDS_LOWEST_Z:g} over x "
                               f"{HOME_HANDS_AREA[0][0]:g}..{HOME_HANDS_AREA[0][1]:g}): lower the ceiling or the "
                               "table"))
    if GraspKind.SIDE not in scenario.grasps:
        out.append(doc.problem(("grasps",), "no grasp is possible beneath a shelf board with top grasps only: "
                               "add 'side' (table.ceiling is set)"))
    elif GraspKind.TOP in scenario.grasps:
        out.append(doc.problem(key, "top grasps are impossible beneath a shelf board: only side grasps will "
                               "be used (write 'grasps: [side]' to say so)", severity=Severity.WARNING))
    return out
