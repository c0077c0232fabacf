"""Issue 13, case 3: verify costs O(steps x links), so a many-target plan verifies in less time
than it takes to plan, through the command and through the API (benchmarks/bench_verify.py
measures the full-size case). Before the fix, all-pairs joint-to-polyline distances made a
50-target plan of this size take tens of seconds to verify.

The scenario: 50 targets on a loop through the paper's tank, 6 portions per segment (301
steps), a small swarm (8 particles, 5 iterations) and the planner's default attempts: the loop
crosses spheres, so planning includes its retries and relaxation search. (With one attempt and
no relaxation the search costs less than verify's own re-timing of the motion, which is as dear
as the plan's timing: verify then takes about 1.5 x planning.) Its actuator limits are ten times the defaults so the motion lasts ~75 s:
the fine-period check samples the timed motion every 1 ms (capped at 400,000 samples), a cost
set by the motion's duration rather than by the steps, which at the default limits (~300 s)
makes verify slower than planning (see docs/performance.md, bench_verify.py)."""
from __future__ import annotations

import json
import subprocess
import sys
import time

import pytest

from bench_verify import scenario_text  # benchmarks/, on pytest's pythonpath

TARGETS, PORTIONS = 50, 6
FAST_LIMITS = ("\n[limits]\nfeed_speed = 20.0\nfeed_accel = 40.0\nbend_rate_deg = 200.0\nbend_accel_deg = 400.0\n"
               "roll_rate_deg = 450.0\nroll_accel_deg = 900.0\n")


@pytest.fixture(scope="module")
def long_scenario(tmp_path_factory):
    text = scenario_text(TARGETS, swarm_size=8, iterations=5)
    text = text.replace("portions_per_segment = 60", f"portions_per_segment = {PORTIONS}", 1)
    assert f"portions_per_segment = {PORTIONS}" in text
    path = tmp_path_factory.mktemp("long") / "long.toml"
    path.write_text(text + FAST_LIMITS)
    return path


def _timed(args, timeout=300):
    start = time.perf_counter()
    result = subprocess.run([sys.executable, "-m", "snakeplan", *map(str, args)], capture_output=True, text=True,
                            timeout=timeout)
    assert "Traceback" not in result.stderr, result.stderr[-2000:]
    return result, time.perf_counter() - start


def test_cli_a_many_target_plan_verifies_in_less_time_than_it_took_to_plan(long_scenario, tmp_path):
    out = tmp_path / "o"
    planned, plan_s = _timed(["plan", long_scenario, "--out", out, "--seed", "1", "--threads", "1", "-q",
                              "--no-report"])
    assert planned.returncode in (0, 1), planned.stderr[-2000:]
    plan = json.loads((out / "plan.json").read_text())
    assert len(plan["path"]["stops"]) == TARGETS * PORTIONS + 1
    verified, verify_s = _timed(["verify", out / "plan.json"])
    assert verified.returncode == (0 if plan["metrics"]["verified"] else 1), verified.stdout[-2000:]
    # `plan` runs the same verify after its search: a verify costing X more shows in both times,
    # so the margin (about 0.4 measured) is what makes this fail when verify is slow
    assert verify_s < 0.7 * plan_s, (verify_s, plan_s)


def test_api_a_many_target_plan_verifies_in_less_time_than_it_took_to_plan(long_scenario):
    from snakeplan.planning import plan
    from snakeplan.verify import verify_plan

    start = time.perf_counter()
    result = plan(long_scenario, seed=1, threads=1)
    data = result.to_dict()  # the timed motion, as plan.json has it
    plan_s = time.perf_counter() - start
    start = time.perf_counter()
    report = verify_plan(data)
    verify_s = time.perf_counter() - start
    assert report.num_poses == TARGETS * PORTIONS * report.substeps + 1
    assert verify_s < 0.9 * plan_s, (verify_s, plan_s)
