"""One self-contained HTML page of an evaluation (and of a comparison): tables, and plots embedded as PNG.

Per metric the policies side by side, which way is better, each seed's value with the mean and
its 95 % t-interval, the baseline difference when the page is a comparison's, the collisions,
overrides and replaced choices by reason, the ego's speed and time-headway distributions, and the
run's real configuration. No file beside it is needed.
"""

from __future__ import annotations

import base64
import html
import io
import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from scipy import stats

from hierarchy.run.compare import DIRECTIONS, Comparison
from hierarchy.run.metrics import METRIC_KEYS, SCALAR_METRIC_KEYS

PLOTTED = ("mean_speed_mps", "traffic_mean_speed_mps", "collisions_at_fault", "goal_reached_rate", "time_to_goal_s",
           "lane_changes_per_km", "overrides_per_km", "choice_replaced_share", "rms_jerk_lat_mps3",
           "rms_jerk_long_mps3", "peak_lat_accel_mps2", "tracking_rms_m", "mpc_solve_ms_p50", "track_rmse_m",
           "nees_mean")
STYLE = """body{font-family:system-ui,sans-serif;margin:2em;max-width:1200px;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:13px}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}
th{background:#f3f3f3}td:first-child,th:first-child{text-align:left}.pass{color:#176f2c}.fail{color:#b00020}
.regressed{background:#fde7ea}img{max-width:100%}"""


def _cell(value: Any) -> str:
    if value is None:
        return "–"
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, Mapping):
        return ", ".join(f"{k}: {v}" for k, v in value.items()) or "–"
    return html.escape(str(value))


def _better(metric: str) -> str:
    return {True: "higher", False: "lower"}.get(DIRECTIONS.get(metric), "")


def _interval(values: list[float]) -> tuple[float, float, float]:
    mean = float(np.mean(values))
    if len(values) < 2:
        return mean, mean, mean
    half = stats.t.ppf(0.975, len(values) - 1) * float(np.std(values, ddof=1)) / math.sqrt(len(values))
    return mean, mean - half, mean + half


def _png(fig) -> str:
    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=90)
    plt.close(fig)
    return f'<img alt="plot" src="data:image/png;base64,{base64.b64encode(buffer.getvalue()).decode()}">'


def per_seed_figure(report: Mapping[str, Any]):
    """A figure of each plotted metric: every seed's value per policy, the mean and its 95 % interval, which way is
    better (also saved as ``metrics.png``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(report["policies"])
    fig, axes = plt.subplots(3, 5, figsize=(17, 9))
    for ax, metric in zip(axes.ravel(), PLOTTED):
        for k, name in enumerate(names):
            values = [e[metric] for e in report["episodes"] if e["policy"] == name and e.get(metric) is not None]
            if not values:
                continue
            ax.scatter(np.full(len(values), k) + np.linspace(-0.12, 0.12, len(values)), values, s=14, alpha=0.6,
                       color=plt.cm.tab10(k % 10))
            mean, low, high = _interval(values)
            ax.errorbar([k + 0.3], [mean], yerr=[[mean - low], [high - mean]], fmt="D", color="black", ms=4, capsize=3)
        ax.set_xticks(range(len(names)), names, rotation=15, fontsize=7)
        better = _better(metric)
        ax.set_title(f"{metric}" + (f" ({better} is better)" if better else ""), fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    seeds = report["seeds"]
    fig.suptitle(f"{report['scenario']}, seeds {seeds[0]}..{seeds[-1]}: each seed (dots), the mean and its 95 % "
                 f"t-interval (black)", fontsize=10)
    fig.tight_layout()
    return fig


def _by_reason_plot(report: Mapping[str, Any]) -> str:
    """Collisions (by kind, at fault or not), overrides, replaced choices and time giving way per policy, stacked by
    reason."""
    import matplotlib.pyplot as plt

    names = list(report["policies"])
    keys = ("collisions_by_reason", "overrides_by_reason", "choices_replaced_by_reason", "give_way_s_by_reason")
    fig, axes = plt.subplots(1, len(keys), figsize=(20, 3.6))
    for ax, key in zip(axes, keys):
        reasons = sorted({r for n in names for r in report["policies"][n].get(key, {})})
        bottom = np.zeros(len(names))
        for k, reason in enumerate(reasons):
            counts = np.array([report["policies"][n][key].get(reason, 0) for n in names], dtype=float)
            ax.bar(names, counts, bottom=bottom, label=reason, color=plt.cm.tab20(k % 20))
            bottom += counts
        ax.set_title(f"{key} ({'seconds' if key.endswith('_s_by_reason') else 'counts'} over all episodes)", fontsize=9)
        ax.tick_params(axis="x", labelrotation=15, labelsize=7)
        if reasons:
            ax.legend(fontsize=7)
    fig.tight_layout()
    return _png(fig)


def _distribution_plot(report: Mapping[str, Any]) -> str:
    """The ego's speed and time headway as shares of the ticks, one line per policy."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 3.4))
    labels = {"speed_mps": "ego speed, m/s", "time_headway_s": "time headway to the track ahead, s (last bin: more)"}
    for ax, key in zip(axes, labels):
        for k, (name, dists) in enumerate(report.get("distributions", {}).items()):
            counts = np.asarray(dists[key]["counts"], dtype=float)
            if counts.sum() > 0:
                edges = np.arange(len(counts) + 1) * dists[key]["bin_width"]
                ax.stairs(counts / counts.sum(), edges, label=name, color=plt.cm.tab10(k % 10), linewidth=1.5)
        ax.set(xlabel=labels[key], ylabel="share of ticks")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    return _png(fig)


def _table(header: list[str], rows: list[list[str]], row_classes: list[str] | None = None) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join(f'<tr class="{(row_classes or [""] * len(rows))[i]}">' + "".join(f"<td>{c}</td>" for c in row)
                   + "</tr>" for i, row in enumerate(rows))
    return f"<table><tr>{head}</tr>{body}</table>"


def _comparison_section(result: Comparison) -> str:
    verdict = (f'<h2 class="pass">PASS: {html.escape(result.policy)} is no worse than '
               f'{html.escape(result.baseline)} beyond the tolerances</h2>' if result.passed else
               f'<h2 class="fail">FAIL: {html.escape(result.policy)} is worse than {html.escape(result.baseline)} in '
               f'{len(result.regressions)} metric(s)</h2><ul>' +
               "".join(f"<li>{html.escape(m.describe())}</li>" for m in result.regressions) + "</ul>")
    rows = [[m.metric, _better(m.metric), _cell(m.baseline_mean), _cell(m.policy_mean), _cell(m.mean_difference),
             "–" if m.ci_low is None else f"{m.ci_low:+.4g} .. {m.ci_high:+.4g}", _cell(m.tolerance), str(m.pairs),
             "REGRESSED" if m.regressed else "ok"] for m in result.metrics]
    return verdict + _table(["metric", "better", "baseline", "policy", "difference (per seed)", "95 % CI",
                             "tolerance", "seeds", "verdict"], rows,
                            ["regressed" if m.regressed else "" for m in result.metrics])


def html_report(report: Mapping[str, Any], comparison: Comparison | None = None) -> str:
    """The page as a string."""
    names = list(report["policies"])
    title = f"drivestack: {report['scenario']}, {', '.join(names)}"
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
             f"<style>{STYLE}</style></head><body><h1>{html.escape(title)}</h1>",
             f"<p>{len(report['seeds'])} episodes per policy on the same seeds {report['seeds'][0]}.."
             f"{report['seeds'][-1]}.</p>"]
    if comparison is not None:
        parts.append(_comparison_section(comparison))
    parts.append("<h2>Metrics</h2>")
    rows = [[key, _better(key), *(_cell(report["policies"][n][key]) for n in names)] for key in METRIC_KEYS]
    traffic = report.get("traffic_mean_speed_mps", {})
    rows.append(["traffic_mean_speed_mps", "", *(_cell(traffic.get(n)) for n in names)])
    parts.append(_table(["metric", "better", *names], rows))
    parts.append("<h2>Per seed</h2>" + _png(per_seed_figure(report)) + _by_reason_plot(report))
    parts.append("<h2>Speed and headway</h2>" + _distribution_plot(report))
    episode_rows = [[_cell(e["policy"]), str(e["seed"]), _cell(e["outcome"]),
                     *(_cell(e[k]) for k in ("mean_speed_mps", "collisions_at_fault", "lane_changes_per_km",
                                             "overrides_per_km", "choice_replaced_share", "rms_jerk_lat_mps3"))]
                    for e in report["episodes"]]
    parts.append("<h2>Episodes</h2>" + _table(["policy", "seed", "outcome", "mean_speed_mps", "collisions_at_fault",
                                               "lane_changes_per_km", "overrides_per_km", "choice_replaced_share",
                                               "rms_jerk_lat_mps3"], episode_rows))
    config = report.get("config", {})
    parts.append("<h2>Configuration that ran</h2>" + _table(["key", "value"], [[html.escape(k), _cell(v)]
                                                                             for k, v in config.items()]))
    parts.append(f"<p>Scalar metrics also in metrics.csv and episodes.csv: {len(SCALAR_METRIC_KEYS)} columns.</p>"
                 "</body></html>")
    return "\n".join(parts)
