"""report.html in a real browser (headless Chromium over the DevTools pipe): the page loads
with no network request and no console error, the interactive 3D scene (a WebGL canvas) and
its time slider and play button are there, the slider moves the arm, and a screenshot of the
scene shows a drawing. Skipped only when no Chromium is installed (CI installs it)."""
from __future__ import annotations

import io
import json
import time
from urllib.parse import urlparse

import numpy as np
import pytest
from PIL import Image

from headless_browser import Browser, find_chromium
from report_fixtures import paper_51_plan, with_dense_metrics
from snakeplan.report import build_report

CHROMIUM = find_chromium()
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="no chromium on this machine (Debian: apt install chromium)")


@pytest.fixture(scope="module")
def loaded_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("browser")
    build_report(with_dense_metrics(paper_51_plan()), out)
    with Browser(CHROMIUM) as browser:
        browser.open(out / "report.html")
        browser.wait_for("document.getElementById('scene3d').dataset.ready === '1' || "
                         "document.getElementById('scene3d-status').textContent.includes('could not')")
        time.sleep(0.5)  # the first WebGL frame
        yield browser, out


def test_page_makes_no_network_request_and_logs_no_error(loaded_report):
    browser, out = loaded_report
    page = (out / "report.html").resolve().as_uri()
    schemes = {urlparse(url).scheme for url in browser.log.requests}
    assert browser.log.requests[0] == page
    assert schemes <= {"file", "data"}, browser.log.requests
    assert [url for url in browser.log.requests if url.startswith("file:")] == [page]
    assert browser.log.errors == []
    assert browser.evaluate("document.getElementById('scene3d-status').textContent") == ""


def test_scene_slider_and_play_button_are_there_and_the_slider_moves_the_arm(loaded_report):
    browser, out = loaded_report
    figure = json.loads(browser.evaluate("document.getElementById('scene3d-figure').textContent"))
    state = browser.evaluate("""(() => { const e = document.getElementById('scene3d');
        return {canvases: e.querySelectorAll('canvas').length, sliders: e.querySelectorAll('.slider-container').length,
                buttons: Array.from(e.querySelectorAll('.updatemenu-button')).map(b => b.textContent),
                traces: e._fullData.length, frames: e._transitionData._frames.length,
                scene: !!e._fullLayout.scene._scene}; })()""")
    assert state["canvases"] >= 1 and state["scene"], state  # the WebGL 3D scene
    assert state["sliders"] == 1 and any("play" in b for b in state["buttons"]), state
    assert state["traces"] == len(figure["data"]) and state["frames"] == len(figure["frames"])
    arm = [t["name"] for t in figure["data"]].index("arm")
    last = figure["frames"][-1]
    moved = browser.evaluate(f"""(async () => {{ const e = document.getElementById('scene3d');
        await Plotly.animate(e, [{json.dumps(last['name'])}], {{frame: {{duration: 0, redraw: true}},
                                                             transition: {{duration: 0}}, mode: 'immediate'}});
        return Array.from(e.data[{arm}].x); }})()""")
    assert moved == last["data"][0]["x"]
    assert browser.log.errors == []


def test_screenshot_of_the_scene_has_content(loaded_report):
    browser, _ = loaded_report
    image = Image.open(io.BytesIO(browser.screenshot("#scene3d"))).convert("RGB")
    assert image.width >= 800 and image.height >= 600
    pixels = np.asarray(image, dtype=int)
    drawn = (np.abs(pixels - 255).sum(axis=2) > 60).mean()
    colours = len(np.unique(pixels.reshape(-1, 3)[::7], axis=0))
    assert 0.03 < drawn < 0.9, drawn  # neither blank nor one flat colour
    assert colours > 100, colours
    red = ((pixels[..., 0] > 140) & (pixels[..., 1] < 80) & (pixels[..., 2] < 80)).sum()
    assert red > 50, "no obstacle (red) is visible"
    indigo = ((pixels[..., 2] > 90) & (pixels[..., 0] < 60) & (pixels[..., 1] < 60)).sum()
    assert indigo > 200, "no arm (indigo) is visible"
