"""The interactive 3D view of report.html (plotly): the tank, the entrance hole, the obstacles
and their envelopes, the guide path (and the initial one), the targets numbered in visiting
order with their approach arrows, and the arm with a time slider and play buttons (1x: each
frame shown until the next frame's time, so playing takes the motion time; and 10x). Hovering
a joint shows its index, its bending angle θ and the clearance of the link that starts there.

The page stays offline: plotly.js is embedded gzip-compressed (base64) and unpacked by the
browser's DecompressionStream, so the page needs no network and carries 2.0 MB instead of the
plain script's 4.8 MB (plotly 7.2). Frames are decimated to at most ``max_frames`` evenly
spread steps (the last step always included), plus the critical instants; obstacle facets
follow the static views' budget (centre dots past SOLID_OBSTACLE_LIMIT obstacles)."""
from __future__ import annotations

import base64
import gzip
import json
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np

from snakeplan import figure_style as style
from snakeplan.report.approach_arrows import ARROW_COLOR_HEX, ARROW_LABEL, ApproachArrow, arrow_length, arrows
from snakeplan.report.critical_instants import CriticalInstant, arm_at, critical_instants
from snakeplan.report.obstacle_meshes import world_polygons
from snakeplan.obstacle import ObstacleLike
from snakeplan.plan_view import PlanView
from snakeplan.report.scene3d import SOLID_OBSTACLE_LIMIT, curve_points, hole_outline, mesh_resolution, tank_edges

DIV_ID = "scene3d"


@dataclass(frozen=True)
class SceneOptions:
    max_frames: int = 80  # evenly spread steps; the critical instants are added on top
    resolution: int = 10  # facets around a sphere


def _polygons_to_mesh(polygons: list[np.ndarray], digits: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """Fan-triangulated polygons as (vertices (V, 3), triangles (F, 3)); vertices shared by
    neighbouring polygons (equal after rounding to ``digits``) are stored once."""
    if not polygons:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=int)
    sizes = np.array([len(p) for p in polygons])
    starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    fans = [(starts[sizes == k, None] + np.array([[0, j, j + 1] for j in range(1, k - 1)]).reshape(1, -1))
            .reshape(-1, 3) for k in np.unique(sizes) if k >= 3]
    triangles = np.concatenate(fans) if fans else np.zeros((0, 3), dtype=int)
    vertices, index = np.unique(np.round(np.concatenate(polygons), digits), axis=0, return_inverse=True)
    return vertices, index.reshape(-1)[triangles]


def _mesh_trace(polygons: list[np.ndarray], name: str, color: str, opacity: float) -> dict:
    vertices, triangles = _polygons_to_mesh(polygons)
    return {"type": "mesh3d", "name": name, "showlegend": True, "color": color, "opacity": opacity,
            "x": _round(vertices[:, 0]), "y": _round(vertices[:, 1]), "z": _round(vertices[:, 2]),
            "i": triangles[:, 0].tolist(), "j": triangles[:, 1].tolist(), "k": triangles[:, 2].tolist(),
            "hoverinfo": "name", "flatshading": True}


def _round(values: np.ndarray, digits: int = 3) -> list:
    """Rounded for a compact page; NaN (a break in a line) as null."""
    rounded = np.round(np.asarray(values, dtype=float), digits)
    return [float(v) if np.isfinite(v) else None for v in rounded]


def _line_trace(points: np.ndarray, name: str, color: str, width: float, dash: str = "solid") -> dict:
    return {"type": "scatter3d", "mode": "lines", "name": name, "x": _round(points[:, 0]),
            "y": _round(points[:, 1]), "z": _round(points[:, 2]), "line": {"color": color, "width": width, "dash": dash},
            "hoverinfo": "name"}


def _tank_edges(view: PlanView) -> np.ndarray:
    """The tank's edges as one polyline, NaN between edges (a break in a plotly line)."""
    return np.concatenate([np.vstack([edge, np.full((1, 3), np.nan)]) for edge in tank_edges(view)])


def world_traces(view: PlanView, options: SceneOptions) -> list[dict]:
    """The tank, the entrance hole, the obstacles and their envelopes."""
    traces = [_line_trace(_tank_edges(view), "tank", style.TANK_COLOR_HEX, 3),
              _line_trace(hole_outline(view, 48), f"entrance hole (⌀ {view.entrance_diameter:g} {view.unit})",
                          style.HOLE_COLOR_HEX, 5)]
    if len(view.obstacles) > SOLID_OBSTACLE_LIMIT:  # a dense field: centres only, as in the static views
        centres = np.array([o.center for o in view.obstacles])
        traces.append({"type": "scatter3d", "mode": "markers", "name": f"obstacle centres ({len(centres)})",
                       "x": _round(centres[:, 0]), "y": _round(centres[:, 1]), "z": _round(centres[:, 2]),
                       "marker": {"size": 2, "color": style.OBSTACLE_COLOR_HEX}, "hoverinfo": "name"})
        return traces
    resolution = min(options.resolution, mesh_resolution(len(view.obstacles)))
    bodies, shells, meshes = [], [], 0
    for obstacle in view.obstacles:
        bodies += world_polygons(obstacle, 0.0, resolution)
        shells += world_polygons(obstacle, view.envelope_inflation, resolution)
        meshes += obstacle.type == "mesh"
    if bodies:
        traces.append(_mesh_trace(bodies, "obstacle (real size)", style.OBSTACLE_COLOR_HEX, 1.0))
    if shells:
        note = " (not drawn for meshes)" if meshes else ""
        traces.append(_mesh_trace(shells, f"envelope (+ {view.envelope_inflation:g} {view.unit}){note}",
                                  style.ENVELOPE_COLOR_HEX, 0.15))
    return traces


def _path_traces(view: PlanView) -> list[dict]:
    traces = []
    if view.initial_segments:
        traces.append(_line_trace(curve_points(view.initial_segments), "initial path", style.INITIAL_PATH_COLOR_HEX, 3,
                                  "dash"))
    traces.append(_line_trace(view.path_points, "guide path", style.PATH_COLOR_HEX, 4))
    if len(view.targets):
        traces.append(target_trace(view.targets, [str(k + 1) for k in range(len(view.targets))], "target"))
    traces += approach_traces(arrows(view.targets, view.approaches,
                                     arrow_length(view.tank_min, view.tank_max, view.link_length)))
    return traces


def target_trace(points: np.ndarray, numbers: Sequence[str], name: str) -> dict:
    """Target markers labelled with their visiting number."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    return {"type": "scatter3d", "mode": "markers+text", "name": name, "x": _round(points[:, 0]),
            "y": _round(points[:, 1]), "z": _round(points[:, 2]), "text": list(numbers),
            "textposition": "top center", "textfont": {"size": 12, "color": "#000000"},
            "marker": {"symbol": "diamond", "size": 7, "color": style.TARGET_COLOR_HEX},
            "hovertext": [f"target {n}" for n in numbers], "hoverinfo": "text"}


def approach_traces(found: Sequence[ApproachArrow]) -> list[dict]:
    """A shaft per arrow (one line trace, NaN-separated) and a cone at each head."""
    if not found:
        return []
    shafts = np.concatenate([[a.tail, a.head, [np.nan] * 3] for a in found])
    line = _line_trace(shafts, ARROW_LABEL, ARROW_COLOR_HEX, 4)
    line["legendgroup"] = "approach"
    heads = np.array([a.head for a in found])
    directions = np.array([a.direction for a in found])
    size = float(np.linalg.norm(found[0].head - found[0].tail)) * 0.35
    cone = {"type": "cone", "name": ARROW_LABEL, "legendgroup": "approach", "showlegend": False,
            "x": _round(heads[:, 0]), "y": _round(heads[:, 1]), "z": _round(heads[:, 2]),
            "u": _round(directions[:, 0]), "v": _round(directions[:, 1]), "w": _round(directions[:, 2]),
            "anchor": "tip", "sizemode": "absolute", "sizeref": size, "showscale": False,
            "colorscale": [[0, ARROW_COLOR_HEX], [1, ARROW_COLOR_HEX]],
            "text": [f"approach to target {a.target + 1}" for a in found], "hoverinfo": "text"}
    return [line, cone]


PLAY_SPEEDS: tuple[float, ...] = (1.0, 10.0)  # the play buttons: 1x is the motion's own time


def frame_times(view: PlanView, instants: Sequence[CriticalInstant], max_frames: int) -> np.ndarray:
    """Evenly spread times on the plan's clock (at most ``max_frames``, 0 and the end included)
    and the critical instants, sorted."""
    even = np.linspace(0.0, view.motion_time_s, min(max_frames, view.num_steps))
    times = np.concatenate([even, [i.time_s for i in instants]])
    return np.unique(np.round(times, 9))


def frame_durations_ms(times: np.ndarray, speed: float = 1.0) -> list[float]:
    """How long the player shows each frame (ms) at ``speed``: until the next frame's time on
    the plan's clock (the critical instants make the spacing uneven), 0 for the last; they add
    up to the motion time / speed."""
    gaps = np.diff(np.asarray(times, dtype=float)) * 1000.0 / speed
    return [round(float(g), 3) for g in gaps] + [0.0]


def _play_button(times: np.ndarray, speed: float) -> dict:
    """Plays every frame from the first, each for its own duration (plotly's per-frame options
    follow the played list, so the button cannot resume mid-way: 'fromcurrent' would shift them)."""
    frames = [{"duration": d, "redraw": True} for d in frame_durations_ms(times, speed)]
    return {"label": f"▶ play {speed:g}×", "method": "animate",
            "args": [None, {"frame": frames, "transition": {"duration": 0}, "mode": "immediate"}]}


def _arm_states(view: PlanView, joints: np.ndarray, obstacles: Sequence[ObstacleLike]) -> list[dict]:
    """Per frame the arm's points and the hover text of each joint: θ and the clearance of
    the link that starts there. ``joints`` is (F, n + 1, 3)."""
    from snakeplan.replay import joint_angles

    theta = np.degrees(joint_angles(joints, (0.0, 0.0, 1.0))[0])
    clearance = None
    if obstacles:
        from snakeplan.verify import link_clearances

        clearance = link_clearances(joints, obstacles, view.envelope_inflation, view.link_length)[0]
    states = []
    for f in range(len(joints)):
        text = []
        for i in range(view.num_links + 1):
            lines = [f"joint {i}" if i < view.num_links else f"tip (joint {i})"]
            if i < view.num_links:
                lines.append(f"θ = {theta[f, i]:.2f}° (θmax {view.theta_max_deg:g}°)")
                if clearance is not None:
                    lines.append(f"clearance of link {i}: {clearance[f, i]:.3g} {view.unit}")
            text.append("<br>".join(lines))
        states.append({"x": _round(joints[f, :, 0]), "y": _round(joints[f, :, 1]), "z": _round(joints[f, :, 2]),
                       "text": text})
    return states


def scene_figure_dict(view: PlanView, obstacles: Sequence[ObstacleLike],
                      options: SceneOptions = SceneOptions()) -> dict:
    """The plotly figure as plain JSON-ready data (data, layout, frames)."""
    instants = critical_instants(view)
    labels = {round(i.time_s, 9): i.label for i in instants}
    times = frame_times(view, instants, options.max_frames)
    traces = world_traces(view, options) + _path_traces(view)
    bend = instants[0]
    if bend.joint is not None:
        point = bend.joints[bend.joint]
        traces.append({"type": "scatter3d", "mode": "markers", "name": f"joint at the {bend.label}",
                       "x": _round(point[:1]), "y": _round(point[1:2]), "z": _round(point[2:]),
                       "marker": {"symbol": "x", "size": 6, "color": "#000000"}, "hoverinfo": "name"})
    arm_index = len(traces)
    states = _arm_states(view, np.stack([arm_at(view, float(t)) for t in times]), obstacles)
    # the view opens at the largest bend, the first critical instant
    start = int(np.argmin(np.abs(times - instants[0].time_s)))
    traces.append({"type": "scatter3d", "mode": "lines+markers", "name": "arm", **states[start], "hoverinfo": "text",
                   "line": {"color": style.ARM_COLOR_HEX, "width": 9},
                   "marker": {"size": 4, "color": "#222222"}})
    frames, steps = [], []
    for k, (t, state) in enumerate(zip(times, states)):
        name = f"{t:.2f}"
        frames.append({"name": name, "data": [state], "traces": [arm_index]})
        mark = labels.get(round(float(t), 9))
        steps.append({"label": f"{t:.1f} s" + (" ★" if mark else ""), "method": "animate",
                      "args": [[name], {"mode": "immediate", "frame": {"duration": 0, "redraw": True},
                                        "transition": {"duration": 0}}]})
    layout = scene_layout(view, f"{view.name}: drag to rotate, scroll to zoom, ★ on the slider = a critical instant")
    layout.update({
        "updatemenus": [{"type": "buttons", "showactive": False, "direction": "left", "x": 0.0, "y": 0.0,
                         "xanchor": "left", "yanchor": "top", "pad": {"t": 40, "r": 10}, "buttons": [
                             *[_play_button(times, speed) for speed in PLAY_SPEEDS],
                             {"label": "❚❚ pause", "method": "animate",
                              "args": [[None], {"mode": "immediate", "frame": {"duration": 0, "redraw": False}}]}]}],
        "sliders": [{"active": start, "x": 0.24, "len": 0.76, "y": 0.0, "yanchor": "top", "pad": {"t": 30},
                     "currentvalue": {"prefix": "t = ", "visible": True}, "steps": steps}],
    })
    return {"data": traces, "layout": layout, "frames": frames}


def scene_layout(view: PlanView, title: str) -> dict:
    """The 3D scene at equal scale over the tank (and the strip below its floor)."""
    lo, hi = view.tank_min, view.tank_max
    size = np.maximum(hi - lo, 1e-9)
    return {
        "margin": {"l": 0, "r": 0, "t": 30, "b": 0}, "height": 720,
        "title": {"text": title, "font": {"size": 13}},
        "legend": {"x": 0.0, "y": 1.0, "bgcolor": "rgba(255,255,255,0.8)"},
        "scene": {"aspectmode": "manual",
                  "aspectratio": {"x": 1.0, "y": float(size[1] / size[0]), "z": float(size[2] / size[0])},
                  "xaxis": {"title": {"text": f"x [{view.unit}]"}, "range": [float(lo[0]), float(hi[0])]},
                  "yaxis": {"title": {"text": f"y [{view.unit}]"}, "range": [float(lo[1]), float(hi[1])]},
                  "zaxis": {"title": {"text": f"z [{view.unit}]"},
                            "range": [float(lo[2] - 0.2 * size[2]), float(hi[2])]},
                  "camera": {"eye": {"x": -0.8, "y": -1.1, "z": 0.65}, "center": {"x": 0, "y": 0, "z": -0.08}}},
    }


def _plotly_js_gzip_base64() -> str:
    from plotly.offline import get_plotlyjs

    return base64.b64encode(gzip.compress(get_plotlyjs().encode("utf-8"), 6, mtime=0)).decode("ascii")


LOADER = """
(function () {
  var target = document.getElementById("%(div)s");
  var status = document.getElementById("%(div)s-status");
  function fail(message) { status.textContent = "The interactive view could not be shown: " + message; }
  if (typeof DecompressionStream === "undefined") { fail("this browser has no DecompressionStream"); return; }
  var packed = document.getElementById("plotly-js-gz").textContent.trim();
  var bytes = Uint8Array.from(atob(packed), function (c) { return c.charCodeAt(0); });
  var stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
  new Response(stream).text().then(function (code) {
    (0, eval)(code);
    status.textContent = "";
    var figure = JSON.parse(document.getElementById("scene3d-figure").textContent);
    return Plotly.newPlot(target, figure.data, figure.layout, {responsive: true, displaylogo: false})
      .then(function () { return Plotly.addFrames(target, figure.frames); })
      .then(function () { target.setAttribute("data-ready", "1"); });
  }).catch(function (error) { fail(String(error)); });
})();
"""


def scene_html(view: PlanView, obstacles: Sequence[ObstacleLike],
               options: SceneOptions = SceneOptions()) -> str:
    """The view as an HTML fragment: a div, the figure as JSON, plotly.js packed, the loader."""
    return figure_html(scene_figure_dict(view, obstacles, options))


def figure_html(figure_dict: Mapping[str, Any]) -> str:
    """A plotly figure dict (data, layout, frames) as an offline HTML fragment."""
    figure = json.dumps(figure_dict, separators=(",", ":"), allow_nan=False)
    figure = figure.replace("</", "<\\/")
    return (f'<p id="{DIV_ID}-status" class="provenance">loading the interactive view…</p>'
            f'<div id="{DIV_ID}" class="scene3d"></div>'
            f'<script type="application/json" id="scene3d-figure">{figure}</script>'
            f'<script type="application/octet-stream" id="plotly-js-gz">{_plotly_js_gzip_base64()}</script>'
            f"<script>{LOADER % {'div': DIV_ID}}</script>")
