"""An animated GIF of the arm entering through the hole and following the path, in one 3D
view. The static scene is drawn once; per frame only the arm and the caption are drawn over
it (blitting), so 60 frames cost about as much as a few full draws."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import numpy as np
from matplotlib.animation import PillowWriter
from PIL import Image, ImageChops

from snakeplan import figure_style as style
from snakeplan.report import scene3d
from snakeplan.atomic_files import atomic_target
from snakeplan.figure_output import new_figure
from snakeplan.plan_view import PlanView


def canvas_image(figure, crop: Optional[tuple[int, int, int, int]] = None) -> Image.Image:
    canvas = figure.canvas
    width, height = canvas.get_width_height(physical=True)
    image = Image.frombuffer("RGBA", (width, height), bytes(canvas.buffer_rgba()), "raw", "RGBA", 0, 1)
    return (image.crop(crop) if crop else image).convert("RGB")


def content_rows(image: Image.Image, caption_px: int) -> tuple[int, int, int, int]:
    """The full width and the rows that hold the drawing (a 3D axes is square, so a wide tank
    leaves empty bands above and below), plus room for the caption above."""
    box = ImageChops.difference(image, Image.new("RGB", image.size, "white")).getbbox()
    top, bottom = (box[1], box[3]) if box else (0, image.height)
    return 0, max(0, top - caption_px), image.width, min(image.height, bottom + 4)


class BlittedPillowWriter(PillowWriter):
    """PillowWriter that takes each frame from the canvas as the caller has drawn it
    (instead of redrawing the whole figure) and maps it onto one fixed palette (instead of a
    median-cut quantisation per frame, which costs more than the drawing). It fills
    PillowWriter's own frame list, so ``finish`` writes the GIF as usual."""

    def __init__(self, palette: Image.Image, crop: tuple[int, int, int, int], fps: int) -> None:
        super().__init__(fps=fps)
        self._palette = palette
        self._crop = crop

    def grab_frame(self, **savefig_kwargs) -> None:
        frame = canvas_image(self.fig, self._crop)
        self._frames.append(frame.quantize(palette=self._palette, dither=Image.Dither.NONE))


def frame_steps(view: PlanView, frames: int) -> np.ndarray:
    """Up to ``frames`` motion steps from the first to the last, evenly spread."""
    return np.unique(np.linspace(0, view.num_steps - 1, min(frames, view.num_steps)).round().astype(int))


def write_animation(view: PlanView, path: Path, frames: int = 60, fps: int = 15, dpi: int = 80) -> Path:
    """The moving arm is drawn over the static scene (always in front of obstacles)."""
    figure = new_figure(6.4, 6.4)
    figure.set_dpi(dpi)
    figure.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=1.0)
    ax = figure.add_subplot(projection="3d")
    box = scene3d.scene_box(view)
    scene3d.setup_axes(ax, box, view.unit, zoom=1.0)
    scene3d.draw_tank(ax, view)
    scene3d.draw_obstacles(ax, view, resolution=10)
    scene3d.draw_targets(ax, view)
    scene3d.draw_paths(ax, view, box, initial=False)
    ax.view_init(elev=30, azim=-125)
    ax.set_axis_off()  # the tank outline frames the scene; tick labels would only be noise here
    arm = scene3d.arm_artists(ax, style.ARM_COLOR, "arm", linewidth=3.2, joint_color="k")
    caption = figure.text(0.5, 1.0, "", ha="center", va="top", fontsize=10, family="monospace")
    moving = [*arm, caption]
    for artist in moving:
        artist.set_animated(True)
    figure.canvas.draw()
    background = figure.canvas.copy_from_bbox(figure.bbox)
    bare = canvas_image(figure)
    crop = content_rows(bare, caption_px=24)
    caption.set_y(1.0 - (crop[1] + 4) / bare.height)
    steps = list(frame_steps(view, frames)) + [int(view.num_steps - 1)] * (fps // 2)  # rest on the last pose

    def draw_frame(step: int) -> None:
        figure.canvas.restore_region(background)
        scene3d.set_arm(arm, view.joints[step], box.lower[2])
        caption.set_text(f"{view.name}  t = {view.times[step]:5.1f} s  step {step:3d}/{view.num_steps - 1}"
                         f"  s = {view.base_s[step]:5.1f} {view.unit}")
        for artist in moving:
            if hasattr(artist, "do_3d_projection"):
                artist.do_3d_projection()
            figure.draw_artist(artist)

    # the palette from the bare scene (path colours) next to the last frame (the whole arm)
    draw_frame(steps[-1])
    both = Image.new("RGB", (bare.width * 2, bare.height))
    both.paste(bare, (0, 0))
    both.paste(canvas_image(figure), (bare.width, 0))
    palette = both.quantize(colors=160, method=Image.Quantize.FASTOCTREE)
    writer = BlittedPillowWriter(palette, crop, fps)
    with atomic_target(path) as tmp:
        with writer.saving(figure, tmp, dpi):
            for step in steps:
                draw_frame(step)
                writer.grab_frame()
    return Path(path)
