"""An object resting against the open hand after a release must not pin the arm where it is.

Seen on shelf-30 with the camera: a box knocked off the shelf's edge leant on the left fingers,
5-8 mm into them in the planning copy; every later query of that arm started in collision and
failed on its first check, to the end of the run.  Real parts: Baxter in PyBullet, OMPL.
"""

from __future__ import annotations

from interface_scenes import LIMITS
from scene_objects import cylinder

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Scene
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.tmp_interface.motions import Episode
from tmp_idan_cli.tmp_interface.recovery import retreat_to_home
from tmp_idan_cli.world import baxter_model as bm

SCENE = Scene(objects=(cylinder("red", (0.62, -0.15), color="red"), cylinder("leaning", (0.70, 0.30), radius=0.012, height=0.03)),
              target="red", limits=LIMITS, seed=3)
FINGER = "l_gripper_l_finger"


def test_an_object_in_the_open_fingers_is_let_touch_them_as_the_hand_backs_away() -> None:
    with TmpInterface(SCENE) as tmpi:
        tk, sim = tmpi.toolkit, tmpi.sim
        # The left hand lowered off its home pose, and the cylinder come to rest in its fingers.
        down = tk.line(Arm.LEFT, tk.kb.arm_joints(Arm.LEFT), sim.gripper_pose(Arm.LEFT),
                       ((0.62, 0.25, 0.02), sim.gripper_pose(Arm.LEFT)[1]))
        assert down is not None
        tk.execute(Episode(), Arm.LEFT, down)
        finger, _ = sim.link_pose(FINGER)
        sim.p.resetBasePositionAndOrientation(sim.bodies.objects["leaning"], finger, (0, 0, 0, 1),
                                              physicsClientId=sim.client)
        tk.refresh()
        q = tk.kb.arm_joints(Arm.LEFT)
        assert not tk.valid(Arm.LEFT, q)  # the start every query of this arm would fail on
        with tk.world.saved():
            assert tk.world.touched_by_hand(Arm.LEFT, q) == {"leaning"}
        ep = Episode()
        retreat_to_home(tk, ep, Arm.LEFT)
        assert [(a.purpose, a.solved) for a in ep.attempts] == [("return home", True)]
        home = bm.home(Arm.LEFT)
        assert max(abs(a - b) for a, b in zip(sim.arm_config(Arm.LEFT), home)) < 0.05
        assert tk.valid(Arm.LEFT, tk.kb.arm_joints(Arm.LEFT))


def test_only_the_hand_counts_as_touching() -> None:
    with TmpInterface(SCENE) as tmpi:
        world, tk = tmpi.world, tmpi.toolkit
        q = tk.kb.arm_joints(Arm.LEFT)
        with world.saved():
            assert world.touched_by_hand(Arm.LEFT, q) == set()  # free at home
            elbow, _ = world.link_pose("left_lower_elbow")
            world.set_object_pose("leaning", (elbow, (0, 0, 0, 1)))
            assert world.touched_by_hand(Arm.LEFT, q) is None  # the arm itself in it: no allowance
