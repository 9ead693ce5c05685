"""Visual output: one picture of the scene — perspective and top-down views, marks and a caption.

A ``Shot`` is what the renderer saw at one instant (both views and where each object appeared in
them); ``compose`` turns it into a captioned image with the target ringed and, if known, the object
about to be moved ringed in another colour.  Marks are drawn after the fact because the snapshot of
a graph's start is only finished when the graph ends and we know which object it moved.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from tmp_idan_cli.visual.camera import Camera, perspective_camera, render, top_camera

TARGET_MARK = (255, 200, 0)  # amber: the target
NEXT_MARK = (0, 200, 255)  # cyan: the object this graph moves
CAPTION_BG = (24, 24, 28)
CAPTION_FG = (240, 240, 240)


@dataclass(frozen=True)
class Views:
    """The cameras of one output: the perspective one and, optionally, the top-down one beside it."""

    perspective: Camera
    top: Camera | None

    @classmethod
    def of(cls, scene: Any, width: int, height: int, top_down: bool = True) -> Views:
        return cls(perspective_camera(scene, width, height), top_camera(scene, height, height) if top_down else None)


@dataclass
class Shot:
    images: list[Any]  # RGB arrays, perspective first
    pixels: list[dict[str, tuple[float, float]]]  # per image: object id -> (column, row)
    caption: str = ""
    marks: dict[str, tuple[int, int, int]] = field(default_factory=dict)  # object id -> ring colour


def take(sim: Any, views: Views, caption: str = "", only: tuple[str, ...] | None = None) -> Shot:
    """Render the simulation's scene in every view and project the objects' centres (``only`` those)."""
    cameras = [views.perspective] + ([views.top] if views.top is not None else [])
    positions = {oid: sim.object_pose(oid)[0] for oid in (only if only is not None else sim.bodies.objects)}
    images, pixels = [], []
    for camera in cameras:
        images.append(render(sim.p, sim.client, camera))
        projected = {oid: camera.project(sim.p, xyz) for oid, xyz in positions.items()}
        pixels.append({oid: px for oid, px in projected.items() if px is not None})
    return Shot(images=images, pixels=pixels, caption=caption)


def font(size: int) -> Any:
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size)  # Pillow's bundled scalable font (FreeType)
    except TypeError:  # an old Pillow without sizes
        return ImageFont.load_default()


def compose(shot: Shot, labels: bool = True) -> Any:
    """One PIL image: the views side by side under a caption bar, marked objects ringed."""
    from PIL import Image, ImageDraw

    heights = [im.shape[0] for im in shot.images]
    bar = max(18, heights[0] // 16) if shot.caption else 0
    width = sum(im.shape[1] for im in shot.images)
    canvas = Image.new("RGB", (width, max(heights) + bar), CAPTION_BG)
    draw = ImageDraw.Draw(canvas)
    label_font = font(max(10, heights[0] // 34))
    x = 0
    for image, pixels in zip(shot.images, shot.pixels):
        canvas.paste(Image.fromarray(image), (x, bar))
        radius = max(6, image.shape[0] // 40)
        for oid, colour in shot.marks.items():
            if oid not in pixels:
                continue
            cx, cy = pixels[oid][0] + x, pixels[oid][1] + bar
            width_px = max(2, radius // 4)
            draw.ellipse((cx - radius, cy - radius, cx + radius, cy + radius), outline=colour, width=width_px)
            if labels:  # the target's name to the left, the others' to the right: neighbours do not collide
                left = colour == TARGET_MARK
                draw.text((cx - radius - 3 if left else cx + radius + 3, cy), oid, fill=colour, font=label_font,
                          anchor="rm" if left else "lm", stroke_width=2, stroke_fill=(0, 0, 0))
        x += image.shape[1]
    if shot.caption:
        draw.text((6, bar // 2), shot.caption, fill=CAPTION_FG, font=font(int(bar * 0.6)), anchor="lm")
    return canvas
