"""Scene perception: the ``camera`` perception — what the knowledge base learns from the head camera.

Algorithm 1's RequestSP: every observation takes a new picture (when the simulation has moved on
since the last one) and measures every object it shows.  An object enters the knowledge base the
first time it is seen, with its measured position, yaw and size; an object hidden behind taller
ones stays unknown until a removal reveals it.  Ids come from the detector (the segmentation
mask's instances) and so stay stable across frames.  After that:

- an object seen now takes the new measurement; its size is the one measured in the view that
  showed most of its top face (a size does not change; an occluded view underestimates it);
- an object in a gripper is where the arm's kinematics put it (read from the simulator), as is an
  object released out of the camera's view (storage and goal lie beside the table): the robot
  knows where it put it down;
- an object seen before and hidden now keeps its last measurement;
- an object seen before whose place a picture now sees through is gone (``vacated.py``): knocked
  off the table, out of every view.  It leaves the knowledge base (the planning copy no longer has
  a body there, no skill is sent for it) until a picture shows it again.

Under a shelf board the head camera sees none of the table: the wrist cameras look instead.  Each
arm in turn holds its hand camera at its look pose in front of the shelf's opening (the TMP
interface plans and executes that motion, ``hand_look``), the picture is measured from the side
(``measure.py``), and the arm goes back.  An object a view cuts at the image's edge is taken from
the other view; the table hidden from both views is where an unseen target may stand.
"""

from __future__ import annotations

import contextlib
import math
import time
from typing import TYPE_CHECKING, Any, Iterator

from tmp_idan_cli.perception.hand_views import link_view
from tmp_idan_cli.perception.head_camera import HeadCamera
from tmp_idan_cli.perception.measure import Measurement, measure_frame
from tmp_idan_cli.perception.quality import QualityLog
from tmp_idan_cli.perception.scene_perception import Location, ObjectObservation, Observation, ScenePerception
from tmp_idan_cli.perception.vacated import gone_from_view
from tmp_idan_cli.robot import baxter
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Box, Cylinder, Scene, SceneObject

if TYPE_CHECKING:
    from contextlib import AbstractContextManager
    from typing import Callable

    import numpy as np

    from tmp_idan_cli.perception.head_camera import Frame
    from tmp_idan_cli.perception.measure import FrameMeasurement
    from tmp_idan_cli.perception.protocol import FirstSeen
    from tmp_idan_cli.world.simulation import Simulation

FALLEN_HEIGHT_RATIO = 0.6  # a top this much lower than the object's height: it lies on its side
# The search for an unseen object: table points hidden from the camera at this height above the
# top, with room for an object 4 cm across (two grid cells hidden on every side of the point).
PROBE_HEIGHT = 0.04
GRID_STEP = 0.01
ROOM_CELLS = 2
HIDDEN_BY = 0.01  # m: something this much nearer along the ray hides the point
# The wrist cameras' pictures: 640 × 400 pixels over 90° × 64°, wide enough that the two halves of
# a 0.9 m shelf overlap at its front row from 0.33 m away (the head camera's 71° left a gap).
HAND_ROWS = 400
HAND_FOCAL_PIXELS = 320.0


class CameraPerception:
    mode = "camera"

    def __init__(self, sim: Simulation, scene: Scene, *, depth_noise: float = 0.0, seed: int = 0,
                 on_first_seen: FirstSeen | None = None):
        self.sim, self.scene = sim, scene
        self.truth = ScenePerception(sim, scene)  # held objects, placements out of view, the error metrics
        self.camera = HeadCamera(sim, scene, depth_noise=depth_noise, seed=seed)
        self.depth_noise = depth_noise
        self.shapes = {o.id: o.shape for o in scene.objects}
        self.on_first_seen = on_first_seen
        self.known: dict[str, ObjectObservation] = {}
        self.best: dict[str, Measurement] = {}  # the view with the most top-face pixels, per object
        self.moved_unseen: set[str] = set()  # handled by the robot since the camera last saw them
        self.gone: set[str] = set()  # seen before, and their places seen empty since
        self.first_seen: dict[str, int] = {}  # object → index of the observation that first showed it
        self.log = QualityLog(total=len(scene.objects))
        self.observations = 0
        self.frame: Frame | None = None
        self._frame_key: tuple[Any, ...] | None = None
        self._last: Observation | None = None
        # Set by the TMP interface when the scene has a shelf board: moves an arm's hand camera to
        # its look pose for the duration (False: it could not); ``look_problems`` says why not.
        self.hand_look: Callable[[Arm], AbstractContextManager[bool]] | None = None
        self.look_problems: Callable[[], list[str]] = lambda: []
        # False while a skill runs: a look between its steps would swing an arm out of a grasp or
        # a release (it knocked just-placed objects over); the skill's own checks then read the
        # objects it handled from the arm's record, and the next look follows the action.
        self.looks_allowed = True
        self.hand_views = 0
        self.picture_cpu_s: list[float] = []  # per hand-camera picture: render and measurement, CPU

    @property
    def under_board(self) -> bool:
        return self.scene.shelf_board is not None

    def use_hand_look(self, look: Callable[[Arm], AbstractContextManager[bool]], problems: Callable[[], list[str]]) -> None:
        """The TMP interface's look (it moves an arm to its look pose, for the duration) and why the
        last looks could not be taken."""
        self.hand_look, self.look_problems = look, problems

    @contextlib.contextmanager
    def looks_paused(self) -> Iterator[None]:
        """No look while a skill runs (see ``looks_allowed``)."""
        self.looks_allowed = False
        try:
            yield
        finally:
            self.looks_allowed = True

    def close(self) -> None:
        self.camera.close()

    def quality(self) -> dict[str, Any]:
        return self.log.to_json(self.mode, self.depth_noise)

    def seen(self, object_id: str) -> bool:
        return object_id in self.first_seen

    def never_saw(self, target: str) -> str:
        """Which camera never saw the target, and why a look was not taken, for the run's status."""
        if not self.under_board:
            return f"the head camera never saw the target {target!r}"
        problems = self.look_problems()
        return f"the hand cameras never saw the target {target!r}" + (f" ({'; '.join(problems)})" if problems else "")

    # ----- one observation ----------------------------------------------------------------------
    def observe(self) -> Observation:
        sim = self.sim
        held = {oid: arm for arm in Arm if (oid := sim.holding(arm)) is not None}
        key = (sim.sim_time, tuple(sorted(held)))
        arms = {arm: self.truth.observe_arm(arm) for arm in Arm}  # proprioception, not the camera
        if self._last is not None and key == self._frame_key:
            return Observation(self._last.objects, arms, self._last.hidden, self._last.gone)  # nothing moved: same picture
        if self.under_board and self.hand_look is None:
            return Observation({}, arms, ())  # before the arms can move: nothing seen yet
        if self.under_board and not self.looks_allowed:
            return self._without_looking(held, arms)
        started = time.perf_counter()
        self.camera.mirror(sim, set(held))
        # where the objects the robot has not handled since should be seen again
        remembered = [o for oid, o in self.known.items() if oid not in held and oid not in self.moved_unseen]
        if self.under_board:
            measured, hidden_grid, vacated = self._hand_views(remembered)
            arms = {arm: self.truth.observe_arm(arm) for arm in Arm}  # back from their looks
        else:
            frame = self.frame = self.camera.capture()
            measured = measure_frame(self.camera, frame, self.shapes, self.depth_noise, self.scene.table.height)
            hidden_grid = self._hidden_from_camera(frame, measured.table_z) if self.scene.target not in self.known else None
            vacated = gone_from_view(self.camera, frame, remembered)
        self.log.observation_s.append(time.perf_counter() - started)
        objects: dict[str, ObjectObservation] = {}
        newly_seen: list[str] = []
        for spec in self.scene.objects:
            oid = spec.id
            if oid in held:
                self.moved_unseen.add(oid)
                objects[oid] = self._proprioceptive(oid)
            elif oid in measured.objects and self._on_watched_table(measured.objects[oid]):
                self.moved_unseen.discard(oid)
                self.gone.discard(oid)
                objects[oid] = self._from_measurement(measured.objects[oid], measured.table_z)
                if oid not in self.first_seen:
                    self.first_seen[oid] = self.observations
                    newly_seen.append(oid)
            elif oid in self.moved_unseen and oid in self.known:
                objects[oid] = self._proprioceptive(oid)
            elif oid in self.known and oid in vacated:
                self.gone.add(oid)  # its place is seen empty: no longer known to be anywhere
            elif oid in self.known:
                objects[oid] = self.known[oid]
        if self.observations == 0:
            self.log.seen_at_start = len(measured.objects)
            self.log.target_seen_at_start = self.scene.target in measured.objects
        self.observations += 1
        self.known = objects
        # The key after the looks: the arms' own motions are not a change of the scene.
        self._frame_key = (sim.sim_time, tuple(sorted(held))) if self.under_board else key
        hidden = (self._hidden_table(hidden_grid, objects, measured.table_z)
                  if self.scene.target not in objects and hidden_grid is not None else ())
        self._last = Observation(objects, arms, hidden, frozenset(self.gone))
        for oid in newly_seen:
            if self.on_first_seen is not None:
                self.on_first_seen(oid, objects[oid])
        return self._last

    def _without_looking(self, held: dict[str, Arm], arms: dict[Arm, Any]) -> Observation:
        """What is known without a new picture: the last measurements, and the arm's record of the
        objects it holds or has handled since."""
        objects = dict(self.known)
        for oid in self.known.keys() | held.keys():
            if oid in held:
                self.moved_unseen.add(oid)
            if oid in self.moved_unseen:
                objects[oid] = self._proprioceptive(oid)
        hidden = self._last.hidden if self._last is not None else ()
        return Observation(objects, arms, hidden, frozenset(self.gone))

    def _hand_views(self, remembered: list[ObjectObservation]) -> tuple[FrameMeasurement, np.ndarray | None, set[str]]:
        """Both wrist cameras' pictures, measured and merged: per object the view that showed most
        of it, uncut by the image's edge; the table hidden from every view taken; the ``remembered``
        objects some view sees through."""
        from tmp_idan_cli.perception.measure import FrameMeasurement

        assert self.hand_look is not None
        found: dict[str, Measurement] = {}
        table_z: list[float] = []
        hidden = None
        vacated: set[str] = set()
        for arm in Arm:
            with self.hand_look(arm) as at_pose:
                if not at_pose:
                    continue
                wall, cpu = time.perf_counter(), time.process_time()
                eye, aim, up = link_view(*self.sim.link_pose(baxter.HAND_CAMERA_LINK[arm.value]))
                self.camera.look(eye, aim, up, HAND_ROWS, HAND_FOCAL_PIXELS)
                self.camera.side_view = True
                frame = self.frame = self.camera.capture()
                self.hand_views += 1
                m = measure_frame(self.camera, frame, self.shapes, self.depth_noise, self.scene.table.height)
                table_z.append(m.table_z)
                for oid, one in m.objects.items():
                    if one.at_border:
                        continue
                    if oid not in found or self._better(one, found[oid]):
                        found[oid] = one
                here = self._hidden_from_camera(frame, m.table_z)
                hidden = here if hidden is None else hidden & here
                vacated |= gone_from_view(self.camera, frame, remembered)
                self.log.picture_s.append(time.perf_counter() - wall)  # the arm's motions left out
                self.picture_cpu_s.append(time.process_time() - cpu)
        z = sum(table_z) / len(table_z) if table_z else self.scene.table.height
        return FrameMeasurement(z, found), hidden, vacated

    def _on_watched_table(self, m: Measurement) -> bool:
        """The camera watches the table: an object cut by the image's edge (say, on the storage pad
        at the picture's corner) is measured from part of it only, and is left to the arm's record."""
        return not m.at_border and self.scene.table.contains(*m.center)

    def _proprioceptive(self, oid: str) -> ObjectObservation:
        """The simulator's pose of an object the robot handled, with the size the camera measured."""
        truth = self.truth.observe_object(oid)
        known = self.known.get(oid)
        spec = known.spec if known is not None else truth.spec
        return ObjectObservation(spec, truth.position, truth.orientation, truth.yaw, truth.tilt,
                                 self.truth.classify(spec, truth.position, truth.orientation, truth.held_by),
                                 truth.held_by)

    def _better(self, m: Measurement, best: Measurement) -> bool:
        """Whether ``m``'s size should replace ``best``'s: it shows more of the object.  From the
        side a view that a nearer object cuts shows too narrow a footprint: an uncut one wins."""
        if self.under_board:
            return (m.complete, m.top_pixels) > (best.complete, best.top_pixels)
        return m.top_pixels > best.top_pixels

    def _from_measurement(self, m: Measurement, table_z: float) -> ObjectObservation:
        best = self.best.get(m.object_id)
        # A lying object shows a larger "top": its size must not replace the upright one's.
        lying = best is not None and m.height < FALLEN_HEIGHT_RATIO * best.height
        if best is None or (not lying and self._better(m, best)):
            best = self.best[m.object_id] = m
        truth_spec = self.scene.object(m.object_id)
        if m.shape == "box":
            lo, hi = sorted(best.size)
            extents = (hi, lo) if m.size[0] >= m.size[1] else (lo, hi)  # the current view's orientation
            spec: SceneObject = Box(id=m.object_id, shape="box", position=m.center,
                                    size=(extents[0], extents[1], best.height), yaw=m.yaw,
                                    color=truth_spec.color, mass=truth_spec.mass)
        else:
            spec = Cylinder(id=m.object_id, shape="cylinder", position=m.center, radius=best.radius,
                            height=best.height, color=truth_spec.color, mass=truth_spec.mass)
        position = (m.center[0], m.center[1], table_z + (m.height if lying else best.height) / 2)
        orientation = (0.0, 0.0, math.sin(m.yaw / 2), math.cos(m.yaw / 2))
        location = Location.FALLEN if lying else self.truth.classify(spec, position, orientation, None)
        true_pos, _ = self.sim.object_pose(m.object_id)
        self.log.measured(spec, position, truth_spec, true_pos)
        return ObjectObservation(spec, position, orientation, m.yaw, math.pi / 2 if lying else 0.0, location)

    def _table_grid(self, table_z: float) -> tuple[np.ndarray, tuple[int, int]]:
        """The table's probe points (N×3, GRID_STEP apart, PROBE_HEIGHT above its top) and the grid's shape."""
        import numpy as np

        table = self.scene.table
        xs = np.arange(table.center[0] - table.size[0] / 2, table.center[0] + table.size[0] / 2, GRID_STEP)
        ys = np.arange(table.center[1] - table.size[1] / 2, table.center[1] + table.size[1] / 2, GRID_STEP)
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        return np.c_[gx.ravel(), gy.ravel(), np.full(gx.size, table_z + PROBE_HEIGHT)], gx.shape

    def _hidden_from_camera(self, frame: Frame, table_z: float) -> np.ndarray:
        """Which probe points the camera's current view does not see (outside the picture counts as hidden)."""
        import numpy as np

        points, _ = self._table_grid(table_z)
        col, row, depth = self.camera.project(points)
        inside = (col >= 0) & (col < frame.depth.shape[1]) & (row >= 0) & (row < frame.depth.shape[0]) & (depth > 0)
        hidden = np.ones(len(points), dtype=bool) if self.under_board else np.zeros(len(points), dtype=bool)
        hidden[inside] = frame.depth[row[inside], col[inside]] < depth[inside] - HIDDEN_BY
        return hidden

    def _hidden_table(self, hidden_points: np.ndarray, objects: dict[str, ObjectObservation],
                      table_z: float) -> tuple[tuple[float, float], ...]:
        """Table points where an unseen object could stand: hidden from the camera, not under a known object."""
        import numpy as np

        points, shape = self._table_grid(table_z)
        hidden = hidden_points.copy()
        for o in objects.values():
            if o.location is Location.TABLE:
                near = np.hypot(points[:, 0] - o.position[0], points[:, 1] - o.position[1])
                hidden &= near > o.spec.footprint_radius + GRID_STEP
        grid = hidden.reshape(shape)
        # Room for the object searched for: the whole square of ROOM cells around a point is hidden.
        # (Every object has a small hidden strip behind it; a row of tall ones hides a wide area.)
        k = ROOM_CELLS
        padded = np.pad(grid, k, constant_values=False)
        roomy = grid.copy()
        for dr in range(-k, k + 1):
            for dc in range(-k, k + 1):
                roomy &= padded[k + dr:k + dr + grid.shape[0], k + dc:k + dc + grid.shape[1]]
        return tuple((float(x), float(y)) for x, y in points[roomy.ravel(), :2])
