"""report.html: one self-contained page (inline CSS, images as data URIs, no scripts, no
external references) with the metrics, the scenario summary and every figure."""
from __future__ import annotations

import base64
import html
import math
from dataclasses import dataclass
from typing import Any, Optional

from snakeplan.plan_view import PlanView

CSS = """
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; margin: 2em auto;
       max-width: 1450px; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.2em; border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
.verdict { display: inline-block; padding: 0.2em 0.7em; border-radius: 4px; font-weight: bold; color: #fff; }
.ok { background: #2e7d32; } .bad { background: #c62828; }
.tables { display: flex; flex-wrap: wrap; gap: 2em; }
table { border-collapse: collapse; font-size: 0.95em; }
th, td { text-align: left; padding: 0.25em 0.9em 0.25em 0; border-bottom: 1px solid #eee; vertical-align: top; }
th { font-weight: 600; color: #444; }
td.num { font-variant-numeric: tabular-nums; }
.fail { color: #c62828; font-weight: 600; }
figure { margin: 1em 0 2em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { color: #555; font-size: 0.92em; margin-top: 0.3em; }
"""


@dataclass(frozen=True)
class EmbeddedImage:
    title: str
    caption: str
    mime: str  # image/png | image/gif
    data: bytes

    def data_uri(self) -> str:
        return f"data:{self.mime};base64,{base64.b64encode(self.data).decode('ascii')}"


def _number(value: Any, unit: str = "", digits: int = 3) -> str:
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        if isinstance(value, float) and not math.isfinite(value):
            return str(value)
        text = f"{value:.{digits}g}" if isinstance(value, float) else str(value)
        return f"{text} {unit}".strip()
    return html.escape(str(value))


def _rows(rows: list[tuple[str, str, bool]]) -> str:
    """``rows`` of (label, already-escaped value, is a failure)."""
    out = []
    for label, value, failed in rows:
        cls = "num fail" if failed else "num"
        out.append(f"<tr><th>{html.escape(label)}</th><td class=\"{cls}\">{value}</td></tr>")
    return "<table>" + "".join(out) + "</table>"


def metrics_rows(view: PlanView) -> list[tuple[str, str, bool]]:
    m, opt, unit = view.metrics, view.optimizer, view.unit
    max_theta: Optional[float] = m.get("max_theta_deg")
    clearance: Optional[float] = m.get("min_clearance")
    rows = [
        ("feasible", _number(bool(m.get("feasible", False))), not view.feasible),
        ("reason", _number(m.get("reason") or "—"), not view.feasible),
        ("max θ / θmax", f"{_number(max_theta, '', 4)}° / {view.theta_max_deg:g}°",
         max_theta is not None and max_theta >= view.theta_max_deg),
        ("min clearance to an envelope", _number(clearance, unit), clearance is not None and clearance < 0),
        ("workspace violation", _number(m.get("workspace_violation"), unit), bool(m.get("workspace_violation"))),
        ("entrance violation", _number(m.get("entrance_violation"), unit), bool(m.get("entrance_violation"))),
        ("feed excess", _number(m.get("feed_excess"), unit), bool(m.get("feed_excess"))),
        ("total violation", _number(m.get("violation")), bool(m.get("violation"))),
        ("evaluations", _number(m.get("evaluations")), False),
        ("time to first feasible", _number(m.get("time_to_first_feasible_s"), "s"), False),
        ("total time", _number(m.get("total_time_s"), "s"), False),
        ("dense re-check substeps", _number(m.get("dense_substeps")), False),
        ("seed", _number(opt.get("seed")), False),
        ("threads", _number(opt.get("threads")), False),
        ("swarm size × iterations", f"{_number(opt.get('swarm_size'))} × {_number(opt.get('iterations'))}", False),
        ("stop rule", _number(opt.get("stop")), False),
    ]
    shown = {"feasible", "reason", "max_theta_deg", "min_clearance", "workspace_violation", "entrance_violation",
             "feed_excess", "violation", "evaluations", "time_to_first_feasible_s", "total_time_s", "dense_substeps"}
    rows += [(key.replace("_", " "), _number(value), False) for key, value in m.items()
             if key not in shown and isinstance(value, (str, int, float, bool))]
    return rows


def _point(point) -> str:
    return "(" + ", ".join(f"{c:g}" for c in point) + ")"


def scenario_rows(view: PlanView) -> list[tuple[str, str, bool]]:
    unit = html.escape(view.unit)
    size = view.tank_max - view.tank_min
    kinds: dict[str, int] = {}
    for obstacle in view.obstacles:
        kinds[obstacle.type] = kinds.get(obstacle.type, 0) + 1
    kinds_text = ", ".join(f"{count} {kind}{'s' if count != 1 else ''}" for kind, count in sorted(kinds.items()))
    targets = "<br>".join(f"{k + 1}: {_point(t)} {unit}" for k, t in enumerate(view.targets))
    order = len(view.segments[0]) - 1 if view.segments else 0
    return [
        ("scenario", html.escape(view.name), False),
        ("manipulator", f"{view.num_links} links × {view.link_length:g} {unit}, ⌀ {view.diameter:g} {unit}, "
                        f"θmax {view.theta_max_deg:g}°, feed limit {view.feed_limit:g} {unit}", False),
        ("tank", f"{size[0]:g} × {size[1]:g} × {size[2]:g} {unit}, from {_point(view.tank_min)} "
                 f"to {_point(view.tank_max)}", False),
        ("entrance", f"⌀ {view.entrance_diameter:g} {unit} at {_point(view.entrance)}", False),
        ("obstacles", f"{len(view.obstacles)} ({kinds_text or 'none'}), safety margin {view.safety_margin:g} {unit}",
         False),
        ("targets", targets or "—", False),
        ("path", f"{len(view.segments)} Bézier segment(s) of order {order}, "
                 f"{view.num_steps} steps of {view.period:g} s", False),
    ]


def render_page(view: PlanView, images: list[EmbeddedImage]) -> str:
    verdict = ('<span class="verdict ok">feasible</span>' if view.feasible
               else '<span class="verdict bad">infeasible</span>')
    figures = "".join(
        f"<h2>{html.escape(image.title)}</h2><figure><img alt=\"{html.escape(image.title)}\" "
        f"src=\"{image.data_uri()}\"><figcaption>{html.escape(image.caption)}</figcaption></figure>"
        for image in images)
    return (
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
        f"<title>snakeplan report: {html.escape(view.name)}</title><style>{CSS}</style></head><body>"
        f"<h1>snakeplan report: {html.escape(view.name)}</h1><p>{verdict}</p>"
        "<div class=\"tables\"><div><h2>Result</h2>" + _rows(metrics_rows(view)) + "</div>"
        "<div><h2>Scenario</h2>" + _rows(scenario_rows(view)) + "</div></div>"
        f"{figures}</body></html>\n"
    )
