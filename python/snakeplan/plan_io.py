"""plan.json: everything needed to re-check and replay a plan without the scenario file.

Writes are atomic (``atomic_files``): a reader never sees half a file and an interrupted run
leaves the previous file intact.
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Union

import numpy as np

from snakeplan.atomic_files import write_text_atomic
from snakeplan.plan_view import view_plan

FORMAT = "snakeplan.plan"
VERSION = 1

PathLike = Union[str, Path]


class PlanFileError(ValueError):
    """A plan.json that cannot be read; the message names the file, the field and the problem."""


def _plain(value: Any) -> Any:
    """JSON-ready copy: numpy arrays to lists, non-finite floats to None."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, (float, np.floating)):
        value = float(value)
        return value if math.isfinite(value) else None
    return value


def dumps_plan(plan: dict[str, Any]) -> str:
    return json.dumps(_plain(plan), allow_nan=False, separators=(",", ":")) + "\n"


def write_plan(plan: dict[str, Any], path: PathLike) -> Path:
    return write_text_atomic(path, dumps_plan(plan))


def read_plan(path: PathLike) -> dict[str, Any]:
    """Reads and checks the structure of a plan.json (values are checked by ``verify``)."""
    name = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise PlanFileError(f"{name}: no such file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise PlanFileError(f"{name}: cannot be read: {error}") from None
    try:
        plan = json.loads(text)
    except json.JSONDecodeError as error:
        raise PlanFileError(f"{name}: not valid JSON (truncated?): {error}") from None
    check_plan(plan, name)
    return plan


def check_plan(plan: Any, name: str = "plan.json") -> None:
    """Raises PlanFileError unless ``plan`` has the plan.json format, version, structure and
    consistent shapes (``plan_view.view_plan`` checks the fields)."""
    if not isinstance(plan, dict):
        raise PlanFileError(f"{name}: not a plan (expected a JSON object)")
    for field, expected, problem in (("format", FORMAT, f"expected '{FORMAT}'"),
                                     ("version", VERSION, f"this snakeplan reads version {VERSION}")):
        if plan.get(field) != expected:
            raise PlanFileError(f"{name}: {field}: {problem}, got {plan.get(field)!r}")
    try:
        view_plan(plan)
    except ValueError as error:
        raise PlanFileError(f"{name}: {error}") from None
