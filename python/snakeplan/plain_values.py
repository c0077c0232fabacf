"""numpy values as the plain Python values they hold: the one converter behind plan.json,
coverage tables and numeric overrides."""
from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np


def plain(value: Any) -> Any:
    """A numpy scalar as the Python scalar it holds (bool, int, float, str); anything else unchanged."""
    return value.item() if isinstance(value, np.generic) else value


def json_ready(value: Any) -> Any:
    """A JSON-ready copy: mappings (keys as strings), sequences and arrays as lists, numpy
    scalars as Python ones, non-finite floats as None."""
    if isinstance(value, Mapping):
        return {str(k): json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(v) for v in value]
    if isinstance(value, np.ndarray):
        return json_ready(value.tolist())
    value = plain(value)
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
