"""The report shows the dense-checked maxima everywhere: the arm at the critical instants
(replayed between the steps), the ✕ of the largest bend in every view and on the θ plot, the
constraint margins (thin ones flagged), human labels, provenance, and the interactive view's
data (frames, slider, hover text)."""
from __future__ import annotations

import html
import json
import re

import numpy as np
import pytest

from report_fixtures import infeasible_plan, paper_51_plan, sphere_clearance, with_dense_metrics
from snakeplan import output_files, replay
from snakeplan.report import FIGURES, build_report, read_plan
from snakeplan.report.bending_figure import make_bending_figure
from snakeplan.report.builder import ANIMATION, REPORT_NAME, ReportOptions
from snakeplan.report.constraint_margins import MarginPolicy, constraint_rows
from snakeplan.report.critical_instants import arm_at, critical_instants
from snakeplan.report.interactive_scene import SceneOptions, frame_times, scene_figure_dict
from snakeplan.report.metric_labels import LABELS
from snakeplan.report.scene_figure import make_scene_figure
from snakeplan.verify import link_clearances


@pytest.fixture(scope="module")
def dense_plan():
    plan = with_dense_metrics(paper_51_plan())
    assert plan["metrics"]["max_theta_pose"] % 10 != 0  # the largest bend lies between two stored steps
    return plan


def _theta_deg(joints: np.ndarray) -> np.ndarray:
    return np.degrees(replay.joint_angles(joints[None])[0][0])


def test_arm_at_a_step_is_the_stored_pose_and_between_steps_a_follow_the_leader_pose(dense_plan):
    view = read_plan(dense_plan)
    for step in (0, 7, view.num_steps - 1):
        np.testing.assert_array_equal(arm_at(view, view.times[step]), view.joints[step])
    assert view.timed and not np.allclose(view.times, np.arange(view.num_steps) * view.period)
    between = arm_at(view, float(np.interp(7.35, np.arange(view.num_steps), view.times)))
    np.testing.assert_allclose(np.linalg.norm(np.diff(between, axis=0), axis=1), view.link_length)
    arc = replay.cumulative_arc(view.path_points)
    tip_arc = arc[view.stops[7]] + 0.35 * (arc[view.stops[8]] - arc[view.stops[7]])
    np.testing.assert_allclose(between[-1], replay.point_at_arc(view.path_points, arc, tip_arc)[2])


def test_critical_instants_reproduce_the_dense_maxima(dense_plan):
    m = dense_plan["metrics"]
    view = read_plan(dense_plan)
    instants = {i.kind: i for i in critical_instants(view)}
    bend = instants["max-theta"]
    assert bend.time_s == pytest.approx(m["max_theta_time_s"]) and bend.joint == m["max_theta_joint"]
    assert _theta_deg(bend.joints)[m["max_theta_joint"]] == pytest.approx(m["max_theta_deg"], abs=1e-9)
    closest = instants["min-clearance"]
    inflation = view.envelope_inflation
    clearance, _, link, obstacle = sphere_clearance(closest.joints[None], dense_plan["obstacles"], inflation)
    assert clearance == pytest.approx(m["min_clearance"], abs=1e-9)
    assert (link, obstacle) == (m["clearance_link"], m["clearance_obstacle_id"])
    target = instants["target"]
    np.testing.assert_allclose(target.joints[-1], dense_plan["targets"][0], atol=1e-9)


def test_scene_marks_the_dense_max_in_every_view_and_draws_the_arm_there(dense_plan):
    m = dense_plan["metrics"]
    view = read_plan(dense_plan)
    bend = next(i for i in critical_instants(view) if i.kind == "max-theta")
    worst = bend.joints[m["max_theta_joint"]]
    figure = make_scene_figure(view)
    flat = [ax for ax in figure.axes if ax.name == "rectilinear"]
    for ax in flat:
        i, j = ({"x": 0, "y": 1}[ax.get_xlabel()[0]], {"y": 1, "z": 2}[ax.get_ylabel()[0]])
        marks = [line for line in ax.get_lines() if line.get_gid() == "max-theta-mark"]
        assert len(marks) == 1
        np.testing.assert_allclose(np.column_stack(marks[0].get_data())[0], worst[[i, j]])
        dots = [np.column_stack(line.get_data()) for line in ax.get_lines() if line.get_marker() == "o"]
        shown = bend.joints[bend.joints[:, 2] >= -6.0]
        assert any(d.shape == (len(shown), 2) and np.allclose(d, shown[:, [i, j]]) for d in dots)
    for ax in (ax for ax in figure.axes if ax.name == "3d"):
        marks = [c for c in ax.collections if c.get_gid() == "max-theta-mark"]
        assert len(marks) == 1
        np.testing.assert_allclose(np.asarray(marks[0]._offsets3d).ravel(), worst)
    labels = [t.get_text() for legend in figure.legends for t in legend.get_texts()]
    assert f"max θ {m['max_theta_deg']:.2f}° (joint {m['max_theta_joint']}, t = {m['max_theta_time_s']:.1f} s)" in labels
    assert not any("at a step" in label for label in labels)


def test_the_initial_path_is_one_dashed_line_and_the_guide_path_is_drawn_over_the_arm(dense_plan):
    figure = make_scene_figure(read_plan(dense_plan))
    for ax in figure.axes:
        lines = {line.get_gid(): line for line in ax.get_lines() if line.get_gid()}
        assert lines["initial-path"].get_linestyle() == "--"
        arm_z = max((c.get_zorder() for c in ax.collections if c.get_label().startswith("arm")), default=0)
        assert lines["guide-path"].get_zorder() > arm_z


def test_theta_plot_marks_the_dense_max_not_a_sampled_one(dense_plan):
    m = dense_plan["metrics"]
    figure = make_bending_figure(read_plan(dense_plan))
    marks = [line for ax in figure.axes for line in ax.get_lines() if line.get_gid() == "max-theta-mark"]
    assert len(marks) == 1  # on the optimised panel; the initial path has no dense re-check
    assert marks[0].get_xdata()[0] == pytest.approx(m["max_theta_time_s"])
    assert marks[0].get_ydata()[0] == pytest.approx(m["max_theta_deg"])
    assert m["max_theta_deg"] > np.max(dense_plan["motion"]["theta_deg"])  # higher than any stored step


def test_constraint_margins_values_and_thin_flags(dense_plan):
    m = dense_plan["metrics"]
    view = read_plan(dense_plan)
    rows = {row.name.split(" ")[0]: row for row in constraint_rows(view)}
    bend, clearance = rows["bending"], rows["clearance"]
    assert bend.margin == f"{30.0 - m['max_theta_deg']:.2f}°" and not bend.violated
    assert bend.where == f"t = {m['max_theta_time_s']:.1f} s, joint {m['max_theta_joint']}"
    assert f"obstacle #{m['clearance_obstacle_id']}" in clearance.where
    assert clearance.thin == (0 < m["min_clearance"] < 0.05 * view.diameter)
    thin = {row.name: row.thin for row in constraint_rows(view, MarginPolicy(thin_fraction=0.5))}
    assert thin[bend.name] == (30.0 - m["max_theta_deg"] < 15.0)
    assert not any(row.thin for row in constraint_rows(view, MarginPolicy(thin_fraction=0.0)))
    stiff = {row.name.split(" ")[0]: row for row in constraint_rows(read_plan(infeasible_plan()))}
    assert stiff["bending"].violated and stiff["bending"].status == "violated"


def test_page_summary_has_margins_provenance_and_no_raw_key_names(tmp_path, dense_plan):
    plan = json.loads(json.dumps(dense_plan))
    plan["snakeplan_version"] = "9.8.7"
    plan["scenario"]["source"] = "paper-5.1 (built-in)"
    plan["run"] = {"created": "2026-12-16T07:00:00+00:00", "command": "snakeplan plan paper-5.1 --out run"}
    build_report(plan, tmp_path, ReportOptions(thin_fraction=0.2, interactive=False))
    page = (tmp_path / REPORT_NAME).read_text(encoding="utf-8")
    summary = page[: page.index("<h2>Result</h2>")]
    for text in ("9.8.7", "2026-12-16T07:00:00+00:00", "paper-5.1 (built-in)", "snakeplan plan paper-5.1 --out run",
                 "bending angle θ ≤ θmax", f"{30 - plan['metrics']['max_theta_deg']:.2f}°", "below 20%"):
        assert html.escape(text) in summary, text
    text_only = re.sub(r"<[^>]+>", " ", re.sub(r"<(script|style)[^>]*>.*?</\1>", " ", page, flags=re.S))
    raw = [key for key in LABELS if "_" in key and re.search(rf"\b{key}\b", text_only)]
    assert raw == []


def test_interactive_view_data_frames_slider_and_hover(dense_plan):
    m = dense_plan["metrics"]
    view = read_plan(dense_plan)
    figure = scene_figure_dict(view, dense_plan["obstacles"], SceneOptions(max_frames=20))
    names = [trace["name"] for trace in figure["data"]]
    assert {"tank", "obstacle (real size)", "guide path", "initial path", "target", "arm"} <= set(names)
    assert any(n.startswith("envelope") for n in names)
    assert next(t for t in figure["data"] if t["name"] == "initial path")["line"]["dash"] == "dash"
    frames, steps = figure["frames"], figure["layout"]["sliders"][0]["steps"]
    assert len(frames) == len(steps) <= 20 + 3 and [s["args"][0][0] for s in steps] == [f["name"] for f in frames]
    times = [float(f["name"]) for f in frames]
    # the play buttons: every frame from the first, each shown until the next frame's time, so
    # 1x takes the motion time (the critical instants make the frames unevenly spaced)
    clock = frame_times(view, critical_instants(view), 20)
    assert len(clock) == len(frames) and np.allclose(clock, times, atol=0.005)
    gaps = np.diff(clock)
    assert gaps.max() > 1.5 * gaps.min()  # uneven: one fixed duration could not play it at 1x
    buttons = figure["layout"]["updatemenus"][0]["buttons"]
    assert [b["label"] for b in buttons] == ["▶ play 1×", "▶ play 10×", "❚❚ pause"]
    for button, speed in zip(buttons, (1.0, 10.0)):
        name, options = button["args"]
        assert name is None and "fromcurrent" not in options  # per-frame options follow the played list
        durations = np.array([f["duration"] for f in options["frame"]])
        assert len(durations) == len(frames) and durations[-1] == 0.0
        np.testing.assert_allclose(durations[:-1], 1000.0 * gaps / speed, atol=1e-3)
        assert durations.sum() == pytest.approx(1000.0 * m["motion_time_s"] / speed, abs=0.01 * len(frames))
    assert round(m["max_theta_time_s"], 2) in times and round(m["clearance_time_s"], 2) in times
    at_bend = frames[times.index(round(m["max_theta_time_s"], 2))]["data"][0]
    joints = arm_at(view, m["max_theta_time_s"])
    np.testing.assert_allclose(np.column_stack([at_bend["x"], at_bend["y"], at_bend["z"]]), joints, atol=5e-4)
    joint = m["max_theta_joint"]
    assert f"θ = {m['max_theta_deg']:.2f}°" in at_bend["text"][joint]
    clearance = link_clearances(joints[None], dense_plan["obstacles"], view.envelope_inflation, view.link_length)[0][0]
    assert f"clearance of link {joint}: {clearance[joint]:.3g} cm" in at_bend["text"][joint]
    opened = next(t for t in figure["data"] if t["name"] == "arm")
    assert opened["x"] == at_bend["x"]  # the view opens at the largest bend


def test_output_file_names_match_what_the_report_writes():
    assert output_files.REPORT_FILES == tuple(s.filename for s in FIGURES) + (ANIMATION[0], REPORT_NAME)


def test_interactive_view_of_a_dense_obstacle_field_stays_small(dense_plan):
    from snakeplan.report.scene3d import SOLID_OBSTACLE_LIMIT

    plan = json.loads(json.dumps(dense_plan))
    base = plan["obstacles"][0]
    rng = np.random.default_rng(5)
    plan["obstacles"] = [dict(base, id=k, center=[float(rng.uniform(-55, 55)), float(rng.uniform(-35, 35)), 28.0])
                         for k in range(SOLID_OBSTACLE_LIMIT + 1)]
    figure = scene_figure_dict(read_plan(plan), plan["obstacles"], SceneOptions(max_frames=10))
    names = [t["name"] for t in figure["data"]]
    assert f"obstacle centres ({SOLID_OBSTACLE_LIMIT + 1})" in names and "obstacle (real size)" not in names
    assert len(json.dumps(figure)) < 2_000_000
