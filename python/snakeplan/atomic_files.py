"""Atomic writes: a file is written next to its target and moved in with ``os.replace``; a
folder is built in a staging folder and moved in only when complete. A reader never sees half
a file, and an error or interruption leaves the previous output intact.

Output folders (issue 13) are built whole, then swapped in: no partial, stale or foreign files.
The staging folder is made inside --out itself (so on --out's own file system: a mount point or a
writable --out under a read-only parent works, and every move is a rename). When the run is
complete, what --out held before is moved aside and removed, and the staged files are renamed in;
on any error or signal the staging folder, and every folder the run created, is removed. A folder
that holds files that are not snakeplan output is refused rather than emptied. A file target that
is a device node, a FIFO, a socket or a symbolic link is refused, never replaced."""
from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from pathlib import Path
from typing import Iterator, Mapping, Sequence, Union

PathLike = Union[str, Path]


class OutputError(ValueError):
    """An output folder that cannot be written (the message names it)."""


@contextlib.contextmanager
def atomic_target(path: PathLike) -> Iterator[Path]:
    """Yields a temporary path next to ``path`` (same suffix, so writers that pick a format
    from the name still work); on success it replaces ``path``, on error it is removed."""
    path = Path(path)
    check_replaceable_file(path)
    fd, tmp_name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}")
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        os.chmod(tmp, 0o644)  # mkstemp makes it owner-only; outputs are meant to be shared
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def _write_synced(path: Path, data: bytes) -> None:
    with open(path, "wb") as handle:
        handle.write(data)
        handle.flush()
        os.fsync(handle.fileno())


def write_bytes_atomic(path: PathLike, data: bytes) -> Path:
    with atomic_target(path) as tmp:
        _write_synced(tmp, data)
    return Path(path)


def write_text_atomic(path: PathLike, text: str) -> Path:
    return write_bytes_atomic(path, text.encode("utf-8"))


def write_files_atomic(contents: Mapping[Path, bytes]) -> list[Path]:
    """All of ``contents`` (path -> bytes) or none: every file is written in full next to its
    target first (a full disk fails here, before any target changes), then all are moved in."""
    with contextlib.ExitStack() as stack:
        staged = [(stack.enter_context(atomic_target(path)), data) for path, data in contents.items()]
        for tmp, data in staged:
            _write_synced(tmp, data)
    return list(contents)


OUTPUT_MARKERS = ("plan.json", "report.html", "coverage.json", "trajectory.csv", "coverage_tasks.jsonl", "sweep.json",
                  "sweep_tasks.jsonl")
PREFIX = ".snakeplan."


def check_output_dir(out_dir: Path) -> None:
    """Raises OutputError unless --out can be (re)placed by a run."""
    out_dir = Path(out_dir)
    folder = out_dir
    while not folder.exists() and not folder.is_symlink():
        folder = folder.parent
    if folder != out_dir and not folder.is_dir():
        raise OutputError(f"--out {out_dir}: {folder} is not a directory")
    if out_dir.is_symlink():
        raise OutputError(f"--out {out_dir}: is a symbolic link (give the folder it points to)")
    if out_dir.exists() and not out_dir.is_dir():
        raise OutputError(f"--out {out_dir}: exists and is not a directory")
    if out_dir.is_dir():
        names = [p.name for p in out_dir.iterdir() if not p.name.startswith(PREFIX)]
        if names and not any(marker in names for marker in OUTPUT_MARKERS):
            raise OutputError(f"--out {out_dir}: holds files that are not snakeplan output "
                                 f"({', '.join(sorted(names)[:3])}...); choose a new or empty folder")


def _make_parents(out_dir: Path) -> list[Path]:
    """Creates out_dir and its missing parents; returns those it created, outermost first."""
    missing = []
    folder = out_dir
    while not folder.exists():
        missing.append(folder)
        folder = folder.parent
    if not folder.is_dir():
        raise OutputError(f"--out {out_dir}: {folder} is not a directory")
    created = []
    for folder in reversed(missing):
        folder.mkdir()
        created.append(folder)
    return created


@contextlib.contextmanager
def staged_folder(out_dir: Path, keep: Sequence[str] = ()) -> Iterator[Path]:
    """A staging folder whose content replaces --out's when the block completes. Entries of
    --out named in ``keep`` stay (``report`` keeps the plan.json it was given)."""
    out_dir = Path(out_dir)
    check_output_dir(out_dir)
    created = _make_parents(out_dir)
    staging = None
    try:
        staging = Path(tempfile.mkdtemp(prefix=PREFIX, suffix=".partial", dir=out_dir))
        yield staging
        _swap_in(out_dir, staging, keep)
    except BaseException:
        if staging is not None:
            shutil.rmtree(staging, ignore_errors=True)
        for folder in reversed(created):
            shutil.rmtree(folder, ignore_errors=True)
        raise


def _swap_in(out_dir: Path, staging: Path, keep: Sequence[str]) -> None:
    old = Path(tempfile.mkdtemp(prefix=PREFIX, suffix=".old", dir=out_dir))
    moved = []
    try:
        for entry in list(out_dir.iterdir()):
            if entry in (staging, old) or entry.name in keep or entry.name.startswith(PREFIX):
                continue
            os.replace(entry, old / entry.name)
            moved.append(entry.name)
        for entry in list(staging.iterdir()):
            os.replace(entry, out_dir / entry.name)
    except BaseException:
        for name in moved:  # put the previous output back
            if not (out_dir / name).exists():
                os.replace(old / name, out_dir / name)
        raise
    finally:
        shutil.rmtree(old, ignore_errors=True)
        shutil.rmtree(staging, ignore_errors=True)


def check_replaceable_file(path: Path) -> None:
    """Raises OutputError unless ``path`` is absent or a regular file (never replace a
    device node, a FIFO, a socket or a symbolic link with a regular file)."""
    path = Path(path)
    if path.is_symlink():
        raise OutputError(f"--out {path}: is a symbolic link; refusing to replace it")
    if path.exists() and not path.is_file():
        kind = "a directory" if path.is_dir() else "not a regular file (a device, FIFO or socket)"
        raise OutputError(f"--out {path}: is {kind}; refusing to replace it")
