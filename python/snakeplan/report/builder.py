"""build_report: every figure, the animation and report.html for one plan, each file
written atomically, with a progress callback per finished part."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping, Optional

from matplotlib.figure import Figure

from snakeplan.report.animation_gif import write_animation
from snakeplan.atomic_files import write_bytes_atomic, write_text_atomic
from snakeplan.report.base_figure import make_base_figure
from snakeplan.report.bending_figure import make_bending_figure
from snakeplan.report.constraint_margins import DEFAULT_THIN_FRACTION, MarginPolicy, constraint_rows
from snakeplan.report.convergence_figure import make_convergence_figure
from snakeplan.figure_output import png_bytes
from snakeplan.plan_view import PlanView, view_plan
from snakeplan.report.html_page import EmbeddedImage, PageContent, render_page
from snakeplan.report.interactive_scene import SceneOptions, scene_html
from snakeplan.report.rotation_figure import make_rotation_figure
from snakeplan.report.scene_figure import make_scene_figure
from snakeplan.run_info import RunInfo
from snakeplan.report.timed_commands_figure import make_timed_commands_figure


@dataclass(frozen=True)
class FigureSpec:
    filename: str
    title: str
    caption: str
    make: Callable[[PlanView], Figure]


FIGURES = (
    FigureSpec("scene.png", "Tank, obstacles, path and arm",
               "The arm at its critical instants (largest bend, smallest clearance, each target reached; links as "
               "thick lines, joints as dots, tip as a larger dot) on the guide path, with obstacles at real size and "
               "their envelopes (grown by the link radius and the safety margin); two perspectives and the three "
               "orthographic projections, all at equal scale (paper Fig. 8, 13).", make_scene_figure),
    FigureSpec("bending_angles.png", "Bending angles",
               "Bending angle θ of every joint over time against θmax, for the initial path (when the plan "
               "has one) and the optimised path; the ✕ is the dense re-check's maximum (paper Fig. 7, 12).",
               make_bending_figure),
    FigureSpec("rotation_angles.png", "Rotation angles",
               "The relative roll each module executes and the inertial azimuth of each link (Eq. 7) over time "
               "(paper Fig. 9, 14, 17).", make_rotation_figure),
    FigureSpec("base_motion.png", "Base displacement and speed",
               "Base feed s along the rail and its speed ṡ (Eq. 8) over time (paper Fig. 10, 14, 17).",
               make_base_figure),
    FigureSpec("timed_commands.png", "Executable commands and their rates",
               "The continuous commands (base feed, bends, unwrapped rolls) over the time-optimal timing, and the "
               "mean rate of each between plan steps against its limit (dashed): the motion is as fast as the "
               "modules allow and never faster.", make_timed_commands_figure),
    FigureSpec("convergence.png", "Convergence",
               "Best objective J (largest bending angle) and the constraint violation of the best particle per "
               "iteration; the dotted line marks the first feasible iteration.", make_convergence_figure),
)
ANIMATION = ("motion.gif", "Animation", "The arm entering through the hole and following the path.")
REPORT_NAME = "report.html"
INTERACTIVE = "interactive 3D view"


@dataclass(frozen=True)
class ReportOptions:
    thin_fraction: float = DEFAULT_THIN_FRACTION  # margins below this fraction of their scale are flagged
    interactive: bool = True  # the plotly 3D view in report.html
    scene: SceneOptions = SceneOptions()


def report_parts() -> list[str]:
    """The parts build_report reports progress for, in order."""
    return [spec.filename for spec in FIGURES] + [ANIMATION[0], INTERACTIVE, REPORT_NAME]


Progress = Callable[[str, int, int], None]  # (part just finished, parts done, parts in all)


def build_report(plan: Mapping[str, Any], out_dir: Path, options: ReportOptions = ReportOptions(),
                 progress: Optional[Progress] = None) -> list[Path]:
    """Writes the figures (PNG), the animation (GIF) and report.html into ``out_dir``
    (created if missing) and returns the paths written, report.html last. Raises
    ValueError naming the field when the plan lacks something a figure needs."""
    view = view_plan(plan)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    parts = report_parts()

    def done(part: str) -> None:
        if progress is not None:
            progress(part, parts.index(part) + 1, len(parts))

    written: list[Path] = []
    images: list[EmbeddedImage] = []
    for spec in FIGURES:
        data = png_bytes(spec.make(view))
        written.append(write_bytes_atomic(out_dir / spec.filename, data))
        images.append(EmbeddedImage(spec.title, spec.caption, "image/png", data))
        done(spec.filename)
    name, title, caption = ANIMATION
    gif = write_animation(view, out_dir / name)
    written.append(gif)
    images.insert(1, EmbeddedImage(title, caption, "image/gif", gif.read_bytes()))
    done(name)
    interactive = scene_html(view, view.obstacles, options.scene) if options.interactive else ""
    done(INTERACTIVE)
    run = RunInfo.from_plan(plan)
    content = PageContent(constraint_rows(view, MarginPolicy(options.thin_fraction)), options.thin_fraction, run,
                          run.scenario_source, interactive)
    written.append(write_text_atomic(out_dir / REPORT_NAME, render_page(view, images, content)))
    done(REPORT_NAME)
    return written
