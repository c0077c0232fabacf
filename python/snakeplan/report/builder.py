"""build_report: every figure, the animation and report.html for one plan, each file
written atomically."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping

from matplotlib.figure import Figure

from snakeplan.report.animation_gif import write_animation
from snakeplan.atomic_files import write_bytes_atomic, write_text_atomic
from snakeplan.report.base_figure import make_base_figure
from snakeplan.report.bending_figure import make_bending_figure
from snakeplan.report.convergence_figure import make_convergence_figure
from snakeplan.figure_output import png_bytes
from snakeplan.report.html_page import EmbeddedImage, render_page
from snakeplan.plan_view import PlanView, view_plan
from snakeplan.report.rotation_figure import make_rotation_figure
from snakeplan.report.scene_figure import make_scene_figure


@dataclass(frozen=True)
class FigureSpec:
    filename: str
    title: str
    caption: str
    make: Callable[[PlanView], Figure]


FIGURES = (
    FigureSpec("scene.png", "Tank, obstacles, path and arm",
               "The arm (links as thick lines, joints as dots, tip as a larger dot) at several instants along the "
               "guide path, with obstacles at real size and their envelopes (grown by the link radius and the "
               "safety margin); two perspectives and the three orthographic projections, all at equal scale "
               "(paper Fig. 8, 13).", make_scene_figure),
    FigureSpec("bending_angles.png", "Bending angles",
               "Bending angle θ of every joint over time against θmax, for the initial path (when the plan "
               "has one) and the optimised path (paper Fig. 7, 12).", make_bending_figure),
    FigureSpec("rotation_angles.png", "Rotation angles",
               "The relative roll each module executes and the inertial azimuth of each link (Eq. 7) over time "
               "(paper Fig. 9, 14, 17).", make_rotation_figure),
    FigureSpec("base_motion.png", "Base displacement and speed",
               "Base feed s along the rail and its speed ṡ (Eq. 8) over time (paper Fig. 10, 14, 17).",
               make_base_figure),
    FigureSpec("convergence.png", "Convergence",
               "Best objective J (largest bending angle) and the constraint violation of the best particle per "
               "iteration; the dotted line marks the first feasible iteration.", make_convergence_figure),
)
ANIMATION = ("motion.gif", "Animation", "The arm entering through the hole and following the path.")
REPORT_NAME = "report.html"


def build_report(plan: Mapping[str, Any], out_dir: Path) -> list[Path]:
    """Writes the figures (PNG), the animation (GIF) and report.html into ``out_dir``
    (created if missing) and returns the paths written, report.html last. Raises
    ValueError naming the field when the plan lacks something a figure needs."""
    view = view_plan(plan)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    images: list[EmbeddedImage] = []
    for spec in FIGURES:
        data = png_bytes(spec.make(view))
        written.append(write_bytes_atomic(out_dir / spec.filename, data))
        images.append(EmbeddedImage(spec.title, spec.caption, "image/png", data))
    name, title, caption = ANIMATION
    gif = write_animation(view, out_dir / name)
    written.append(gif)
    images.insert(1, EmbeddedImage(title, caption, "image/gif", gif.read_bytes()))
    written.append(write_text_atomic(out_dir / REPORT_NAME, render_page(view, images)))
    return written
