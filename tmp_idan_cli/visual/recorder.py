"""Visual output: ``--record FILE``, the run's physics execution as an MP4 or GIF video.

Frames are taken inside the simulation's stepping (``Simulation.add_step_hook``) at a fixed rate of
simulated time, so the video is the same for the same seed however loaded the machine is, and
planning pauses (no physics) take no frames.  Each frame carries a caption of the current task:
graph, hyper-arc, skill, object and arm.  Encoding: imageio with the ffmpeg binary shipped in the
imageio-ffmpeg wheel (MP4, H.264) or Pillow (GIF); neither needs a system binary.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.visual.frames import TARGET_MARK, Views, compose, take

VIDEO_SUFFIXES = (".mp4", ".gif")
FRAME_EVERY_STEPS = 48  # 240 Hz physics / 48 = a frame every 0.2 s of simulated time
PLAYBACK_FPS = 10  # played at 2x the simulated speed
MP4_SIZE = (320, 240)  # render time grows with pixels: 34 ms a frame here, 116 ms at 480x360
GIF_SIZE = (320, 240)


class VideoRecorder:
    """A run watcher: ``start`` hooks the simulation's stepping, events set the caption, ``finish`` encodes."""

    def __init__(self, path: Path):
        self.path = Path(path)
        # written beside the target and renamed when complete: a failed run leaves no half video
        self._part = self.path.with_name(f".{self.path.stem}.part{self.path.suffix}")
        self._done = False
        self.gif = self.path.suffix.lower() == ".gif"
        self.caption = "starting"
        self.frames = 0
        self._gif_frames: list[Any] = []
        self._writer: Any = None
        self.sim: Any = None
        self.views: Views | None = None

    def start(self, sim: Any) -> None:
        self.sim = sim
        width, height = GIF_SIZE if self.gif else MP4_SIZE
        self.views = Views.of(sim.scene, width, height, top_down=False)
        if not self.gif:
            import imageio.v2 as imageio

            # macro_block_size=1: our frame sizes are chosen even, no silent rescaling
            self._writer = imageio.get_writer(self._part, format="FFMPEG", fps=PLAYBACK_FPS, codec="libx264",
                                              pixelformat="yuv420p", quality=6, macro_block_size=1,
                                              ffmpeg_log_level="error")
        self._frame()
        sim.add_step_hook(FRAME_EVERY_STEPS, self._frame)

    def __call__(self, event: ev.PlanEvent) -> None:
        if isinstance(event, ev.TaskSent):
            t = event.task
            to = f" to {t.to.value}" if t.to is not None else ""
            self.caption = (f"G{event.graph}  {event.hyper_arc}  {t.skill} {t.object_id}{to}  ({t.arm.value} arm)"
                            f"  {event.step + 1}/{event.steps}")
        elif isinstance(event, ev.GraphEnded):
            self.caption = f"G{event.graph} ended: {event.terminal or event.status.value}"
        elif isinstance(event, ev.PlanFinished):
            self.caption = "target retrieved" if event.result.solved else f"stopped: {event.result.status.value}"

    def _frame(self) -> None:
        target = self.sim.scene.target
        shot = take(self.sim, self.views, f"t={self.sim.sim_time:5.1f}s  {self.caption}", only=(target,))  # type: ignore[arg-type]
        shot.marks = {target: TARGET_MARK}
        image = compose(shot, labels=False)
        image = image.crop((0, 0, image.width - image.width % 2, image.height - image.height % 2))
        self.frames += 1
        if self.gif:
            self._gif_frames.append(image.convert("P", palette=1, colors=128))  # 1: adaptive palette
        else:
            import numpy as np

            self._writer.append_data(np.asarray(image))

    def finish(self, solved: bool | None = None) -> list[Path]:
        """Take the last frame, unhook from the simulation and write the file."""
        if self.sim is None:
            return []
        self.sim.remove_step_hook(self._frame)
        self._frame()
        if self.gif:
            first, *rest = self._gif_frames
            first.save(self._part, save_all=True, append_images=rest, duration=int(1000 / PLAYBACK_FPS), loop=0,
                       optimize=True)
        else:
            self._writer.close()
            self._writer = None
        os.replace(self._part, self.path)
        self._done = True
        return [self.path]

    def abort(self) -> None:
        """Release the encoder and remove the partial file (no-op after ``finish``)."""
        if self.sim is not None:
            self.sim.remove_step_hook(self._frame)
        if self._writer is not None:
            self._writer.close()
            self._writer = None
        if not self._done:
            self._part.unlink(missing_ok=True)
