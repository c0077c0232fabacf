"""report.html of an inspection: the totals (targets reached, insertions, total feed and motion
time and which of them the order search compared, planning time), one row per insertion, the
interactive 3D view of every insertion and the inspection overview figure."""
from __future__ import annotations

import base64
import html
from typing import Any, Mapping, Optional, Sequence

from snakeplan.plan_view import Plan, view_plan
from snakeplan.report.html_page import CSS
from snakeplan.report.inspection_scene import inspection_figure_dict
from snakeplan.report.interactive_scene import figure_html


def _number(value: Any, digits: int = 1, unit: str = "") -> str:
    return "–" if value is None else f"{float(value):.{digits}f}{unit}"


def inspection_page(summary: Mapping[str, Any], plans: Sequence[Plan | Mapping[str, Any]],
                    overview_png: Optional[bytes], interactive: bool = True) -> str:
    """``plans``: each insertion's plan (``Plan`` or plan.json dict), in order."""
    plans = [view_plan(plan) for plan in plans]
    name = plans[0].name if plans else "inspection"
    targets = len(summary["targets"])
    objective = "timed motion time" if summary.get("objective") == "motion_time_s" else "total feed (no timing)"
    totals = [("targets reached", f"{summary['reached']} of {targets}"), ("insertions", str(len(plans))),
              ("order", f"{summary['order']}" + (f" (chosen: {summary['chosen']})" if summary.get("chosen") else "")),
              ("total feed (in and out)", _number(summary["total_feed"])),
              ("total motion time (in and out)", _number(summary.get("total_motion_time_s"), 1, " s")),
              ("orders compared by", objective),
              ("not reached", ", ".join(str(k) for k in summary["unreachable"]) or "none"),
              ("planning time", _number(summary["planning_time_s"], 1, " s"))]
    rows = "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(v)}</td></tr>" for k, v in totals)
    insertions = "".join(
        f"<tr><td>{i}</td><td>{html.escape(', '.join(str(k) for k in g['targets']))}</td>"
        f"<td>{'yes' if g['feasible'] else 'no'}</td><td class=\"num\">{_number(g['max_theta_deg'], 2, '°')}</td>"
        f"<td class=\"num\">{_number(g['feed'])}</td><td class=\"num\">{_number(g.get('motion_time_s'), 1, ' s')}</td>"
        f"<td><a href=\"insertion-{i}/plan.json\">insertion-{i}/</a></td></tr>"
        for i, g in enumerate(summary["insertions"], start=1))
    scene = figure_html(inspection_figure_dict(summary, plans)) if interactive and plans else ""
    overview = "" if overview_png is None else (
        "<h2>Overview</h2><figure><img alt=\"inspection overview\" src=\"data:image/png;base64,"
        + base64.b64encode(overview_png).decode("ascii") + "\"><figcaption>Every insertion in its own colour from "
        "above and from the side, targets numbered in visiting order, approach arrows, unreached targets crossed "
        "out.</figcaption></figure>")
    return ("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>snakeplan inspection: {html.escape(name)}</title><style>{CSS}</style></head><body>"
            f"<h1>snakeplan inspection: {html.escape(name)}</h1><table>{rows}</table>"
            "<h2>Insertions</h2><table><tr><th>#</th><th>targets (in visiting order)</th><th>feasible</th>"
            "<th>max θ</th><th>feed</th><th>motion time (one way)</th><th>plan</th></tr>"
            f"{insertions}</table>" + (f"<h2>Interactive 3D view</h2>{scene}" if scene else "")
            + f"{overview}</body></html>\n")
