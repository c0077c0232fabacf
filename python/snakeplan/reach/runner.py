"""Runs coverage tasks: on a local process pool by default, on a Dask cluster with a scheduler
address; appends every result to a JSONL checkpoint as it completes and skips, on a rerun, the
tasks already there. Results come back ordered by task index whichever way they ran.

Progress uses rich (as the frontend's CLI does): done / total, reached so far, elapsed and ETA.
"""
from __future__ import annotations

import concurrent.futures as cf
import itertools
import json
import multiprocessing
import os
import signal
import uuid
from collections.abc import Callable, Iterator, Sequence
from contextlib import closing, nullcontext
from pathlib import Path
from typing import Any

from snakeplan.reach.tasks import PlanTask, run_batch, run_task

TaskFunction = Callable[[PlanTask], dict[str, Any]]
IN_FLIGHT_PER_SLOT = 4  # batches queued per worker slot, so no worker waits for the next one
MAX_BATCH = 8


CHECKPOINT_FIELDS = {"key": str, "index": int, "seed": int, "status": str, "feasible": bool}


class CheckpointError(ValueError):
    """A checkpoint that cannot be resumed from; the message names the file, the line and the field."""


def _checked_row(row: dict[str, Any], path: Path, number: int) -> dict[str, Any]:
    for name, kind in CHECKPOINT_FIELDS.items():
        if name not in row:
            raise CheckpointError(f"{path}: line {number}: field '{name}' is missing (delete the file to start afresh)")
        value = row[name]
        if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
            raise CheckpointError(f"{path}: line {number}: field '{name}' must be {kind.__name__}, got {value!r} "
                                  "(delete the file to start afresh)")
    return row


def read_checkpoint(path: Path | None, wanted: set[str]) -> dict[str, dict[str, Any]]:
    """Results already in the checkpoint for the task keys in ``wanted``. A line that is not JSON
    (cut short by an interruption or a full disk) is ignored: that task runs again. A row of this
    run's tasks with a field missing or of the wrong type, or a checkpoint that is not a regular
    UTF-8 file, is a CheckpointError naming the file (and the line and field)."""
    from snakeplan.input_files import InputFileError, read_input_text

    done: dict[str, dict[str, Any]] = {}
    if path is None or not (path.exists() or path.is_symlink()):
        return done
    try:
        text = read_input_text(path)
    except InputFileError as error:
        raise CheckpointError(f"{path}: the checkpoint {error}") from None
    for number, line in enumerate(text.splitlines(), start=1):
        try:
            row = json.loads(line)
        except (json.JSONDecodeError, RecursionError):
            continue
        if isinstance(row, dict) and isinstance(row.get("key"), str) and row["key"] in wanted:
            done[row["key"]] = _checked_row(row, path, number)
    return done


def _open_checkpoint(path: Path):
    """Opens for appending, first ending a line an interruption may have left unfinished."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.exists() and path.stat().st_size > 0:
        with path.open("rb") as existing:
            existing.seek(-1, os.SEEK_END)
            unfinished = existing.read(1) != b"\n"
        if unfinished:
            with path.open("a", encoding="utf-8") as out:
                out.write("\n")
    return path.open("a", encoding="utf-8")


def batch_size(pending: int, slots: int) -> int:
    """Tasks per batch: about 16 batches per worker slot, at most MAX_BATCH tasks each."""
    return max(1, min(MAX_BATCH, pending // max(16 * slots, 1)))


def _batches(tasks: Sequence[PlanTask], slots: int) -> Iterator[list[PlanTask]]:
    """Batches in task order, each sized by batch_size of the tasks still to come (guided
    self-scheduling): they shrink to single tasks near the end, so no worker slot sits idle
    while another finishes a long last batch of the wave."""
    start = 0
    while start < len(tasks):
        size = batch_size(len(tasks) - start, slots)
        yield list(tasks[start:start + size])
        start += size


def _leave_interrupts_to_the_parent() -> None:
    # Ctrl-C reaches the whole process group: the parent stops the pool and keeps the checkpoint
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def available_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def process_pool(workers: int) -> cf.ProcessPoolExecutor:
    """A pool of ``workers`` processes for run_tasks(pool=...), to keep across several calls."""
    # spawn: forking a process that has started OpenMP threads can deadlock the child
    return cf.ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                                  initializer=_leave_interrupts_to_the_parent)


def _run_local(tasks: Sequence[PlanTask], workers: int, function: TaskFunction,
               shared: cf.Executor | None = None) -> Iterator[list[dict[str, Any]]]:
    if workers == 1:
        for task in tasks:
            yield [function(task)]
        return
    pool = shared if shared is not None else process_pool(workers)
    running: set = set()
    try:
        queue = _batches(tasks, workers)
        running = {pool.submit(run_batch, batch, function) for batch in itertools.islice(queue, workers * IN_FLIGHT_PER_SLOT)}
        while running:
            finished, running = cf.wait(running, return_when=cf.FIRST_COMPLETED)
            for future in finished:
                yield future.result()
            running |= {pool.submit(run_batch, batch, function) for batch in itertools.islice(queue, len(finished))}
    finally:
        if shared is None:
            pool.shutdown(wait=True, cancel_futures=True)
        else:
            for future in running:
                future.cancel()


def dask_client():
    """(distributed.Client, distributed.as_completed), or a ValueError saying what to install."""
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise ValueError("scheduler: running on a Dask cluster needs dask.distributed, which is not installed; "
                         "install it with: pip install 'snakeplan[cluster]'") from None
    return Client, as_completed


def _run_dask(tasks: Sequence[PlanTask], address: str, function: TaskFunction) -> Iterator[list[dict[str, Any]]]:
    if not tasks:
        return
    client_class, as_completed = dask_client()
    try:
        client = client_class(address, set_as_default=False)
    except (OSError, TimeoutError, ValueError) as error:
        raise ValueError(f"scheduler: cannot connect to the Dask scheduler at {address!r}: {error}") from None
    with client:
        slots = max(sum(client.nthreads().values()), 1)
        queue = _batches(tasks, slots)
        keys = itertools.count()
        prefix = f"snakeplan-batch-{uuid.uuid4().hex[:12]}"

        def submit(batch: list[PlanTask]):
            return client.submit(run_batch, batch, function, key=f"{prefix}-{next(keys)}", pure=False)

        first = [submit(batch) for batch in itertools.islice(queue, slots * IN_FLIGHT_PER_SLOT)]
        running = as_completed(first, loop=client.loop)
        try:
            for future in running:
                batch = next(queue, None)
                if batch is not None:
                    running.add(submit(batch))
                yield future.result()
                future.release()
        finally:
            client.cancel(list(running.futures))


def _progress_bar(label: str, enabled: bool):
    from rich.console import Console
    from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn,
                               TimeRemainingColumn)

    return Progress(TextColumn(f"[bold]{label}"), BarColumn(), MofNCompleteColumn(),
                    TextColumn("{task.fields[reached]} reached"), TimeElapsedColumn(), TextColumn("ETA"),
                    TimeRemainingColumn(), console=Console(stderr=True), disable=not enabled)


def run_tasks(tasks: Sequence[PlanTask], *, workers: int | None = None, scheduler: str | None = None,
              checkpoint: Path | None = None, progress: bool = False, label: str = "planning",
              function: TaskFunction = run_task, pool: cf.Executor | None = None) -> list[dict[str, Any]]:
    """Every task's result dict, ordered by task index. ``workers`` (default: all cores) sizes the
    local pool; ``scheduler`` (a Dask address such as tcp://host:8786) runs on that cluster
    instead. With a ``checkpoint`` file, results already there are reused and new ones appended.
    ``pool`` (from process_pool, with ``workers`` processes) is used instead of a new one."""
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise ValueError(f"workers must be a positive integer (got {workers!r})")
    if scheduler:
        dask_client()  # a missing dask.distributed is refused before any work
    keys = {task.key for task in tasks}
    done = read_checkpoint(checkpoint, keys)
    pending, queued = [], set()
    for task in tasks:
        if task.key not in done and task.key not in queued:
            pending.append(task)
            queued.add(task.key)
    if scheduler:
        results = _run_dask(pending, scheduler, function)
    else:
        results = _run_local(pending, workers or available_cores(), function, pool)
    reached = sum(1 for row in done.values() if row.get("feasible"))
    with closing(results), _progress_bar(label, progress) as bar, \
            (_open_checkpoint(checkpoint) if checkpoint else nullcontext()) as out:
        bar_task = bar.add_task(label, total=len(keys), completed=len(done), reached=reached)
        for batch in results:
            for row in batch:
                done[row["key"]] = row
                if out is not None:
                    out.write(json.dumps(row, allow_nan=True) + "\n")
                reached += bool(row.get("feasible"))
            if out is not None:
                out.flush()
            bar.update(bar_task, advance=len(batch), reached=reached)
    return [{**done[task.key], "index": task.index} for task in tasks]
