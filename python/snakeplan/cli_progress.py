"""Progress bars of the ``snakeplan`` command: planning (elapsed to a tenth of a second, so a
short run does not read 0:00:00, and the time remaining estimated from the iterations done)
and report building (one step per figure, the animation, the interactive view, the page)."""
from __future__ import annotations

from contextlib import contextmanager
from typing import Callable, Iterator, Optional

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, ProgressColumn, Task, TextColumn
from rich.text import Text


def seconds_text(seconds: Optional[float]) -> str:
    if seconds is None:
        return "?"
    if seconds < 60:
        return f"{seconds:.1f} s"
    minutes, rest = divmod(int(round(seconds)), 60)
    hours, minutes = divmod(minutes, 60)
    return f"{hours}:{minutes:02d}:{rest:02d}" if hours else f"{minutes}:{rest:02d}"


class ElapsedColumn(ProgressColumn):
    """Elapsed time as '1.4 s' (rich's own column shows whole seconds)."""

    def render(self, task: Task) -> Text:
        return Text(seconds_text(task.finished_time if task.finished else task.elapsed), style="progress.elapsed")


class RemainingColumn(ProgressColumn):
    """'ETA ≤ 12 s' from the rate so far (an upper bound: a stop rule may end the run early);
    nothing until a rate is known or once finished. ``upper_bound=False`` for a fixed amount
    of work: 'ETA ~ 12 s'."""

    def __init__(self, upper_bound: bool = True) -> None:
        super().__init__()
        self.mark = "≤" if upper_bound else "~"

    def render(self, task: Task) -> Text:
        if task.finished or task.total is None or not task.completed or not task.elapsed:
            return Text("")
        remaining = (task.total - task.completed) * task.elapsed / task.completed
        return Text(f"ETA {self.mark} {seconds_text(remaining)}", style="progress.remaining")


def planning_progress(console: Console) -> Progress:
    return Progress(TextColumn("[bold]planning[/]"), BarColumn(bar_width=20), MofNCompleteColumn(), ElapsedColumn(),
                    RemainingColumn(), TextColumn("{task.fields[status]}"), console=console, transient=False)


@contextmanager
def report_progress(console: Console, quiet: bool) -> Iterator[Optional[Callable[[str, int, int], None]]]:
    """A callback for ``build_report`` that advances a 'report' bar (None when quiet)."""
    if quiet:
        yield None
        return
    columns = (TextColumn("[bold]report  [/]"), BarColumn(bar_width=20), MofNCompleteColumn(), ElapsedColumn(),
               RemainingColumn(upper_bound=False), TextColumn("{task.fields[part]}"))
    with Progress(*columns, console=console, transient=False) as bar:
        task = bar.add_task("report", total=None, part="")

        def advance(part: str, done: int, total: int) -> None:
            bar.update(task, total=total, completed=done, part=part)

        yield advance
