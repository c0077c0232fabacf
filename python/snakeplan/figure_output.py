"""Figures without pyplot: an Agg canvas per figure, PNG bytes without metadata."""
from __future__ import annotations

import io

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from snakeplan.figure_style import DPI


def new_figure(width: float, height: float, **kwargs) -> Figure:
    """A figure bound to its own Agg canvas; nothing is registered with pyplot, so nothing
    stays open once the figure goes out of scope."""
    figure = Figure(figsize=(width, height), dpi=DPI, **kwargs)
    FigureCanvasAgg(figure)
    return figure


def png_bytes(figure: Figure, **savefig_options) -> bytes:
    buffer = io.BytesIO()
    # no Software/URL text chunk: the HTML page must not contain external references
    figure.savefig(buffer, format="png", dpi=DPI, metadata={"Software": None}, **savefig_options)
    return buffer.getvalue()
