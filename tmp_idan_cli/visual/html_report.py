"""Visual output: ``--report FILE.html``, one self-contained page about a run.

Sections: the run summary (the paper's Table II columns), the network drawing, the snapshots in
order, the video, the trace as a timeline folded per graph (``<details>``, no script needed) and the
final scene.  Every image and the video are embedded as ``data:`` URIs, so the file can be mailed
or attached to an issue on its own.  Built from the run's JSON form (``RunReport.to_json()``), the
same data ``plan --json`` prints.
"""

from __future__ import annotations

import base64
import html
import os
from pathlib import Path
from typing import Any, Sequence

MIME = {".png": "image/png", ".gif": "image/gif", ".mp4": "video/mp4", ".svg": "image/svg+xml"}

CSS = """
body { font-family: system-ui, -apple-system, 'DejaVu Sans', sans-serif; margin: 24px auto; max-width: 1180px;
       color: #1d1f24; background: #ffffff; line-height: 1.4; }
h1 { font-size: 22px; margin-bottom: 4px; } h2 { font-size: 18px; margin-top: 28px; border-bottom: 1px solid #ddd; }
.verdict-solved { color: #1f7a1f; } .verdict-failed { color: #b02a2a; }
table { border-collapse: collapse; font-size: 14px; } td, th { border: 1px solid #d5d8de; padding: 4px 10px; }
th { background: #f1f3f6; text-align: left; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
figure { margin: 10px 0 18px; } figcaption { font-size: 13px; color: #444; }
img.scene, video { max-width: 100%; border: 1px solid #ccc; }
.network { overflow-x: auto; border: 1px solid #e2e4e8; padding: 6px; } .network img { max-width: none; }
details { margin: 4px 0; } summary { cursor: pointer; font-weight: 600; }
.events { font: 12.5px/1.45 ui-monospace, 'DejaVu Sans Mono', monospace; margin: 4px 0 8px 18px; white-space: pre-wrap; }
.ok { color: #1f7a1f; } .bad { color: #b02a2a; } .warn { color: #8a6d00; }
"""


def data_uri(path: Path) -> str:
    mime = MIME.get(path.suffix.lower(), "application/octet-stream")
    return f"data:{mime};base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _e(value: Any) -> str:
    return html.escape(str(value))


def summary_rows(run: dict[str, Any]) -> list[tuple[str, str]]:
    d = run.get("depth") or 0
    tp = run.get("task_planning_s") or 0.0
    return [
        ("solved", "yes" if run.get("solved") else f"no ({run.get('status')})"),
        ("network depth d", str(d)),
        ("objects re-arranged", str(run.get("objects_rearranged", 0))),
        ("task planning (s)", f"{tp:.4f}"),
        ("task planning per graph (ms)", f"{1000 * tp / d:.3f}" if d else "-"),
        ("motion planning (s)", f"{run.get('motion_planning_s', 0.0):.3f}"),
        ("motion-planning attempts", str(run.get("motion_planning_attempts", 0))),
        ("motion executions", str(run.get("motion_executions", 0))),
        ("execution (s)", f"{run.get('execution_s', 0.0):.2f}"),
        ("wall time (s)", f"{run.get('wall_s', 0.0):.1f}"),
    ]


def _summary(run: dict[str, Any]) -> str:
    rows = "".join(f"<tr><th>{_e(k)}</th><td class='num'>{_e(v)}</td></tr>" for k, v in summary_rows(run))
    moved = "".join(
        f"<tr><td class='num'>{i}</td><td>{_e(m.get('object'))}{' (target)' if m.get('object') == run.get('target') else ''}"
        f"</td><td>{_e(' → '.join(m.get('arms', [])))}</td><td>G{_e(m.get('graph'))}</td></tr>"
        for i, m in enumerate(run.get("moved", []), start=1))
    moved_table = (f"<h3>objects moved, in order</h3><table><tr><th>#</th><th>object</th><th>arms</th><th>graph</th></tr>"
                   f"{moved}</table>") if moved else ""
    return (f"<section id='summary'><h2>Run summary (the paper's Table II columns)</h2>"
            f"<table id='summary-table'>{rows}</table>{moved_table}</section>")


def _event_line(e: dict[str, Any]) -> str:
    kind = e["type"]
    if kind == "FeasibleStates":
        ranked = sorted(e["candidates"], key=lambda c: c["cost"])
        shown = ", ".join(f"{c['hyper_arc']}({c['object']}) {c['cost']:.3f}" for c in ranked[:8])
        more = f", … {len(ranked) - 8} more" if len(ranked) > 8 else ""
        return f"feasible ({len(ranked)}): {_e(shown)}{more}"
    if kind == "StateChosen":
        c = e["candidate"]
        return f"<b>chosen</b> {_e(c['hyper_arc'])}({_e(c['object'])})  cost {e['cost']:.3f}"
    if kind == "CandidateExcluded":
        c = e["candidate"]
        return f"<span class='warn'>excluded</span> {_e(c['hyper_arc'])}({_e(c['object'])}): {_e(e['status'])}"
    if kind == "TaskSent":
        t = e["task"]
        to = f" → {t['to']}" if t.get("to") else ""
        return f"  task {e['step'] + 1}/{e['steps']}: {_e(t['skill'])} {_e(t['object'])} with {_e(t['arm'])} arm{_e(to)}"
    if kind == "Acknowledged":
        a = e["ack"]
        lines = [f"    motion {_e(m['planner'])} {_e(m['arm'])} {_e(m['purpose'])}: "
                 f"{'solved' if m['solved'] else 'failed'} {1000 * m['time_s']:.1f} ms" for m in a["attempts"]]
        css = "ok" if a["status"] == "success" else "bad"
        lines.append(f"  ack <span class='{css}'>{_e(a['status'])}</span>" + (f" — {_e(a['message'])}" if a.get("message") else ""))
        return "\n".join(lines)
    if kind == "GraphEnded":
        return f"<b>G{e['graph']} {_e(e['status'])}</b>" + (f" at {_e(e['terminal'])}" if e.get("terminal") else "")
    if kind == "TargetChecked":
        return f"target {_e(e['target'])}: reachable by {_e(', '.join(e['reachable']) or 'no arm')}"
    return _e(kind)


def _timeline(run: dict[str, Any]) -> str:
    groups: list[tuple[str, list[str]]] = [("before the first graph", [])]
    for e in run.get("events", []):
        if e["type"] == "GraphGrown":
            why = (e.get("reason") or "initial configuration").replace("_", " ")
            groups.append((f"G{e['graph']} — virtual node {e['label']} ({why})", []))
        elif e["type"] != "PlanFinished":
            groups[-1][1].append(_event_line(e))
    parts = [f"<details{' open' if i == len(groups) - 1 else ''}><summary>{_e(title)} · {len(lines)} events</summary>"
             f"<div class='events'>{chr(10).join(lines)}</div></details>" for i, (title, lines) in enumerate(groups) if lines]
    return f"<section id='trace'><h2>Trace</h2>{''.join(parts)}</section>"


def _final_scene(run: dict[str, Any], final_png: Path | None) -> str:
    f = run.get("final_scene") or {}
    rows = [("target in the goal area", "yes" if f.get("target_in_goal") else "no"),
            ("in storage", ", ".join(f.get("in_storage", [])) or "—"),
            ("on the table", str(len(f.get("on_table", [])))),
            ("fallen", ", ".join(f.get("fallen", [])) or "—")]
    table = "".join(f"<tr><th>{_e(k)}</th><td>{_e(v)}</td></tr>" for k, v in rows)
    image = (f"<figure><img class='scene' alt='final scene' src='{data_uri(final_png)}'>"
             f"<figcaption>final.png: the scene after the run</figcaption></figure>") if final_png else ""
    return f"<section id='final'><h2>Final scene (as the simulator reports it)</h2>{image}<table>{table}</table></section>"


def render_html(run: dict[str, Any], snapshots: Sequence[Path], video: Path | None) -> str:
    from tmp_idan_cli.visual.drawing import to_svg
    from tmp_idan_cli.visual.graph_network import draw_network, hyper_arc_parents

    name = Path(str(run.get("scenario", "run"))).stem
    solved = bool(run.get("solved"))
    verdict = "solved" if solved else f"not solved ({run.get('status')})"
    svg = to_svg(draw_network(run, hyper_arc_parents(run), name))
    network = ("<section id='network'><h2>Graph network</h2><div class='network'><img alt='graph network' "
               f"src='data:image/svg+xml;base64,{base64.b64encode(svg.encode()).decode()}'></div></section>")
    graphs = [p for p in snapshots if p.name != "final.png"]
    final = next((p for p in snapshots if p.name == "final.png"), None)
    figures = "".join(f"<figure><img class='scene' alt='{_e(p.stem)}' src='{data_uri(p)}'>"
                      f"<figcaption>{_e(p.name)}: the scene as graph {_e(p.stem)} started</figcaption></figure>"
                      for p in graphs)
    shots = f"<section id='snapshots'><h2>Snapshots, one per graph</h2>{figures or '<p>none</p>'}</section>"
    if video is None:
        media = "<p>no video</p>"
    elif video.suffix.lower() == ".gif":
        media = f"<img class='scene' id='video' alt='video of the run' src='{data_uri(video)}'>"
    else:
        media = f"<video id='video' controls muted preload='auto' src='{data_uri(video)}'></video>"
    return (
        "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
        f"<meta name='viewport' content='width=device-width, initial-scale=1'><title>tmp-idan: {_e(name)}</title>"
        f"<link rel='icon' href='data:,'><style>{CSS}</style></head><body>"
        f"<h1>tmp-idan run: {_e(run.get('scenario'))}</h1>"
        f"<p>target <b>{_e(run.get('target'))}</b>, seed {_e(run.get('seed'))}, selection {_e(run.get('selection'))}, "
        f"planner {_e(run.get('planner'))}: <b class='verdict-{'solved' if solved else 'failed'}'>{_e(verdict)}</b>"
        + (f" — {_e(run['message'])}" if run.get("message") else "") + "</p>"
        + _summary(run) + network + shots
        + f"<section id='video-section'><h2>Video of the execution</h2>{media}</section>"
        + _timeline(run) + _final_scene(run, final) + "</body></html>\n"
    )


def write_html_report(path: Path, run: dict[str, Any], snapshots: Sequence[Path], video: Path | None) -> None:
    """Write atomically: a half-written report never replaces a good one."""
    part = path.with_name(f".{path.name}.part")
    part.write_text(render_html(run, snapshots, video), encoding="utf-8")
    os.replace(part, path)
