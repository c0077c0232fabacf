"""The report draws inspection tasks: the approach arrows and numbered targets in a single
plan's interactive and static scenes, and for an inspection every insertion, the visiting order
and the arrows (checked in the figure data, against the plans and targets they come from)."""
from __future__ import annotations

import json

import numpy as np
import pytest
from matplotlib.text import Annotation

from snakeplan.inspection import plan_inspection, plan_insertion
from snakeplan.inspection_output import write_inspection
from snakeplan.inspection_targets import make_target
from snakeplan.plan_view import view_plan
from snakeplan.report.approach_arrows import ARROW_LABEL
from snakeplan.report.inspection_scene import inspection_figure_dict
from snakeplan.report.interactive_scene import scene_figure_dict
from snakeplan.report.scene_figure import make_scene_figure
from snakeplan.scenario import load_scenario


def target(*args, **kwargs):
    t, errors = make_target(*args, **kwargs)
    assert not errors, errors
    return t


@pytest.fixture(scope="module")
def paper():
    return load_scenario("paper-5.1").with_overrides(threads=2, stop="first-feasible")


@pytest.fixture(scope="module")
def wall_plan(paper):
    """A wall target approached along +x with a stand-off of 4."""
    result = plan_insertion(paper, [target((60.0, 0.0, 15.0), (1.0, 0.0, 0.0), 5.0, 4.0)])
    assert result.feasible
    return result.to_dict()


@pytest.fixture(scope="module")
def inspection(paper, tmp_path_factory):
    targets = [target((40, 30, 0), (0, 0, -1), 5.0), target((-40, 30, 0), (0, 0, -1), 5.0),
               target((-30, -20, 12))]
    result = plan_inspection(paper, targets, order="best")
    out = tmp_path_factory.mktemp("inspection")
    write_inspection(result, out)
    plans = [json.loads((out / f"insertion-{i}" / "plan.json").read_text()) for i in range(1, len(result.groups) + 1)]
    return result, json.loads((out / "inspection.json").read_text()), plans, out


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def test_interactive_scene_of_a_plan_holds_the_approach_arrow_ending_at_the_inspected_point(wall_plan):
    figure = scene_figure_dict(view_plan(wall_plan), wall_plan["obstacles"])
    shaft = next(t for t in figure["data"] if t["name"] == ARROW_LABEL and t["type"] == "scatter3d")
    tail, head = (np.array([shaft[c][k] for c in "xyz"]) for k in (0, 1))
    np.testing.assert_allclose(head, [60.0, 0.0, 15.0], atol=1e-3)  # the point looked at, not the tip
    np.testing.assert_allclose(_unit(head - tail), [1.0, 0.0, 0.0], atol=1e-4)
    tip = np.asarray(wall_plan["targets"][0])
    assert np.linalg.norm(head - tail) > np.linalg.norm(head - tip) + 1.0  # starts before the tip point
    cone = next(t for t in figure["data"] if t["type"] == "cone")
    np.testing.assert_allclose([cone["u"][0], cone["v"][0], cone["w"][0]], [1.0, 0.0, 0.0], atol=1e-3)
    targets = next(t for t in figure["data"] if t["name"] == "target")
    assert targets["text"] == ["1"]


def test_static_scene_of_a_plan_draws_the_approach_arrow_in_3d_and_in_each_projection(wall_plan):
    figure = make_scene_figure(view_plan(wall_plan))
    axes3d = [ax for ax in figure.axes if ax.name == "3d"]
    assert axes3d and all(any(c.get_gid() == "approach-arrows" for c in ax.collections) for ax in axes3d)
    flat = [ax for ax in figure.axes if ax.name != "3d"]
    heads = [a.xy for ax in flat for a in ax.texts if isinstance(a, Annotation) and a.get_gid() == "approach-arrow"]
    assert len(heads) == 3  # top, front, side
    expected = {(60.0, 0.0), (60.0, 15.0), (0.0, 15.0)}  # (x, y), (x, z), (y, z) of the point
    assert {tuple(np.round(h, 6)) for h in heads} == expected


def test_inspection_scene_draws_every_insertion_the_visiting_order_and_the_arrows(inspection):
    result, summary, plans = inspection[:3]
    figure = inspection_figure_dict(summary, plans)
    paths = [t for t in figure["data"] if t["name"].startswith("insertion ")]
    assert len(paths) == len(result.groups) >= 2
    for trace, plan, group in zip(paths, plans, result.groups):
        np.testing.assert_allclose(np.column_stack([trace["x"], trace["y"], trace["z"]]),
                                   np.asarray(plan["path"]["points"]), atol=1e-3)
        assert trace["name"].endswith(", ".join(str(k) for k in group))
    marks = next(t for t in figure["data"] if t["name"] == "target (visiting order)")
    visiting = [k for g in result.groups for k in g]
    assert marks["text"] == [str(n) for n in range(1, len(visiting) + 1)]
    tips = np.column_stack([marks["x"], marks["y"], marks["z"]])
    np.testing.assert_allclose(tips, [result.targets[k].tip for k in visiting], atol=1e-3)
    shaft = next(t for t in figure["data"] if t["name"] == ARROW_LABEL and t["type"] == "scatter3d")
    assert len(shaft["x"]) == 3 * 2  # two approached targets: tail, head, break each
    for a in range(2):
        tail, head = (np.array([shaft[c][3 * a + k] for c in "xyz"]) for k in (0, 1))
        np.testing.assert_allclose(_unit(head - tail), [0.0, 0.0, -1.0], atol=1e-4)


def test_inspection_report_page_holds_the_scene_the_totals_and_each_insertion(inspection):
    result, summary, plans, out = inspection
    page = (out / "report.html").read_text()
    assert "Interactive 3D view" in page and "scene3d-figure" in page
    for i in range(1, len(result.groups) + 1):
        assert f"insertion-{i}/plan.json" in page
    assert f"{result.reached} of 3" in page
    assert ("timed motion time" if summary["objective"] == "motion_time_s" else "no timing") in page


def test_inspection_report_loads_in_a_browser_without_errors_and_plots_the_arrows(inspection):
    import time

    from headless_browser import Browser, find_chromium

    chromium = find_chromium()
    if chromium is None:
        pytest.skip("no chromium on this machine")
    out = inspection[3]
    with Browser(chromium) as browser:
        browser.open(out / "report.html")
        browser.wait_for("document.getElementById('scene3d').dataset.ready === '1' || "
                         "document.getElementById('scene3d-status').textContent.includes('could not')")
        time.sleep(0.5)
        assert browser.log.errors == []
        assert browser.evaluate("document.getElementById('scene3d-status').textContent") == ""
        types = browser.evaluate("JSON.stringify(document.getElementById('scene3d').data.map(t => t.type))")
        assert "cone" in json.loads(types)
