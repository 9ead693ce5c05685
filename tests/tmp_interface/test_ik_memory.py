"""The toolkit's IK memory: a repeated solve is a look-up with the very same answer."""

from __future__ import annotations

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.tmp_interface import motions
from tmp_idan_cli.tmp_interface.grasps import GraspAccess, grasp_candidates
from tmp_idan_cli.world.ik import solve_ik


def test_a_repeated_solve_is_looked_up_and_answers_as_a_fresh_one(free_scene, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    tk = free_scene.toolkit
    o = tk.kb.obj("red")
    seed = tk.kb.arm_joints(Arm.LEFT)
    poses = [g.pose for g in grasp_candidates(o.spec, o.position, o.yaw, Arm.LEFT, GraspAccess.of(free_scene.scene))]
    first = [tk.ik(Arm.LEFT, pose, seed) for pose in poses]
    assert any(q is not None for q in first) and any(q is None for q in first)  # answers and failures both kept
    assert first == [solve_ik(tk.world, Arm.LEFT, pose, seed) for pose in poses]

    solved: list[object] = []
    monkeypatch.setattr(motions, "solve_ik", lambda *args: solved.append(args) or None)
    assert [tk.ik(Arm.LEFT, pose, seed) for pose in poses] == first
    assert solved == []
    moved_seed = tuple(v + 0.01 for v in seed)  # another seed is another question
    tk.ik(Arm.LEFT, poses[0], moved_seed)
    assert len(solved) == 1
