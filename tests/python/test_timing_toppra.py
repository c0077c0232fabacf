"""The engine's time-optimal timing against the ``toppra`` package (PyPI) on the same path
(monotone cubic commands over the tip arc, SciPy's PchipInterpolator on toppra's side) and the
same grid: total time within 1 %, and no rate limit exceeded between grid points (toppra's
collocation only holds them at the grid points; ours holds them everywhere)."""
from __future__ import annotations

import json

import numpy as np
import pytest

from conftest import random_tank_curve
from paper_paths import PAPER_SEGMENTS
from snakeplan import planning, timing
from snakeplan.plan_io import dumps_plan
from _shared.toppra_reference import limit_vectors, toppra_time

SUBSTEPS = timing.TIMING_SUBSTEPS  # the default grid: both solutions converge to the continuous optimum
CONFIGS = [("roll-bend", "positive"), ("roll-bend", "signed"), ("pitch-yaw", "positive")]


def _plan(name: str, segments) -> dict:
    return json.loads(dumps_plan(planning.plan_from_segments(name, segments).to_dict()))


def _rates_hold(timed, limits: timing.MotionLimits) -> float:
    """Largest sampled |rate| / limit over a 2 ms sampling of our timing."""
    rate, _ = limit_vectors(timed, limits)
    sample = timed.sample(np.arange(0.0, timed.total_time, 0.002))
    values = np.column_stack([sample["base_s"], sample["first"], sample["second"]])
    return float((np.abs(np.diff(values, axis=0)) / (np.diff(sample["time"])[:, None] * rate)).max())


def _compare(plan: dict, module: str, bend_sign: str) -> None:
    limits = timing.MotionLimits()
    timed = timing.timed_motion(plan, module=module, bend_sign=bend_sign, substeps=SUBSTEPS)
    reference, _ = toppra_time(timed, limits)
    assert abs(timed.total_time / reference - 1.0) <= 0.01, (timed.total_time, reference)
    assert _rates_hold(timed, limits) <= 1.0 + 1e-9


@pytest.mark.parametrize("module,bend_sign", CONFIGS)
@pytest.mark.parametrize("case", sorted(PAPER_SEGMENTS))
def test_paper_cases_match_toppra(case, module, bend_sign):
    _compare(_plan(case, PAPER_SEGMENTS[case]), module, bend_sign)


def test_random_paths_match_toppra():
    rng = np.random.default_rng(11)
    compared = 0
    while compared < 4:
        plan = _plan("paper-5.1", [random_tank_curve(rng)])
        if max(np.max(plan["motion"]["theta_deg"]), 0) > 60:  # a cusp, not a path an arm follows
            continue
        for module, bend_sign in CONFIGS:
            _compare(plan, module, bend_sign)
        compared += 1
