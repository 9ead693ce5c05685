"""A handover whose giver opens its fingers into the taker's must not leave both arms pinned.

Seen on side-only-64 on a deeper table: the left arm picked a box from the side, the right arm took
it from above, and the left fingers, opening, went 2.5-3.2 mm into the right ones.  Every later
query of either arm failed on its first check, and the right hand kept the box to the end of the
run.  Real parts: Baxter in PyBullet, OMPL; the outcome is read from the simulator.
"""

from __future__ import annotations

from interface_scenes import LIMITS
from scene_objects import box

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.schema.scenario import GraspKind, Scene
from tmp_idan_cli.task_planner.protocol import AckStatus, Task
from tmp_idan_cli.tmp_interface.interface import TmpInterface

# that box, as the scatter generated it (3.1 x 3.4 x 10.8 cm, yaw 0.836)
SCENE = Scene(objects=(box("box", (0.5253, 0.0640), size=(0.0311, 0.0341, 0.1083), yaw=0.836, color="red"),),
              target="box", limits=LIMITS, seed=164, grasps=(GraspKind.SIDE,))


def test_the_taker_grips_clear_of_the_givers_opened_fingers() -> None:
    with TmpInterface(SCENE) as tmpi:
        tk = tmpi.toolkit
        assert tmpi.execute(Task("pick", "box", Arm.LEFT)).status is AckStatus.SUCCESS
        assert tmpi.execute(Task("handover", "box", Arm.LEFT, Arm.RIGHT)).status is AckStatus.SUCCESS
        tk.refresh()
        for arm in Arm:  # neither hand in the other: the next queries can start
            assert tk.valid(arm, tk.kb.arm_joints(arm)), arm
        assert tmpi.execute(Task("place", "box", Arm.RIGHT, Place.STORAGE)).status is AckStatus.SUCCESS
        tk.refresh()
        assert tk.kb.location("box") is Location.STORAGE
