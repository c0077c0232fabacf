"""Atomic writes: a file is written next to its target and moved in with ``os.replace``; a
folder is built in a staging folder and moved in only when complete. A reader never sees half
a file, and an error or interruption leaves the previous output intact."""
from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from pathlib import Path
from typing import Iterator, Union

PathLike = Union[str, Path]


class OutputError(ValueError):
    """An output folder that cannot be written (the message names it)."""


@contextlib.contextmanager
def atomic_target(path: PathLike) -> Iterator[Path]:
    """Yields a temporary path next to ``path`` (same suffix, so writers that pick a format
    from the name still work); on success it replaces ``path``, on error it is removed."""
    path = Path(path)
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


def write_bytes_atomic(path: PathLike, data: bytes) -> Path:
    with atomic_target(path) as tmp:
        with open(tmp, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
    return Path(path)


def write_text_atomic(path: PathLike, text: str) -> Path:
    return write_bytes_atomic(path, text.encode("utf-8"))


@contextlib.contextmanager
def staged_folder(out_dir: Path) -> Iterator[Path]:
    """Yields an empty staging folder next to ``out_dir``; on success its files are moved into
    ``out_dir`` (created with its parents only then), on error nothing is written."""
    if out_dir.exists() and not out_dir.is_dir():
        raise OutputError(f"--out {out_dir}: exists and is not a directory")
    anchor = out_dir.resolve().parent
    while not anchor.exists():  # missing parents are created only when the output is complete
        anchor = anchor.parent
    if not anchor.is_dir():
        raise OutputError(f"--out {out_dir}: {anchor} is not a directory")
    try:
        staging = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", suffix=".partial", dir=anchor))
    except OSError as error:
        raise OutputError(f"--out {out_dir}: cannot write in {anchor}: {error.strerror}") from None
    try:
        yield staging
        out_dir.mkdir(parents=True, exist_ok=True)
        for item in sorted(staging.rglob("*")):
            target = out_dir / item.relative_to(staging)
            if item.is_dir():
                target.mkdir(exist_ok=True)
            else:
                os.replace(item, target)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
