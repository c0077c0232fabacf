"""Design ranges for a sweep: ``start:stop[:step]`` (inclusive), a single value, or a
comma-separated mix (``12,14:16``)."""
from __future__ import annotations

import math
from typing import Callable, TypeVar

from snakeplan.sizes import MAX_SWEEP_RUNS, check_count

Number = TypeVar("Number", int, float)


def parse_range(text: str, kind: Callable[[str], Number], name: str) -> list[Number]:
    """Sorted distinct values; ``name`` names the option in errors. The default step is 1."""
    values: set = set()
    for part in str(text).split(","):
        pieces = [p.strip() for p in part.split(":")]
        if not 1 <= len(pieces) <= 3 or any(p == "" for p in pieces):
            raise ValueError(f"{name}: {part!r} is not start:stop[:step] or a single value")
        try:
            numbers = [kind(p) for p in pieces]
        except ValueError:
            raise ValueError(f"{name}: {part!r} must hold {'integers' if kind is int else 'numbers'}") from None
        if any(not math.isfinite(n) for n in numbers):
            raise ValueError(f"{name}: {part!r} must be finite")
        if len(numbers) == 1:
            values.add(numbers[0])
            continue
        start, stop = numbers[0], numbers[1]
        step = numbers[2] if len(numbers) == 3 else kind("1")
        if step <= 0:
            raise ValueError(f"{name}: the step in {part!r} must be > 0")
        if stop < start:
            raise ValueError(f"{name}: {part!r} ends before it starts")
        count = check_count(name, math.floor((stop - start) / step + 1e-9) + 1, MAX_SWEEP_RUNS, "values")
        values.update(kind(round(start + k * step, 10)) if kind is float else start + k * step for k in range(count))
    return sorted(values)
