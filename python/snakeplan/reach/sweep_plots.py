"""The sweep map: one panel per module count, link length across, theta_max up, each design
coloured and labelled by the share of targets it reaches; the smallest full-reach design framed."""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import matplotlib
import numpy as np
from matplotlib.colors import Normalize
from matplotlib.patches import Rectangle

from snakeplan.figure_output import new_figure, png_bytes


def sweep_map_png(document: Mapping[str, Any]) -> bytes:
    """The sweep map of a sweep.json document, as PNG bytes."""
    designs = document["designs"]
    links = sorted({d["num_links"] for d in designs})
    lengths = sorted({d["link_length"] for d in designs})
    thetas = sorted({d["theta_max_deg"] for d in designs})
    columns = min(len(links), 3)
    rows = -(-len(links) // columns)
    figure = new_figure(4.2 * columns + 1.2, 3.6 * rows + 0.8)
    norm, cmap = Normalize(0.0, 1.0), matplotlib.colormaps["viridis"]
    smallest = document.get("smallest_design")
    for panel, n in enumerate(links):
        axes = figure.add_subplot(rows, columns, panel + 1)
        share = np.full((len(thetas), len(lengths)), np.nan)
        for d in designs:
            if d["num_links"] == n:
                share[thetas.index(d["theta_max_deg"]), lengths.index(d["link_length"])] = d["share"]
        axes.imshow(share, origin="lower", cmap=cmap, norm=norm, aspect="auto",
                    extent=(-0.5, len(lengths) - 0.5, -0.5, len(thetas) - 0.5))
        for (j, i), value in np.ndenumerate(share):
            if np.isfinite(value):
                axes.text(i, j, f"{100 * value:.0f}", ha="center", va="center", fontsize=7,
                          color="white" if value < 0.6 else "black")
        if smallest and smallest["num_links"] == n:
            column, row = lengths.index(smallest["link_length"]), thetas.index(smallest["theta_max_deg"])
            axes.add_patch(Rectangle((column - 0.5, row - 0.5), 1, 1, fill=False, edgecolor="red", linewidth=2.5))
        axes.set_xticks(range(len(lengths)), [f"{v:g}" for v in lengths])
        axes.set_yticks(range(len(thetas)), [f"{v:g}" for v in thetas])
        axes.set_title(f"{n} modules", fontsize=10)
        axes.set_xlabel(f"link length ({document.get('units', '')})")
        if panel % columns == 0:
            axes.set_ylabel("theta_max (deg)")
    colourbar = figure.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), ax=figure.axes, shrink=0.85)
    colourbar.set_label("share of targets reached (labels in %)")
    choice = ("smallest design reaching every target (red frame): "
              f"{smallest['num_links']} x {smallest['link_length']:g}, theta_max {smallest['theta_max_deg']:g} deg"
              if smallest else "no design reaches every target")
    count = len(document["targets"])
    figure.suptitle(f"{document['scenario']['name']}: {count} target{'s' if count != 1 else ''} per design; {choice}",
                    fontsize=10)
    return png_bytes(figure)
