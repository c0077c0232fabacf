"""plan.json: everything needed to re-check and replay a plan without the scenario file.

Writes are atomic (``atomic_files``): a reader never sees half a file and an interrupted run
leaves the previous file intact.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Union

from snakeplan.atomic_files import write_text_atomic
from snakeplan.input_files import InputFileError, load_json, read_input_text
from snakeplan.plain_values import json_ready
from snakeplan.plan_view import view_plan

FORMAT = "snakeplan.plan"
VERSION = 1

PathLike = Union[str, Path]


class PlanFileError(ValueError):
    """A plan.json that cannot be read; the message names the file, the field and the problem."""


def dumps_plan(plan: dict[str, Any]) -> str:
    return json.dumps(json_ready(plan), allow_nan=False, separators=(",", ":")) + "\n"


def write_plan(plan: dict[str, Any], path: PathLike) -> Path:
    return write_text_atomic(path, dumps_plan(plan))


def read_plan(path: PathLike) -> dict[str, Any]:
    """Reads and checks the structure of a plan.json (values are checked by ``verify``)."""
    name = str(path)
    try:
        plan = load_json(read_input_text(path))
    except InputFileError as error:
        raise PlanFileError(f"{name}: {error}") from None
    except json.JSONDecodeError as error:
        raise PlanFileError(f"{name}: not valid JSON (truncated?): {error}") from None
    try:
        check_plan(plan, name)
    except (TypeError, KeyError, IndexError, AttributeError, OverflowError) as error:  # a wrong type met
        raise PlanFileError(f"{name}: not a plan: a section or array has the wrong type ({type(error).__name__}: {error})") from None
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
