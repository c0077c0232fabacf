"""report.html: one self-contained page (inline CSS, images as data URIs, the interactive view's
scripts inline, no external references): the summary first (verdict, each constraint with its
value, limit, margin and where it is reached, the run's provenance), then the interactive 3D
view, the detailed tables and every figure."""
from __future__ import annotations

import base64
import html
import math
from dataclasses import dataclass
from typing import Any

from snakeplan.plan_view import PlanView
from snakeplan.report.constraint_margins import ConstraintRow
from snakeplan.report.metric_labels import label_of
from snakeplan.run_info import RunInfo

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
.thin { color: #e65100; font-weight: 600; }
.reason { color: #c62828; font-weight: 600; }
.provenance { color: #555; font-size: 0.9em; }
.provenance code { background: #f4f4f4; padding: 0.1em 0.3em; }
.scene3d { width: 100%; min-height: 720px; border: 1px solid #ddd; }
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
        return f"{text}{unit}" if unit == "°" else f"{text} {unit}".strip()
    return html.escape(str(value))


def _rows(rows: list[tuple[str, str, bool]]) -> str:
    """``rows`` of (label, already-escaped value, is a failure)."""
    out = []
    for label, value, failed in rows:
        cls = "num fail" if failed else "num"
        out.append(f"<tr><th>{html.escape(label)}</th><td class=\"{cls}\">{value}</td></tr>")
    return "<table>" + "".join(out) + "</table>"


def metrics_rows(view: PlanView) -> list[tuple[str, str, bool]]:
    """Every scalar metric and optimiser setting under a human label, with its unit."""
    rows: list[tuple[str, str, bool]] = []
    for key, value in view.metrics.items():
        if isinstance(value, (str, int, float, bool)) and key not in ("feasible", "reason"):
            label, unit = label_of(key, view.unit)
            rows.append((label, _number(value, unit, 4), False))
    opt = view.optimizer
    rows += [
        ("random seed", _number(opt.get("seed")), False),
        ("threads", _number(opt.get("threads")), False),
        ("swarm size × iterations", f"{_number(opt.get('swarm_size'))} × {_number(opt.get('iterations'))}", False),
        ("stop rule", _number(opt.get("stop")), False),
    ]
    return rows


def constraint_table(rows: list[ConstraintRow], thin_fraction: float) -> str:
    head = "".join(f"<th>{h}</th>" for h in ("constraint", "value", "limit", "margin", "reached at", "status"))
    body = []
    for row in rows:
        cls = "fail" if row.violated else "thin" if row.thin else ""
        cells = [html.escape(row.name), html.escape(row.value), html.escape(row.limit), html.escape(row.margin),
                 html.escape(row.where), html.escape(row.status)]
        body.append("<tr>" + "".join(f'<td class="num {cls if k in (3, 5) else ""}">{c}</td>'
                                     for k, c in enumerate(cells)) + "</tr>")
    note = (f"<p class=\"provenance\">A margin is flagged thin below {thin_fraction:.0%} of the constraint's scale "
            "(θmax, the link diameter, the feed limit); values from the dense re-check between the steps.</p>")
    return f'<table class="constraints"><tr>{head}</tr>{"".join(body)}</table>{note}'


def provenance(run: RunInfo, source: str) -> str:
    parts = [("snakeplan", run.version), ("planned", run.created), ("scenario", source or run.scenario_source),
             ("command", run.command)]
    return "<p class=\"provenance\">" + " · ".join(
        f"{label} <code>{html.escape(value)}</code>" for label, value in parts if value) + "</p>"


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
                 f"{view.num_steps} steps, {view.motion_time_s:.1f} s of motion ({view.clock_text()})", False),
    ]


@dataclass(frozen=True)
class PageContent:
    constraints: list[ConstraintRow]
    thin_fraction: float
    run: RunInfo
    source: str = ""
    interactive: str = ""  # an HTML fragment


def render_page(view: PlanView, images: list[EmbeddedImage], content: PageContent) -> str:
    verdict = ('<span class="verdict ok">feasible</span>' if view.feasible
               else '<span class="verdict bad">infeasible</span>')
    reason = "" if view.feasible else f'<p class="reason">{html.escape(str(view.metrics.get("reason") or "not feasible"))}</p>'
    interactive = ("<h2>Interactive 3D view</h2>" + content.interactive) if content.interactive else ""
    figures = "".join(
        f"<h2>{html.escape(image.title)}</h2><figure><img alt=\"{html.escape(image.title)}\" "
        f"src=\"{image.data_uri()}\"><figcaption>{html.escape(image.caption)}</figcaption></figure>"
        for image in images)
    return (
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
        f"<title>snakeplan report: {html.escape(view.name)}</title><style>{CSS}</style></head><body>"
        f"<h1>snakeplan report: {html.escape(view.name)}</h1><p>{verdict}</p>{reason}"
        + provenance(content.run, content.source)
        + "<h2>Constraints</h2>" + constraint_table(content.constraints, content.thin_fraction)
        + interactive
        + "<div class=\"tables\"><div><h2>Result</h2>" + _rows(metrics_rows(view)) + "</div>"
        "<div><h2>Scenario</h2>" + _rows(scenario_rows(view)) + "</div></div>"
        f"{figures}</body></html>\n"
    )
