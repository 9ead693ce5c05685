"""Visual output: the network of augmented graphs a run grew, read back from ``plan --json``'s report.

``read_network`` replays the report's events into one ``GraphRecord`` per augmented graph G_i: why
it was grown, the hyper-arcs carried out in order (with the node each achieved), the candidates
excluded on the way and why (``no_ik``, ``no_motion_plan``, with the TMP interface's message), and
how it ended.  ``draw_network`` lays the graphs out as panels, G0 first, three to a row.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tmp_idan_cli.errors import InputError, Problem
from tmp_idan_cli.visual.drawing import Box, Drawing, Label, Line, text_width
from tmp_idan_cli.visual.graph_domain import STYLE

PANELS_PER_ROW = 3
STEP_H = 78
REQUIRED_KEYS = ("status", "depth", "events")


@dataclass
class Step:
    hyper_arc: str
    object_id: str | None
    cost: float
    arms: list[str] = field(default_factory=list)
    status: str = "success"
    message: str = ""
    node: str | None = None  # the node it achieved (successful steps)


@dataclass
class GraphRecord:
    index: int
    label: str
    reason: str | None
    steps: list[Step] = field(default_factory=list)  # carried out, in order
    excluded: list[tuple[int, Step]] = field(default_factory=list)  # (after how many steps, the candidate)
    status: str = "unfinished"
    terminal: str | None = None
    next_reason: str | None = None


def read_run(path: Path) -> dict[str, Any]:
    """The JSON report ``plan --json`` prints; ``InputError`` naming the file if it is not one."""
    try:
        run = json.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError([Problem(str(path), 1, 1, "--network", "no such file")]) from None
    except (OSError, UnicodeDecodeError) as error:
        raise InputError([Problem(str(path), 1, 1, "--network", f"cannot read: {error}")]) from None
    except json.JSONDecodeError as error:
        raise InputError([Problem(str(path), error.lineno, error.colno, "--network",
                                  f"not a run report: invalid JSON ({error.msg}); expected the output of "
                                  "'tmp-idan plan --json'")]) from None
    missing = [k for k in REQUIRED_KEYS if not isinstance(run, dict) or k not in run]
    if missing or not isinstance(run["events"], list) or not all(isinstance(e, dict) and "type" in e
                                                                 for e in run["events"]):
        what = f"missing {', '.join(missing)}" if missing else "its events have no 'type'"
        raise InputError([Problem(str(path), 1, 1, "--network", f"not a run report ({what}); expected the "
                                  "output of 'tmp-idan plan --json'")])
    return run


def hyper_arc_parents(run: dict[str, Any], run_file: Path | None = None, domain_file: str | None = None) -> dict[str, str]:
    """Each hyper-arc's parent node, from ``domain_file`` or the domain of the scenario the run names.

    The events name the hyper-arcs carried out, not the nodes they achieved (``GraphEnded.achieved``
    is a set), so the drawing needs the domain.  A relative scenario path is tried from the working
    directory, then from the report's folder.
    """
    from tmp_idan_cli.schema.graph_file import load_graph_file

    if domain_file is not None:
        domain = load_graph_file(domain_file, "auto", goal_required=False).domain
        return {arc_id: arc.parent for arc_id, arc in domain.hyper_arcs.items()}
    from tmp_idan_cli.schema.scenario_loader import load_scenario

    scenario = Path(str(run.get("scenario", "")))
    candidates = [scenario] + ([run_file.parent / scenario] if run_file is not None and not scenario.is_absolute() else [])
    for path in candidates:
        if path.is_file():
            domain = load_scenario(str(path)).domain.domain
            return {arc_id: arc.parent for arc_id, arc in domain.hyper_arcs.items()}
    where = str(run_file) if run_file is not None else "<run>"
    raise InputError([Problem(where, 1, 1, "scenario", f"cannot find the scenario {str(scenario)!r} this run names "
                              "(its domain gives the nodes each hyper-arc achieved): pass --domain FILE")])


def read_network(run: dict[str, Any], parents: dict[str, str]) -> list[GraphRecord]:
    """The graphs of a run; ``parents`` maps each hyper-arc to the node it achieves."""
    graphs: dict[int, GraphRecord] = {}
    current: Step | None = None
    g: GraphRecord | None = None

    def settle() -> None:  # the chosen candidate was neither excluded nor failed: it was carried out
        nonlocal current
        if current is not None and g is not None:
            g.steps.append(current)
        current = None

    for e in run["events"]:
        kind = e["type"]
        if kind == "GraphGrown":
            settle()
            g = graphs[e["graph"]] = GraphRecord(e["graph"], e["label"], e.get("reason"))
        elif g is None:
            continue
        elif kind == "StateChosen":
            settle()
            c = e["candidate"]
            current = Step(c["hyper_arc"], c.get("object"), float(c.get("cost", 0.0)))
        elif kind == "TaskSent" and current is not None:
            arm = e["task"]["arm"]
            if arm not in current.arms:
                current.arms.append(arm)
        elif kind == "Acknowledged" and current is not None and e["ack"]["status"] != "success":
            current.status, current.message = e["ack"]["status"], e["ack"].get("message") or ""
        elif kind == "CandidateExcluded" and current is not None:
            g.excluded.append((len(g.steps), current))
            current = None
        elif kind == "GraphEnded":
            settle()
            for step in g.steps:
                if step.status == "success":
                    step.node = parents.get(step.hyper_arc, "?")
            g.status, g.terminal, g.next_reason = e["status"], e.get("terminal"), e.get("reason")
    settle()
    return [graphs[i] for i in sorted(graphs)]


def step_text(step: Step) -> str:
    obj = f"({step.object_id})" if step.object_id else ""
    return f"{step.hyper_arc}{obj}"


def draw_network(run: dict[str, Any], parents: dict[str, str], title: str = "") -> Drawing:
    graphs = read_network(run, parents)
    layouts = [_panel(g) for g in graphs]
    col_w = max((w for w, _, _ in layouts), default=200)
    rows = [layouts[i:i + PANELS_PER_ROW] for i in range(0, len(layouts), PANELS_PER_ROW)]
    row_h = [max(h for _, h, _ in row) for row in rows]
    gap = 46
    width = 30 + min(len(layouts), PANELS_PER_ROW) * (col_w + gap)
    header = 44
    height = header + sum(row_h) + gap * len(rows) + 10
    verdict = "solved" if run.get("solved") else f"not solved ({run.get('status')})"
    heading = (f"{title or 'run'}: network depth d = {run.get('depth')}, {verdict}, "
               f"{run.get('objects_rearranged', 0)} objects re-arranged")
    d = Drawing(max(width, text_width(heading, 14) + 40), height, title or "graph network")
    d.labels.append(Label("title", 20, 26, heading, px=14, anchor="start"))
    y = header
    for r, row in enumerate(rows):
        for c, (_, h, place) in enumerate(row):
            x = 20 + c * (col_w + gap)
            place(d, x, y, col_w, row_h[r])
            if c + 1 < len(row):  # G_i -> G_i+1 beside it
                d.lines.append(Line(f"next:{r * PANELS_PER_ROW + c}", [(x + col_w + 4, y + 30), (x + col_w + gap - 4, y + 30)],
                                    arrow=True, stroke="#3b5fa8", width=2))
        y += row_h[r] + gap
    return d


def _panel(g: GraphRecord) -> Any:
    """(width, height, place): ``place(drawing, x, y, w, h)`` adds the panel of one graph."""
    texts = [step_text(s) + f"  {s.cost:.3g}  {'+'.join(s.arms)}" for s in g.steps]
    excl = [f"x {step_text(s)}: {s.status}" for _, s in g.excluded]
    nodes = [g.label] + [s.node or s.status for s in g.steps]
    node_w = max(text_width(n) + 24 for n in nodes)
    label_w = max([text_width(t, 11) for t in texts] + [0])
    main_w = max(node_w / 2 + 6 + label_w, node_w, 150)  # the chain, its labels to the right of the arrows
    side_w = max([text_width(t, 11) + 16 for t in excl] + [0])
    w = main_w + (side_w + 20 if excl else 0) + 30
    offsets: list[float] = []  # the excluded candidates' rows, below where each was tried, never overlapping
    for after, _ in g.excluded:
        offsets.append(max(52 + after * STEP_H + 14, offsets[-1] + 18 if offsets else 0))
    h = max(56 + STEP_H * len(g.steps), offsets[-1] if offsets else 0) + 50

    def place(d: Drawing, x: float, y: float, col_w: float, row_h: float) -> None:
        why = (g.reason or "initial configuration").replace("_", " ")
        d.panels.append(Box(f"graph:G{g.index}", x + col_w / 2, y + row_h / 2, col_w, row_h, [f"G{g.index}   ({why})"],
                            fill="#fafbfd", stroke="#9aa7c0", rounded=True))
        cx = x + 15 + node_w / 2
        ny = y + 52
        d.boxes.append(Box(f"node:G{g.index}:{g.label}", cx, ny, text_width(g.label) + 24, 30, [g.label],
                           *STYLE["virtual"], dashed=True))
        for k, step in enumerate(g.steps):
            ny2 = ny + STEP_H
            kind = "node"
            if step.status != "success":
                kind = "failure"
            elif step.node == g.terminal and g.terminal is not None:
                kind = "success" if g.status == "solved" else "failure"
            name = step.node or step.status.replace("_", " ")
            key = f"arc:G{g.index}:{k}:{step.hyper_arc}"
            d.lines.append(Line(key, [(cx, ny + 15), (cx, ny2 - 15)], arrow=True, width=2))
            d.labels.append(Label(f"label:{key}", cx + 6, ny + STEP_H / 2, texts[k], px=11, anchor="start"))
            d.boxes.append(Box(f"node:G{g.index}:{name}", cx, ny2, text_width(name) + 24, 30, [name], *STYLE[kind]))
            ny = ny2
        for n, (after, step) in enumerate(g.excluded):
            ey = y + offsets[n]
            ex = x + 15 + main_w + 20
            # from the right edge of the node where the candidate was tried, above the step labels
            start = (cx + (text_width(nodes[after]) + 24) / 2, y + 52 + after * STEP_H)
            d.lines.append(Line(f"excluded:G{g.index}:{n}", [start, (ex - 6, start[1]), (ex, ey)],
                                dashed=True, stroke="#b02a2a", width=1))
            d.labels.append(Label(f"excluded:G{g.index}:{n}:{step.hyper_arc}", ex + 4, ey + 4, excl[n],
                                  fill="#b02a2a", px=11, anchor="start"))
        outcome = g.terminal or g.status
        tail = f"ended: {outcome}" + (f"  ->  next graph ({g.next_reason.replace('_', ' ')})" if g.next_reason else "")
        d.labels.append(Label(f"outcome:G{g.index}", x + 10, y + row_h - 12, tail, fill="#333333", px=11, anchor="start"))

    return w, h, place


def network_dot(run: dict[str, Any], parents: dict[str, str]) -> str:
    out = ['digraph network {', '  rankdir=TB; compound=true;', '  node [fontname="Helvetica", shape=box, style="rounded,filled", fillcolor="#ffffff"];']
    previous = None
    for g in read_network(run, parents):
        out.append(f'  subgraph "cluster_G{g.index}" {{ label="G{g.index} ({g.reason or "initial configuration"})";')
        first = f"G{g.index}:{g.label}"
        out.append(f'    "{first}" [label="{g.label}", fillcolor="{STYLE["virtual"][0]}", style="rounded,filled,dashed"];')
        last = first
        for k, s in enumerate(g.steps):
            node = f"G{g.index}:{k}:{s.node or s.status}"
            fill = STYLE["failure" if s.status != "success" or (s.node == g.terminal and g.status != "solved")
                         else "success" if s.node == g.terminal else "node"][0]
            out.append(f'    "{node}" [label="{s.node or s.status}", fillcolor="{fill}"];')
            out.append(f'    "{last}" -> "{node}" [label="{step_text(s)} {s.cost:.3g}"];')
            last = node
        for n, (_, s) in enumerate(g.excluded):
            out.append(f'    "G{g.index}:x{n}" [label="{step_text(s)}: {s.status}", color="#b02a2a", style="dashed"];')
            out.append(f'    "{first}" -> "G{g.index}:x{n}" [style=dashed, color="#b02a2a"];')
        out.append("  }")
        if previous is not None:
            out.append(f'  "{previous}" -> "{first}" [color="#3b5fa8", penwidth=2];')
        previous = last
    out.append("}")
    return "\n".join(out) + "\n"


def network_mermaid(run: dict[str, Any], parents: dict[str, str]) -> str:
    out = ["flowchart LR"]
    previous = None
    for g in read_network(run, parents):
        out.append(f'  subgraph G{g.index}["G{g.index}: {(g.reason or "initial configuration").replace("_", " ")}"]')
        out.append("    direction TB")
        first = f"g{g.index}n0"
        out.append(f'    {first}(["{g.label}"])')
        last = first
        for k, s in enumerate(g.steps, start=1):
            node = f"g{g.index}n{k}"
            out.append(f'    {node}["{s.node or s.status}"]')
            out.append(f'    {last} -->|"{step_text(s)} {s.cost:.3g}"| {node}')
            last = node
        for n, (_, s) in enumerate(g.excluded):
            out.append(f'    g{g.index}x{n}["{step_text(s)}: {s.status}"]:::excluded')
            out.append(f"    {first} -.-> g{g.index}x{n}")
        out.append("  end")
        if previous is not None:
            out.append(f"  {previous} ==> {first}")
        previous = last
    out.append("  classDef excluded stroke:#b02a2a,stroke-dasharray:4")
    return "\n".join(out) + "\n"
