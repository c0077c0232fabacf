"""Reading input files (scenarios, meshes, plan.json, checkpoints) without trusting them.

Only regular files are read (a FIFO would block for ever, ``/dev/zero`` never ends), at most
``MAX_INPUT_BYTES``, and a UTF-8 byte order mark is accepted. Parsers that recurse (TOML, JSON)
are guarded: nesting deep enough to exhaust the stack is a clean refusal, not a RecursionError.
Each problem comes back as a short phrase for the caller's ``FILE: FIELD: PROBLEM`` message.
"""
from __future__ import annotations

import json
import os
import stat
from pathlib import Path
from typing import Any, Callable, Union

MAX_INPUT_BYTES = 256 * 1024 * 1024

PathLike = Union[str, Path]


class InputFileError(ValueError):
    """A file that cannot be read as input; the message is a phrase without the file name."""


def read_input_bytes(path: PathLike, limit: int = MAX_INPUT_BYTES) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes, or InputFileError."""
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise InputFileError("no such file") from None
    except OSError as error:
        raise InputFileError(f"cannot be read: {error.strerror}") from None
    if stat.S_ISDIR(info.st_mode):
        raise InputFileError("is a directory, not a file")
    if not stat.S_ISREG(info.st_mode):
        raise InputFileError("is not a regular file (a FIFO, socket or device cannot be read as input)")
    if info.st_size > limit:
        raise InputFileError(f"is {info.st_size:,} bytes, larger than the {limit:,} bytes an input may have")
    try:
        with open(path, "rb") as handle:
            data = handle.read(limit + 1)
    except OSError as error:
        raise InputFileError(f"cannot be read: {error.strerror}") from None
    if len(data) > limit:
        raise InputFileError(f"is larger than the {limit:,} bytes an input may have")
    return data


def decode_text(data: bytes) -> str:
    """UTF-8 text, with or without a byte order mark."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise InputFileError(f"is not UTF-8 text (byte {error.start})") from None


def read_input_text(path: PathLike, limit: int = MAX_INPUT_BYTES) -> str:
    return decode_text(read_input_bytes(path, limit))


def guarded_parse(parse: Callable[[str], Any], text: str) -> Any:
    """``parse(text)``, with a RecursionError (deeply nested arrays or tables) as InputFileError."""
    try:
        return parse(text)
    except RecursionError:
        raise InputFileError("is nested too deeply to be read") from None


def load_json(text: str) -> Any:
    return guarded_parse(json.loads, text)
