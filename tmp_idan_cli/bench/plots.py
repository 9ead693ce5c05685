"""Benchmarks: the paper's Fig. 3 histograms and the TP-vs-depth fit, as PNG files in ``--out``.

Fig. 3 (a) total task-planning time, (b) motion-planning attempts and executions, (c) total
execution time, each against the network depth d: one bar per run, runs sorted by d.  A fourth
figure plots TP against d with its least-squares line and R².  matplotlib runs headless (Agg).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tmp_idan_cli.bench import summary as s

FIGURES = ("fig3a_tp_vs_depth.png", "fig3b_motion_vs_depth.png", "fig3c_execution_vs_depth.png",
           "tp_linear_fit.png")


def write_plots(rows: list[dict[str, Any]], out: Path, selection: str = "paper") -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    chosen = [r for r in s.ok(rows) if r["selection"] == selection] or s.ok(rows)
    runs = sorted((r for r in chosen if r.get("d") is not None), key=lambda r: (r["d"], r["objects"], r["run"]))
    if not runs:
        return []
    labels = [str(r["d"]) for r in runs]
    xs = range(len(runs))
    paths = [Path(out) / name for name in FIGURES]

    def bars(path: Path, series: list[tuple[str, str]], ylabel: str, title: str) -> None:
        fig, ax = plt.subplots(figsize=(7, 4))
        width = 0.8 / len(series)
        for i, (key, label) in enumerate(series):
            ax.bar([x + (i - (len(series) - 1) / 2) * width for x in xs], [float(r.get(key) or 0) for r in runs],
                   width=width, label=label)
        ax.set_xticks(list(xs), labels)
        ax.set_xlabel("network depth d (one bar per run)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        if len(series) > 1:
            ax.legend()
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)

    bars(paths[0], [("tp_s", "task planning")], "total task-planning time (s)", "(a) total TP time vs d")
    bars(paths[1], [("mp_attempts", "motion-planning attempts"), ("executions", "motion executions")],
         "count", "(b) MP attempts and executions vs d")
    bars(paths[2], [("execution_s", "execution")], "total execution time (s)", "(c) total execution time vs d")
    _fit_plot(plt, paths[3], runs)
    return paths


def _fit_plot(plt: Any, path: Path, runs: list[dict[str, Any]]) -> None:
    fig, ax = plt.subplots(figsize=(6, 4))
    d = [float(r["d"]) for r in runs]
    for key, label, marker in (("tp_s", "TP (engine clock)", "o"),
                               ("tp_search_s", "TP from event gaps, geometry out", "x")):
        ys = [float(r.get(key) or 0) for r in runs]
        fit = s.linear_fit(d, ys)
        ax.scatter(d, ys, marker=marker, label=label)
        if fit is not None:
            r2 = "n/a" if fit.r2 is None else f"{fit.r2:.3f}"
            ends = [min(d), max(d)]
            ax.plot(ends, [fit.slope * x + fit.intercept for x in ends],
                    label=f"fit: {fit.slope * 1e3:.2f} ms·d + {fit.intercept * 1e3:.1f} ms, R² = {r2}")
    ax.set_xlabel("network depth d")
    ax.set_ylabel("total task-planning time (s)")
    ax.set_title("task planning vs network depth")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
