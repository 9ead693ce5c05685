"""Visual output: a laid-out drawing (boxes, polylines, texts) and its two renderers, SVG and PNG.

Graph drawings are laid out by our own code (``graph_domain``, ``graph_network``) into these
primitives; SVG is written as text and PNG is drawn with Pillow, so both work after a plain
``pip install`` with no Graphviz or Cairo on the system.  Every box and arc carries a ``key``
(``node:<id>``, ``arc:<id>``) that the SVG keeps as the ``id`` of its group, for tools and tests.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import escape, quoteattr

CHAR_W = 7.0  # average glyph width of the 12 px sans-serif used for labels
FONT_PX = 12
LINE_H = 15


def text_width(text: str, px: int = FONT_PX) -> float:
    return len(text) * CHAR_W * px / FONT_PX


@dataclass
class Box:
    key: str
    x: float  # centre
    y: float
    w: float
    h: float
    lines: list[str]
    fill: str = "#ffffff"
    stroke: str = "#333333"
    dashed: bool = False
    rounded: bool = True
    bold_first: bool = True


@dataclass
class Line:
    key: str
    points: list[tuple[float, float]]
    stroke: str = "#333333"
    width: float = 1.4
    dashed: bool = False
    arrow: bool = False


@dataclass
class Label:
    key: str
    x: float
    y: float
    text: str
    fill: str = "#222222"
    px: int = 11
    anchor: str = "middle"  # middle | start


@dataclass
class Arc:
    """A circular arc through three points: the AND mark joining a hyper-arc's children."""

    key: str
    points: tuple[tuple[float, float], tuple[float, float], tuple[float, float]]
    stroke: str = "#333333"


@dataclass
class Drawing:
    width: float
    height: float
    title: str
    boxes: list[Box] = field(default_factory=list)
    lines: list[Line] = field(default_factory=list)
    labels: list[Label] = field(default_factory=list)
    arcs: list[Arc] = field(default_factory=list)
    panels: list[Box] = field(default_factory=list)  # background frames (one per graph of a network)


def to_svg(d: Drawing) -> str:
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{d.width:.0f}" height="{d.height:.0f}" '
           f'viewBox="0 0 {d.width:.0f} {d.height:.0f}" font-family="DejaVu Sans, Arial, sans-serif">',
           f"<title>{escape(d.title)}</title>",
           '<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" '
           'orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="context-stroke"/></marker></defs>',
           f'<rect width="{d.width:.0f}" height="{d.height:.0f}" fill="#ffffff"/>']
    for b in d.panels:
        out.append(_svg_box(b, "panel"))
    for line in d.lines:
        pts = " ".join(f"{x:.1f},{y:.1f}" for x, y in line.points)
        dash = ' stroke-dasharray="5,4"' if line.dashed else ""
        marker = ' marker-end="url(#arrow)"' if line.arrow else ""
        out.append(f'<polyline id={quoteattr(line.key)} points="{pts}" fill="none" stroke="{line.stroke}" '
                   f'stroke-width="{line.width}"{dash}{marker}/>')
    for a in d.arcs:
        (x0, y0), (xm, ym), (x1, y1) = a.points
        # quadratic curve whose control point makes it pass through the middle point
        cx, cy = 2 * xm - (x0 + x1) / 2, 2 * ym - (y0 + y1) / 2
        out.append(f'<path id={quoteattr(a.key)} d="M{x0:.1f},{y0:.1f} Q{cx:.1f},{cy:.1f} {x1:.1f},{y1:.1f}" '
                   f'fill="none" stroke="{a.stroke}" stroke-width="1.4"/>')
    for b in d.boxes:
        out.append(_svg_box(b, "node"))
    for t in d.labels:
        out.append(f'<text id={quoteattr(t.key)} x="{t.x:.1f}" y="{t.y:.1f}" font-size="{t.px}" '
                   f'text-anchor="{t.anchor}" fill="{t.fill}" stroke="#ffffff" stroke-width="3" paint-order="stroke">'
                   f"{escape(t.text)}</text>")
    out.append("</svg>")
    return "\n".join(out) + "\n"


def _svg_box(b: Box, cls: str) -> str:
    x, y = b.x - b.w / 2, b.y - b.h / 2
    dash = ' stroke-dasharray="5,4"' if b.dashed else ""
    radius = ' rx="8"' if b.rounded else ""
    parts = [f'<g id={quoteattr(b.key)} class="{cls}">',
             f'<rect x="{x:.1f}" y="{y:.1f}" width="{b.w:.1f}" height="{b.h:.1f}"{radius} fill="{b.fill}" '
             f'stroke="{b.stroke}" stroke-width="1.4"{dash}/>']
    top = b.y - (len(b.lines) - 1) * LINE_H / 2 + 4
    anchor = "middle" if cls == "node" else "start"
    tx = b.x if cls == "node" else x + 8
    for i, text in enumerate(b.lines):
        weight = ' font-weight="bold"' if i == 0 and b.bold_first else ""
        ty = top + i * LINE_H if cls == "node" else y + 16 + i * LINE_H
        parts.append(f'<text x="{tx:.1f}" y="{ty:.1f}" font-size="{FONT_PX}" text-anchor="{anchor}"{weight}>'
                     f"{escape(text)}</text>")
    parts.append("</g>")
    return "".join(parts)


def to_png(d: Drawing, path: Path, scale: float = 1.5) -> None:
    """Rasterise with Pillow (dashes drawn as segments; the bundled font stands in for sans-serif)."""
    from PIL import Image, ImageDraw

    from tmp_idan_cli.visual.frames import font

    s = scale
    image = Image.new("RGB", (int(d.width * s), int(d.height * s)), "white")
    draw = ImageDraw.Draw(image)
    regular, small = font(int(FONT_PX * s)), font(int(11 * s))

    def box(b: Box, node: bool) -> None:
        rect = ((b.x - b.w / 2) * s, (b.y - b.h / 2) * s, (b.x + b.w / 2) * s, (b.y + b.h / 2) * s)
        draw.rounded_rectangle(rect, radius=8 * s if b.rounded else 0, fill=b.fill, outline=b.stroke, width=max(1, int(s)))
        for i, text in enumerate(b.lines):
            if node:
                ty = b.y - (len(b.lines) - 1) * LINE_H / 2 + i * LINE_H
                draw.text((b.x * s, ty * s), text, fill="#111111", font=regular, anchor="mm")
            else:
                draw.text((rect[0] + 8 * s, rect[1] + (6 + i * LINE_H) * s), text, fill="#111111", font=regular)

    for b in d.panels:
        box(b, node=False)
    for line in d.lines:
        pts = [(x * s, y * s) for x, y in line.points]
        for a, b in zip(pts, pts[1:]):
            _segment(draw, a, b, line.stroke, max(1, int(line.width * s)), line.dashed)
        if line.arrow and len(pts) > 1:
            _arrow_head(draw, pts[-2], pts[-1], line.stroke, 7 * s)
    for a in d.arcs:
        (x0, y0), (xm, ym), (x1, y1) = a.points
        cx, cy = 2 * xm - (x0 + x1) / 2, 2 * ym - (y0 + y1) / 2
        curve = [((1 - t) ** 2 * x0 + 2 * (1 - t) * t * cx + t * t * x1, (1 - t) ** 2 * y0 + 2 * (1 - t) * t * cy + t * t * y1)
                 for t in (i / 16 for i in range(17))]
        draw.line([(x * s, y * s) for x, y in curve], fill=a.stroke, width=max(1, int(1.4 * s)))
    for b in d.boxes:
        box(b, node=True)
    for t in d.labels:
        draw.text((t.x * s, t.y * s), t.text, fill=t.fill, font=small, anchor="ms" if t.anchor == "middle" else "ls",
                  stroke_width=int(2 * s), stroke_fill="#ffffff")
    image.save(path)


def _segment(draw, a, b, colour, width, dashed) -> None:  # type: ignore[no-untyped-def]
    if not dashed:
        draw.line([a, b], fill=colour, width=width)
        return
    (x0, y0), (x1, y1) = a, b
    length = max(1e-6, ((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5)
    step = 9.0
    for k in range(int(length // step) + 1):
        t0, t1 = k * step / length, min(1.0, (k * step + 5) / length)
        draw.line([(x0 + (x1 - x0) * t0, y0 + (y1 - y0) * t0), (x0 + (x1 - x0) * t1, y0 + (y1 - y0) * t1)],
                  fill=colour, width=width)


def _arrow_head(draw, a, b, colour, size) -> None:  # type: ignore[no-untyped-def]
    import math

    angle = math.atan2(b[1] - a[1], b[0] - a[0])
    left = (b[0] - size * math.cos(angle - 0.4), b[1] - size * math.sin(angle - 0.4))
    right = (b[0] - size * math.cos(angle + 0.4), b[1] - size * math.sin(angle + 0.4))
    draw.polygon([b, left, right], fill=colour)


def write_drawing(d: Drawing, path: Path) -> None:
    """SVG or PNG by the suffix."""
    if path.suffix.lower() == ".png":
        to_png(d, path)
    else:
        path.write_text(to_svg(d), encoding="utf-8")
