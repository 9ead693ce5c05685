"""Visual output: drawings of one AND/OR graph (a domain or an ANDOR file) as SVG/PNG, DOT and Mermaid.

Layered layout (a small Sugiyama): a node's layer is its longest path up from the leaves, so leaves
and the virtual node sit at the bottom and the goal at the top; nodes in a layer are ordered by the
mean position of their neighbours, a few sweeps each way.  A hyper-arc is drawn as the paper draws
it: lines from each child meet at a junction below the parent, an arc across them marks the AND,
and one arrow goes on to the parent; several hyper-arcs into one parent (OR) get junctions side by
side.  Each junction is labelled with the hyper-arc's id and cost.
"""

from __future__ import annotations

from typing import Any

from tmp_idan_cli.visual.drawing import Arc, Box, Drawing, Label, Line, text_width

ROW_H = 140
GAP_X = 36
MARGIN = 30
TERM_SHORT = {"base_distance": "d_base", "left_gripper_distance": "d_left", "right_gripper_distance": "d_right",
              "size": "size", "target_distance": "d_target"}
STYLE = {  # node kind -> (fill, stroke)
    "success": ("#d8f5d8", "#2a8a2a"),
    "failure": ("#fadada", "#b02a2a"),
    "virtual": ("#e4ecfb", "#3b5fa8"),
    "leaf": ("#f2f2f2", "#555555"),
    "node": ("#ffffff", "#333333"),
}


def cost_text(cost: Any) -> str:
    """``2``, or ``10 + 4 d_target + 0.5 d_base`` for a cost with terms."""
    if isinstance(cost, (int, float)):
        return f"{cost:g}"
    parts = [f"{cost.constant:g}"] if cost.constant or not cost.terms else []
    for term, weight in cost.terms.items():
        name = TERM_SHORT.get(term.value, term.value)
        parts.append(name if weight == 1 else f"{weight:g} {name}")
    return " + ".join(parts)


def node_kinds(domain: Any) -> dict[str, str]:
    parents = {arc.parent for arc in domain.hyper_arcs.values()}
    kinds = {}
    for node_id, node in domain.nodes.items():
        kinds[node_id] = node.terminal.value if node.terminal else ("node" if node_id in parents else "leaf")
    if domain.virtual is not None:
        kinds[domain.virtual] = "virtual"
    return kinds


def _layers(domain: Any, kinds: dict[str, str]) -> dict[str, int]:
    layer = {n: 0 for n in kinds}
    for _ in range(len(kinds)):  # longest path; the bound stops on a cycle
        changed = False
        for arc in domain.hyper_arcs.values():
            want = max(layer[c] for c in arc.children) + 1
            if layer[arc.parent] < want:
                layer[arc.parent], changed = want, True
        if not changed:
            break
    return layer


def _chains(domain: Any, layer: dict[str, int]) -> dict[tuple[str, str], list[str]]:
    """For each (hyper-arc, child) the dummy points of the layers its line crosses, bottom up."""
    chains = {}
    for arc_id, arc in domain.hyper_arcs.items():
        for c in dict.fromkeys(arc.children):
            chains[(arc_id, c)] = [f"~{arc_id}~{c}~{r}" for r in range(layer[c] + 1, layer[arc.parent])]
    return chains


def _order(domain: Any, layer: dict[str, int], chains: dict[tuple[str, str], list[str]]) -> list[list[str]]:
    """Nodes and dummies per layer, bottom first, ordered by a few barycentre sweeps."""
    layer = dict(layer)
    neighbours: dict[str, set[str]] = {n: set() for n in layer}
    for (arc_id, c), dummies in chains.items():
        path = [c, *dummies, domain.hyper_arcs[arc_id].parent]
        for r, dummy in zip(range(layer[c] + 1, 10**9), dummies):
            layer[dummy] = r
            neighbours[dummy] = set()
        for a, b in zip(path, path[1:]):
            neighbours[a].add(b)
            neighbours[b].add(a)
    rows: list[list[str]] = [[] for _ in range(max(layer.values(), default=0) + 1)]
    for node in layer:
        rows[layer[node]].append(node)
    for sweep in range(8):
        sequence = range(1, len(rows)) if sweep % 2 == 0 else range(len(rows) - 2, -1, -1)
        for r in sequence:
            ref = rows[r - 1] if sweep % 2 == 0 else rows[r + 1]
            pos = {n: i for i, n in enumerate(ref)}
            current = {n: i for i, n in enumerate(rows[r])}

            def mean(n: str) -> float:
                near = [pos[m] for m in neighbours[n] if m in pos]
                return sum(near) / len(near) if near else current[n]

            rows[r] = sorted(rows[r], key=lambda n: (mean(n), current[n]))
    return rows


def draw_domain(domain: Any) -> Drawing:
    kinds = node_kinds(domain)
    layer = _layers(domain, kinds)
    chains = _chains(domain, layer)
    rows = _order(domain, layer, chains)
    incoming: dict[str, list[str]] = {}
    for arc_id, arc in domain.hyper_arcs.items():
        incoming.setdefault(arc.parent, []).append(arc_id)
    label_w = {a: max(text_width(a, 11), text_width(cost_text(h.cost), 10)) + 16 for a, h in domain.hyper_arcs.items()}

    def node_lines(n: str) -> list[str]:
        kind, lines = kinds[n], [n]
        if kind == "virtual":
            lines.append("virtual node n^v")
        elif kind in ("success", "failure"):
            lines.append(f"{kind} terminal")
        node = domain.nodes.get(n)
        if node is not None and node.cost:
            lines.append(f"cost {node.cost:g}")
        return lines

    boxes: dict[str, Box] = {}
    slot: dict[str, float] = {}  # horizontal room: the box, or its OR junctions' labels if wider
    for n in kinds:
        lines = node_lines(n)
        fill, stroke = STYLE[kinds[n]]
        w = max(text_width(t) for t in lines) + 22
        boxes[n] = Box(f"node:{n}", 0, 0, w, 16 + 15 * len(lines), lines, fill, stroke, dashed=kinds[n] == "virtual")
        slot[n] = max(w, sum(label_w[a] for a in incoming.get(n, [])))
    widths = [sum(slot.get(n, 12) for n in row) + GAP_X * max(0, len(row) - 1) for row in rows]
    width = max(widths, default=100) + 2 * MARGIN
    height = (len(rows) - 1) * ROW_H + 2 * MARGIN + 60
    points: dict[str, tuple[float, float]] = {}
    for r, row in enumerate(rows):
        x = MARGIN + (width - 2 * MARGIN - widths[r]) / 2
        y = height - MARGIN - 30 - r * ROW_H
        for n in row:
            points[n] = (x + slot.get(n, 12) / 2, y)
            if n in boxes:
                boxes[n].x, boxes[n].y = points[n]
            x += slot.get(n, 12) + GAP_X

    d = Drawing(width, height, f"AND/OR graph {domain.name}", boxes=[boxes[n] for row in rows for n in row if n in boxes])
    for parent, arc_ids in incoming.items():
        p = boxes[parent]

        def first_hop_x(arc_id: str) -> float:
            hops = [(points[chains[(arc_id, c)][-1]] if chains[(arc_id, c)] else points[c])[0]
                    for c in domain.hyper_arcs[arc_id].children]
            return sum(hops) / len(hops)

        arc_ids = sorted(arc_ids, key=first_hop_x)  # fewer crossings under the parent
        # junctions side by side under the parent, each with its label to the right of its arrow
        total = sum(label_w[a] for a in arc_ids)
        x = p.x - total / 2
        for arc_id in arc_ids:
            arc = domain.hyper_arcs[arc_id]
            jx, jy = x + (6 if len(arc_ids) > 1 else total / 2 - 2), p.y + p.h / 2 + 42
            x += label_w[arc_id]
            end_x = min(max(jx, p.x - p.w / 2 + 10), p.x + p.w / 2 - 10)
            d.lines.append(Line(f"arc:{arc_id}", [(jx, jy), (end_x, p.y + p.h / 2)], arrow=True))
            feet = []
            for c in dict.fromkeys(arc.children):
                cb = boxes[c]
                foot = (cb.x, cb.y - cb.h / 2)
                via = [points[m] for m in chains[(arc_id, c)]]
                d.lines.append(Line(f"arc:{arc_id}:{c}", [foot, *via, (jx, jy)]))
                feet.append(via[-1] if via else foot)
            if len(feet) > 1:  # the AND mark: an arc across the children's lines near the junction
                d.arcs.append(Arc(f"and:{arc_id}", _and_mark((jx, jy), feet)))
            d.labels.append(Label(f"label:{arc_id}", jx + 5, jy - 20, arc_id, px=11, anchor="start"))
            d.labels.append(Label(f"cost:{arc_id}", jx + 5, jy - 7, cost_text(arc.cost), fill="#555555", px=10,
                                  anchor="start"))
    return d


def _and_mark(junction: tuple[float, float], feet: list[tuple[float, float]]) -> Any:
    jx, jy = junction
    r = 16.0

    def along(foot: tuple[float, float]) -> tuple[float, float]:
        dx, dy = foot[0] - jx, foot[1] - jy
        n = max(1e-6, (dx * dx + dy * dy) ** 0.5)
        return jx + dx / n * r, jy + dy / n * r

    ends = sorted((along(f) for f in feet), key=lambda q: q[0])
    return ends[0], (jx, jy + r), ends[-1]


def domain_dot(domain: Any) -> str:
    kinds = node_kinds(domain)
    out = [f"digraph {_q(domain.name)} {{", "  rankdir=BT;", '  node [fontname="Helvetica", shape=box, style="rounded,filled"];']
    for n, kind in kinds.items():
        fill, stroke = STYLE[kind]
        extra = ', style="rounded,filled,dashed"' if kind == "virtual" else ""
        out.append(f'  {_q(n)} [fillcolor="{fill}", color="{stroke}"{extra}];')
    for arc_id, arc in domain.hyper_arcs.items():
        j = _q(f"arc:{arc_id}")
        out.append(f'  {j} [shape=point, width=0.08, xlabel={_q(arc_id + " (" + cost_text(arc.cost) + ")")}];')
        for c in dict.fromkeys(arc.children):
            out.append(f"  {_q(c)} -> {j} [arrowhead=none];")
        out.append(f"  {j} -> {_q(arc.parent)};")
    out.append("}")
    return "\n".join(out) + "\n"


def domain_mermaid(domain: Any) -> str:
    kinds = node_kinds(domain)
    ids = {n: f"n{i}" for i, n in enumerate(kinds)}
    out = ["flowchart BT"]
    for n, kind in kinds.items():
        out.append(f'  {ids[n]}["{n}"]:::{kind}')
    for i, (arc_id, arc) in enumerate(domain.hyper_arcs.items()):
        out.append(f'  h{i}(("{arc_id}<br/>{cost_text(arc.cost)}")):::arc')
        for c in dict.fromkeys(arc.children):
            out.append(f"  {ids[c]} --- h{i}")
        out.append(f"  h{i} --> {ids[arc.parent]}")
    for kind, (fill, stroke) in STYLE.items():
        out.append(f"  classDef {kind} fill:{fill},stroke:{stroke}")
    out.append("  classDef arc fill:#fff8e0,stroke:#8a6d00,font-size:11px")
    return "\n".join(out) + "\n"


def _q(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'
