"""Reports: every file written (atomically), figures that show the plan's own data at equal
scale, a self-contained HTML page, an animated GIF, any obstacle type, infeasible plans."""
from __future__ import annotations

import base64
import copy
import html
import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from report_fixtures import infeasible_plan, paper_51_plan, two_target_mixed_plan
from snakeplan.report import FIGURES, build_report, read_plan
from snakeplan.atomic_files import atomic_target, write_bytes_atomic
from snakeplan.report.bending_figure import make_bending_figure
from snakeplan.report.base_figure import make_base_figure
from snakeplan.report.convergence_figure import make_convergence_figure
from snakeplan.report.joint_series import break_wraps
from snakeplan.report.obstacle_meshes import world_polygons
from snakeplan.report.rotation_figure import make_rotation_figure
from snakeplan.report.scene3d import clip_segments
from snakeplan.report.scene_figure import make_scene_figure
from snakeplan.figure_style import DPI

EXPECTED_FILES = {spec.filename for spec in FIGURES} | {"motion.gif", "report.html"}


@pytest.fixture(scope="module")
def paper_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    plan = paper_51_plan()
    return plan, out, build_report(plan, out)


def _lines_by_gid(figure, prefix: str) -> dict[int, object]:
    lines = {}
    for ax in figure.axes:
        for line in ax.get_lines():
            gid = line.get_gid() or ""
            if gid.startswith(prefix + "-") and gid[len(prefix) + 1:].isdigit():
                lines[int(gid[len(prefix) + 1:])] = line
    return lines


# --- files ------------------------------------------------------------------------------

def test_build_report_writes_every_file_non_empty_and_no_temporaries(paper_report):
    _, out, paths = paper_report
    assert {p.name for p in paths} == EXPECTED_FILES
    assert paths[-1].name == "report.html"
    for path in paths:
        assert path.parent == out and path.stat().st_size > 1000, path
        assert path.stat().st_mode & 0o044 == 0o044, f"{path.name} is not readable by others"
    assert sorted(p.name for p in out.iterdir()) == sorted(EXPECTED_FILES)  # no temporary left over


def test_pngs_decode_at_the_figure_size(paper_report):
    plan, out, _ = paper_report
    view = read_plan(plan)
    for spec in FIGURES:
        width, height = spec.make(view).get_size_inches() * DPI
        with Image.open(out / spec.filename) as image:
            assert image.format == "PNG"
            image.load()  # decodes every pixel
            assert image.size == (round(width), round(height)), spec.filename
            pixels = np.asarray(image.convert("L"))
            assert pixels.std() > 10, f"{spec.filename} looks blank"


def test_gif_is_animated_and_frames_differ(paper_report):
    _, out, _ = paper_report
    with Image.open(out / "motion.gif") as gif:
        assert gif.format == "GIF" and gif.n_frames > 30
        gif.seek(0)
        first = np.asarray(gif.convert("RGB"), dtype=int)
        gif.seek(gif.n_frames - 1)
        last = np.asarray(gif.convert("RGB"), dtype=int)
    assert np.abs(first - last).sum(axis=2).astype(bool).mean() > 0.001  # the arm moved


def test_html_embeds_every_figure_and_references_nothing_outside(paper_report):
    _, out, _ = paper_report
    page = (out / "report.html").read_text(encoding="utf-8")
    for name, mime in [(spec.filename, "image/png") for spec in FIGURES] + [("motion.gif", "image/gif")]:
        encoded = base64.b64encode((out / name).read_bytes()).decode("ascii")
        assert f'src="data:{mime};base64,{encoded}"' in page, name
    outside = re.sub(r"data:image/(png|gif);base64,[A-Za-z0-9+/=]+", "", page)
    # the interactive view: the figure as JSON, plotly.js packed, one inline loader (the
    # headless-browser test checks that the page then fetches nothing)
    scripts = re.findall(r"<script([^>]*)>", outside)
    assert scripts == [' type="application/json" id="scene3d-figure"',
                       ' type="application/octet-stream" id="plotly-js-gz"', ""]
    outside = re.sub(r'<script type="application/octet-stream" id="plotly-js-gz">[A-Za-z0-9+/=]+</script>', "",
                     outside)
    assert "http" not in outside.lower()
    assert "<link" not in outside.lower() and "url(" not in outside.lower()
    assert re.findall(r'src="(?!data:)', page) == []


def test_html_shows_the_metrics_and_scenario(paper_report):
    plan, out, _ = paper_report
    page = (out / "report.html").read_text(encoding="utf-8")
    m = plan["metrics"]
    for text in ("feasible", f"{m['max_theta_deg']:.2f}°", f"{30 - m['max_theta_deg']:.2f}°",
                 f"{m['min_clearance']:.3g} cm", "42 (42 spheres)",
                 "12 links × 9 cm", "120 × 80 × 30 cm", "(50, 30, 0) cm", "random seed", "threads",
                 "time to the first feasible path", "total planning time", "path evaluations"):
        assert html.escape(text) in page, text


# --- figures show the plan's own data ------------------------------------------------------

def test_theta_plot_draws_exactly_the_plan_theta_and_the_limit():
    plan = paper_51_plan()
    view = read_plan(plan)
    figure = make_bending_figure(view)
    theta = np.asarray(plan["motion"]["theta_deg"])
    initial = np.asarray(plan["initial_motion"]["theta_deg"])
    for prefix, expected in (("theta", theta), ("initial-theta", initial)):
        lines = _lines_by_gid(figure, prefix)
        assert sorted(lines) == list(range(plan["manipulator"]["num_links"]))
        for joint, line in lines.items():
            np.testing.assert_array_equal(line.get_ydata(), expected[:, joint])
            # the optimised path on the timed clock; the initial one was never timed
            clock = (plan["timing"]["time_s"] if prefix == "theta"
                     else np.arange(len(expected)) * plan["motion"]["period"])
            np.testing.assert_allclose(line.get_xdata(), clock)
    limits = [line for ax in figure.axes for line in ax.get_lines() if str(line.get_label()).startswith("θmax")]
    assert len(limits) == 2 and all(np.all(np.asarray(line.get_ydata()) == 30.0) for line in limits)


def test_theta_plot_without_initial_motion_has_one_panel():
    view = read_plan(two_target_mixed_plan())
    figure = make_bending_figure(view)
    assert _lines_by_gid(figure, "initial-theta") == {}
    assert len(_lines_by_gid(figure, "theta")) == view.num_links


def test_rotation_and_base_figures_draw_the_plan_data():
    plan = paper_51_plan()
    view = read_plan(plan)
    rotation = make_rotation_figure(view)
    roll = np.asarray(plan["motion"]["phi_relative_deg"])
    azimuth = np.asarray(plan["motion"]["phi_azimuth_deg"])
    links = np.diff(np.asarray(plan["motion"]["joints"]), axis=1)
    vertical = np.hypot(links[..., 0], links[..., 1]) < 1e-9
    for joint, line in _lines_by_gid(rotation, "phi-relative").items():
        np.testing.assert_array_equal(line.get_ydata(), break_wraps(roll)[:, joint])
    lines = _lines_by_gid(rotation, "phi-azimuth")
    assert len(lines) == view.num_links
    for joint, line in lines.items():
        drawn = np.asarray(line.get_ydata())
        assert np.all(np.isnan(drawn[vertical[:, joint]]))  # undefined azimuth is not drawn
        shown = ~np.isnan(drawn)
        np.testing.assert_array_equal(drawn[shown], azimuth[shown, joint])
    base = make_base_figure(view)
    drawn = {line.get_gid(): line for ax in base.axes for line in ax.get_lines()}
    np.testing.assert_array_equal(drawn["base-s"].get_ydata(), plan["motion"]["base_s"])
    # on the timed clock: the mean speed between timed steps (not the untimed per-portion speed)
    timed_speed = np.diff(plan["motion"]["base_s"]) / np.diff(plan["timing"]["time_s"])
    np.testing.assert_allclose(drawn["base-speed"].get_ydata()[:-1], timed_speed)
    np.testing.assert_array_equal(drawn["base-s"].get_xdata(), plan["timing"]["time_s"])


def test_convergence_plots_positive_violation_on_log_scale_and_marks_first_feasible():
    plan = paper_51_plan()
    figure = make_convergence_figure(read_plan(plan))
    violation = np.asarray(plan["history"]["violation"])
    line = next(l for ax in figure.axes for l in ax.get_lines() if l.get_gid() == "violation")
    np.testing.assert_array_equal(line.get_ydata(), violation[violation > 0])
    assert line.axes.get_yscale() == "log"
    first = int(np.flatnonzero(violation == 0)[0])
    marks = [l for ax in figure.axes for l in ax.get_lines() if l.get_linestyle() == ":" and len(l.get_xdata())]
    assert marks and all(np.all(np.asarray(m.get_xdata()) == first) for m in marks)
    best = next(l for ax in figure.axes for l in ax.get_lines() if l.get_gid() == "best-objective")
    np.testing.assert_array_equal(best.get_ydata(), plan["history"]["best_objective_deg"])


def test_scene_axes_contain_the_whole_tank_at_equal_scale():
    plan = paper_51_plan()
    figure = make_scene_figure(read_plan(plan))
    lo, hi = np.array(plan["tank"]["min"]), np.array(plan["tank"]["max"])
    three_d = [ax for ax in figure.axes if ax.name == "3d"]
    assert len(three_d) == 2
    for ax in three_d:
        limits = np.array([ax.get_xlim(), ax.get_ylim(), ax.get_zlim()])
        assert np.all(limits[:, 0] <= lo) and np.all(limits[:, 1] >= hi)
        aspect = np.asarray(ax.get_box_aspect())
        np.testing.assert_allclose(aspect / aspect[0], np.diff(limits, axis=1).ravel() / np.diff(limits[0]))
    flat = [ax for ax in figure.axes if ax.name == "rectilinear"]
    assert len(flat) == 3
    for ax in flat:
        x0, x1 = ax.get_xlim()
        y0, y1 = ax.get_ylim()
        assert ax.get_aspect() == 1.0
        horizontal, vertical = {"x": 0, "y": 1}[ax.get_xlabel()[0]], {"y": 1, "z": 2}[ax.get_ylabel()[0]]
        assert x0 <= lo[horizontal] and x1 >= hi[horizontal] and y0 <= lo[vertical] and y1 >= hi[vertical]


def test_scene_draws_the_arm_poses_with_every_joint_above_the_cut():
    plan = paper_51_plan()
    view = read_plan(plan)
    figure = make_scene_figure(view)
    top = next(ax for ax in figure.axes if ax.get_title().startswith("top view"))
    joints = np.asarray(plan["motion"]["joints"])
    last = joints[-1][joints[-1][:, 2] >= -6.0]  # the scene shows 6 cm of rail below the floor
    drawn = [np.column_stack(line.get_data()) for line in top.get_lines() if line.get_marker() == "o"]
    assert any(d.shape == (len(last), 2) and np.allclose(d, last[:, :2]) for d in drawn)


# --- any plan ----------------------------------------------------------------------------

def test_two_targets_and_every_obstacle_type_render(tmp_path):
    plan = two_target_mixed_plan()
    paths = build_report(plan, tmp_path / "nested" / "out")
    assert {p.name for p in paths} == EXPECTED_FILES
    figure = make_scene_figure(read_plan(plan))
    top = next(ax for ax in figure.axes if ax.get_title().startswith("top view"))
    stars = [np.column_stack(l.get_data()) for l in top.get_lines() if l.get_marker() == "*"]
    np.testing.assert_array_equal(stars[0], np.asarray(plan["targets"])[:, :2])
    assert {o["type"] for o in plan["obstacles"]} == {"sphere", "box", "cylinder", "capsule", "mesh"}


def test_plan_with_numpy_arrays_reads_like_its_json_form():
    plan = paper_51_plan()
    arrays = copy.deepcopy(plan)
    arrays["motion"] = {k: np.asarray(v) if isinstance(v, list) else v for k, v in plan["motion"].items()}
    arrays["segments"] = np.asarray(plan["segments"])
    arrays["initial_segments"] = np.asarray(plan["initial_segments"])
    from_json, from_arrays = read_plan(plan), read_plan(arrays)
    for name in ("joints", "theta_deg", "phi_azimuth_deg", "base_s", "initial_theta_deg"):
        np.testing.assert_array_equal(getattr(from_arrays, name), getattr(from_json, name))
    pairs = zip(from_arrays.segments + from_arrays.initial_segments, from_json.segments + from_json.initial_segments)
    for a, b in pairs:
        np.testing.assert_array_equal(a, b)


def test_infeasible_plan_renders_with_its_reason(tmp_path):
    plan = infeasible_plan()
    build_report(plan, tmp_path)
    page = (tmp_path / "report.html").read_text(encoding="utf-8")
    reason = plan["metrics"]["reason"]
    assert "infeasible" in page and html.escape(reason) in page
    assert re.search(r"<td class=\"num \">bending angle θ ≤ θmax</td><td class=\"num \">28\.1\d°</td>"
                     r"<td class=\"num \">20°</td><td class=\"num fail\">-8\.1\d°</td>", page)
    figure = make_scene_figure(read_plan(plan))
    assert "INFEASIBLE" in figure.get_suptitle()
    shown = [t.get_text() for t in figure.texts if t.get_gid() == "infeasible-reason"]
    assert len(shown) == 1 and shown[0].replace("\n", " ") == reason


def test_plan_missing_or_malformed_fields_are_named():
    plan = paper_51_plan()
    broken = copy.deepcopy(plan)
    del broken["motion"]["joints"]
    with pytest.raises(ValueError, match=r"motion\.joints"):
        read_plan(broken)
    broken = copy.deepcopy(plan)
    broken["motion"]["theta_deg"] = broken["motion"]["theta_deg"][:-1]
    with pytest.raises(ValueError, match=r"motion\.theta_deg.*shape"):
        read_plan(broken)
    broken = copy.deepcopy(plan)
    broken["obstacles"][3]["type"] = "torus"
    with pytest.raises(ValueError, match=r"obstacles\[3\]\.type"):
        read_plan(broken)


def test_no_pyplot_figure_is_left_open(paper_report):
    import matplotlib.pyplot as plt

    assert plt.get_fignums() == []


# --- geometry of what is drawn -------------------------------------------------------------

def _view_obstacles():
    return {o.type: o for o in read_plan(two_target_mixed_plan()).obstacles}


def test_sphere_and_capsule_polygons_lie_on_their_surfaces():
    obstacles = _view_obstacles()
    sphere = obstacles["sphere"]
    for inflation in (0.0, 3.0):
        points = np.concatenate(world_polygons(sphere, inflation))
        np.testing.assert_allclose(np.linalg.norm(points - sphere.center, axis=1), sphere.radius + inflation)
    capsule = obstacles["capsule"]
    axis = capsule.rotation[:, 2]
    a = capsule.center - axis * capsule.length / 2
    points = np.concatenate(world_polygons(capsule, 0.0))
    t = np.clip((points - a) @ axis, 0, capsule.length)
    distance = np.linalg.norm(points - (a + t[:, None] * axis), axis=1)
    np.testing.assert_allclose(distance, capsule.radius, atol=1e-9)
    assert np.ptp((points - a) @ axis) == pytest.approx(capsule.length + 2 * capsule.radius)


def test_box_and_cylinder_polygons_match_their_dimensions():
    obstacles = _view_obstacles()
    box = obstacles["box"]
    local = (np.concatenate(world_polygons(box, 1.0)) - box.center) @ box.rotation
    np.testing.assert_allclose(np.abs(local), np.broadcast_to(box.half_extents + 1.0, local.shape))
    cylinder = obstacles["cylinder"]
    local = (np.concatenate(world_polygons(cylinder, 0.0)) - cylinder.center) @ cylinder.rotation
    np.testing.assert_allclose(np.hypot(local[:, 0], local[:, 1]), cylinder.radius)
    np.testing.assert_allclose(np.abs(local[:, 2]), cylinder.length / 2)
    mesh = obstacles["mesh"]
    drawn = np.concatenate(world_polygons(mesh, 0.0))
    np.testing.assert_allclose(np.unique(drawn, axis=0), np.unique(mesh.vertices + mesh.center, axis=0))
    assert world_polygons(mesh, 3.0) == []


def test_clip_segments_cuts_at_the_plane_and_drops_what_is_below():
    points = np.array([[0.0, 0.0, -10.0], [0.0, 0.0, -8.0], [0.0, 0.0, -2.0], [4.0, 0.0, 2.0]])
    segments = clip_segments(points, -6.0)
    np.testing.assert_allclose(segments, [[[0, 0, -6], [0, 0, -2]], [[0, 0, -2], [4, 0, 2]]])
    assert clip_segments(points, 5.0).shape == (0, 2, 3)


def test_break_wraps_only_hides_the_jump():
    values = np.array([[170.0, 10.0], [179.0, 12.0], [-178.0, 14.0], [-170.0, 16.0]])
    out = break_wraps(values)
    assert np.isnan(out[2, 0]) and np.isnan(out).sum() == 1
    np.testing.assert_array_equal(out[~np.isnan(out)], values[~np.isnan(out)])


def test_atomic_write_keeps_the_old_file_when_writing_fails(tmp_path):
    target = tmp_path / "figure.png"
    write_bytes_atomic(target, b"old")
    with pytest.raises(RuntimeError):
        with atomic_target(target) as temporary:
            temporary.write_bytes(b"half")
            raise RuntimeError("disk full")
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["figure.png"]
    write_bytes_atomic(target, b"new")
    assert target.read_bytes() == b"new"
