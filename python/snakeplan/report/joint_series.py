"""One line per joint over time, coloured base (dark) to tip (light), with a colour bar for
the joint index instead of a legend of n entries. Lines carry gid 'joint-<i>' so a test can
read back exactly what is drawn."""
from __future__ import annotations

import numpy as np
from matplotlib import colormaps
from matplotlib.cm import ScalarMappable
from matplotlib.colors import BoundaryNorm

from snakeplan import figure_style as style


def plot_joint_series(ax, times: np.ndarray, values: np.ndarray, prefix: str = "joint") -> None:
    """``values`` is (T, n); column i is joint i (0 = the module at the rail)."""
    count = values.shape[1]
    colors = colormaps[style.JOINT_CMAP](np.linspace(0.0, 0.92, count))
    for i in range(count):
        (line,) = ax.plot(times, values[:, i], color=colors[i], lw=1.3)
        line.set_gid(f"{prefix}-{i}")


def add_joint_colorbar(figure, axes, count: int) -> None:
    cmap = colormaps[style.JOINT_CMAP].resampled(256)
    norm = BoundaryNorm(np.arange(count + 1) - 0.5, 256)
    mappable = ScalarMappable(norm=norm, cmap=cmap.with_extremes())
    colorbar = figure.colorbar(mappable, ax=axes, pad=0.015, fraction=0.03, aspect=30)
    colorbar.set_label("joint index (0 = at the rail)")
    step = max(1, int(np.ceil(count / 12)))
    colorbar.set_ticks(np.arange(0, count, step))


def break_wraps(values: np.ndarray, jump_deg: float = 180.0) -> np.ndarray:
    """The same angles with NaN where a series wraps around ±180°, so no vertical line is
    drawn across the plot; the values themselves are unchanged."""
    out = np.array(values, dtype=float)
    jumps = np.abs(np.diff(out, axis=0)) > jump_deg
    out[1:][jumps] = np.nan
    return out
