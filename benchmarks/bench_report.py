"""Report rendering time: each figure, the GIF, the interactive view and the whole build_report
for one plan, and the blitted GIF writer against the straightforward one (FuncAnimation +
PillowWriter: a full redraw and a median-cut palette per frame) on the same frames and size,
as a ratio.

    python benchmarks/bench_report.py [plan.json] [--repeat N]

Without a plan.json it plans the built-in paper-5.1 scenario (seed 1) first.
"""
from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from matplotlib.animation import FuncAnimation, PillowWriter

from snakeplan.report import FIGURES, build_report, read_plan
from snakeplan import figure_style as style
from snakeplan.report import scene3d
from snakeplan.report.animation_gif import frame_steps, write_animation
from snakeplan.figure_output import new_figure, png_bytes
from snakeplan.report.interactive_scene import scene_html


def best_of(repeat: int, work) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return min(times)


def straightforward_gif(view, path: Path, frames: int = 60, fps: int = 15, dpi: int = 110) -> None:
    """The reference: the same scene redrawn in full for every frame by FuncAnimation."""
    figure = new_figure(6.4, 6.4)
    figure.set_dpi(dpi)
    ax = figure.add_subplot(projection="3d")
    box = scene3d.scene_box(view)
    scene3d.setup_axes(ax, box, view.unit)
    scene3d.draw_tank(ax, view)
    scene3d.draw_obstacles(ax, view, resolution=10)
    scene3d.draw_targets(ax, view)
    scene3d.draw_paths(ax, view, box, initial=False)
    ax.set_axis_off()
    arm = scene3d.arm_artists(ax, style.ARM_COLOR, "arm", linewidth=3.2, joint_color="k")

    def update(step):
        scene3d.set_arm(arm, view.joints[step], box.lower[2])
        return ()

    animation = FuncAnimation(figure, update, frames=list(frame_steps(view, frames)), blit=False, repeat=False)
    animation.save(path, writer=PillowWriter(fps=fps), dpi=dpi)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("plan", nargs="?", type=Path)
    parser.add_argument("--repeat", type=int, default=2)
    args = parser.parse_args()
    if args.plan:
        plan = json.loads(args.plan.read_text())
    else:
        from snakeplan.planning import plan as make_plan

        plan = make_plan("paper-5.1", seed=1).to_dict()
    view = read_plan(plan)
    print(f"plan: {view.name}, {view.num_steps} steps, {view.num_links} links, {len(view.obstacles)} obstacles")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        for spec in FIGURES:
            seconds = best_of(args.repeat, lambda: png_bytes(spec.make(view)))
            print(f"  {spec.filename:<20} {seconds:6.2f} s")
        blitted = best_of(args.repeat, lambda: write_animation(view, out / "blitted.gif"))
        reference = best_of(args.repeat, lambda: straightforward_gif(view, out / "reference.gif"))
        print(f"  {'motion.gif':<20} {blitted:6.2f} s   (straightforward FuncAnimation: {reference:.2f} s, "
              f"ratio {reference / blitted:.1f}x)")
        interactive = best_of(args.repeat, lambda: scene_html(view, plan["obstacles"]))
        print(f"  {'interactive view':<20} {interactive:6.2f} s   ({len(scene_html(view, plan['obstacles'])) / 1e6:.2f} MB "
              "of report.html)")
        total = best_of(args.repeat, lambda: build_report(plan, out / "report"))
        print(f"  build_report total   {total:6.2f} s")


if __name__ == "__main__":
    main()
