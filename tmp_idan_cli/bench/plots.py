"""Benchmarks: the paper's Fig. 5 histograms and the TP-vs-depth fit, as PNG files in ``--out``.

Fig. 5 (a) total task-planning time, (b) motion-planning attempts and executions, (c) total
execution time, each against the network depth d: one bar per run, runs sorted by d, each bar
labelled with its object count and run, times in milliseconds when all are under a second.  A
fourth figure plots TP against d (whole-number ticks) with its least-squares line and R², drawn
only through three points or more.  matplotlib runs headless (Agg).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tmp_idan_cli.bench import summary as s

FIGURES = ("fig3a_tp_vs_depth.png", "fig3b_motion_vs_depth.png", "fig3c_execution_vs_depth.png",
           "tp_linear_fit.png")
MIN_FIT_POINTS = 3  # a line through two points says nothing about linearity


def seconds_scale(values: list[float]) -> tuple[float, str]:
    """(factor, unit): milliseconds when every value is below a second."""
    return (1000.0, "ms") if values and max(values) < 1.0 else (1.0, "s")


def bar_label(row: dict[str, Any]) -> str:
    return f"{row['objects']} obj · run {row['run']}"


def write_plots(rows: list[dict[str, Any]], out: Path, selection: str = "paper") -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    chosen = [r for r in s.ok(rows) if r["selection"] == selection] or s.ok(rows)
    runs = sorted((r for r in chosen if r.get("d") is not None), key=lambda r: (r["d"], r["objects"], r["run"]))
    if not runs:
        return []
    xs = range(len(runs))
    paths = [Path(out) / name for name in FIGURES]

    def bars(path: Path, series: list[tuple[str, str]], ylabel: str, title: str, timed: bool) -> None:
        fig, ax = plt.subplots(figsize=(max(7, 0.45 * len(runs) + 2), 4.6))
        width = 0.8 / len(series)
        values = {key: [float(r.get(key) or 0) for r in runs] for key, _ in series}
        factor, unit = seconds_scale([v for vs in values.values() for v in vs]) if timed else (1.0, "")
        for i, (key, label) in enumerate(series):
            drawn = ax.bar([x + (i - (len(series) - 1) / 2) * width for x in xs], [v * factor for v in values[key]],
                           width=width, label=label)
            if i == 0:  # which run each bar is, above the first series
                ax.bar_label(drawn, labels=[bar_label(r) for r in runs], rotation=90, fontsize=7, padding=2)
        ax.set_xticks(list(xs), [str(r["d"]) for r in runs])
        ax.set_xlabel("network depth d (one bar per run: objects and run above it)")
        ax.set_ylabel(f"{ylabel} ({unit})" if unit else ylabel)
        ax.set_title(title)
        ax.margins(y=0.35)  # room for the rotated labels
        if len(series) > 1:
            ax.legend(loc="upper left", fontsize=8)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)

    bars(paths[0], [("tp_s", "task planning")], "total task-planning time", "(a) total TP time vs d", timed=True)
    bars(paths[1], [("mp_attempts", "motion-planning attempts"), ("executions", "motion executions")],
         "count", "(b) MP attempts and executions vs d", timed=False)
    bars(paths[2], [("execution_s", "execution")], "total execution time", "(c) total execution time vs d", timed=True)
    _fit_plot(plt, paths[3], runs)
    return paths


def _fit_plot(plt: Any, path: Path, runs: list[dict[str, Any]]) -> None:
    from matplotlib.ticker import MaxNLocator

    fig, ax = plt.subplots(figsize=(6, 4))
    d = [float(r["d"]) for r in runs]
    series = (("tp_s", "TP (engine clock)", "o"), ("tp_search_s", "TP from event gaps, geometry out", "x"))
    factor, unit = seconds_scale([float(r.get(k) or 0) for r in runs for k, _, _ in series])
    for key, label, marker in series:
        ys = [float(r.get(key) or 0) for r in runs]
        ax.scatter(d, [y * factor for y in ys], marker=marker, label=label)
        fit = s.linear_fit(d, ys) if len(d) >= MIN_FIT_POINTS else None
        if fit is not None:
            r2 = "n/a" if fit.r2 is None else f"{fit.r2:.3f}"
            ends = [min(d), max(d)]
            ax.plot(ends, [(fit.slope * x + fit.intercept) * factor for x in ends],
                    label=f"fit: {fit.slope * 1e3:.2f} ms·d + {fit.intercept * 1e3:.1f} ms, R² = {r2}")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("network depth d")
    ax.set_ylabel(f"total task-planning time ({unit})")
    ax.set_title("task planning vs network depth" + ("" if len(d) >= MIN_FIT_POINTS else " (too few runs to fit)"))
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
