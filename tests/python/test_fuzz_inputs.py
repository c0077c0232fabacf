"""Issue 13 fuzz: >= 10,000 seeded random mutations of valid scenario files and plan.json files
thrown at the scenario reader, the plan reader and the verifier. None may crash (anything but
the documented ScenarioError / PlanFileError / ValueError refusals), hang (a per-case alarm), or
verify a plan whose fields are not finite and in range. Every case runs with warnings turned into
errors: an API caller never sees a RuntimeWarning (overflow, 0/0) from a hostile input.

SNAKEPLAN_FUZZ_CASES scales the count (default 4000 scenarios + 6000 plans, 40-70 s on a shared 2-core machine)."""
from __future__ import annotations

import copy
import dataclasses
import json
import math
import os
import random
import re
import signal
import warnings
from contextlib import contextmanager

import numpy as np
import pytest

from frontend_helpers import hand_plan
from snakeplan.plan_io import PlanFileError, dumps_plan, read_plan
from snakeplan.scenario import ScenarioError, builtin_names, builtin_text, parse_scenario
from snakeplan.verify import verify_plan

SCALE = float(os.environ.get("SNAKEPLAN_FUZZ_CASES", "1"))
SCENARIO_CASES, PLAN_CASES = int(4000 * SCALE), int(6000 * SCALE)
SECONDS_PER_CASE = 10

HOSTILE_TOML = ["nan", "inf", "-inf", "1e308", "-1e308", "-1", "0", "1e-320", "99999999999999999999", "-0.0",
                '"x"', "true", "[]", "{}", "[[1, 2, 3]]", "1e9", "0.5", "3", "[nan, 0, 0]", "[1e308, 0, 0]"]
HOSTILE_JSON = [float("nan"), float("inf"), float("-inf"), 1e308, -1e308, -1, 0, 1e-320, 2 ** 70, -(2 ** 70),
                None, True, False, "x", [], {}, [[1.0, 2.0]], [float("nan")] * 3, 0.5, 1e9, -0.0]


@contextmanager
def one_case(seconds: int, what: str):
    """A fuzz case: at most ``seconds`` (SIGALRM), and any warning raised as an error."""
    def alarm(signum, frame):
        raise TimeoutError(f"{what} took longer than {seconds} s")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(seconds)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a numeric warning is a crash here (issue 13, case 13)
            yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


# --- scenario files ------------------------------------------------------------------------

NUMBER = re.compile(r"(?<![\w.])-?\d+(\.\d+)?(e-?\d+)?(?![\w.])")


def mutate_toml(text: str, rng: random.Random) -> str:
    lines = text.splitlines(keepends=True)
    kind = rng.randrange(9)
    if kind <= 2:  # a number replaced by a hostile value (the most common fault)
        spans = [m.span() for m in NUMBER.finditer(text)]
        start, end = rng.choice(spans)
        return text[:start] + rng.choice(HOSTILE_TOML) + text[end:]
    if kind == 3:  # truncated anywhere
        return text[:rng.randrange(len(text))]
    if kind == 4:  # a line dropped or doubled
        k = rng.randrange(len(lines))
        return "".join(lines[:k] + ([lines[k]] * rng.choice([0, 2])) + lines[k + 1:])
    if kind == 5:  # a key renamed
        keys = [m.span(1) for m in re.finditer(r"(?m)^(\w+)\s*=", text)]
        start, end = rng.choice(keys)
        return text[:start] + rng.choice(["x", text[start:end] + "_", "threads", "seed"]) + text[end:]
    if kind == 6:  # bytes flipped
        chars = list(text)
        for _ in range(rng.randint(1, 5)):
            chars[rng.randrange(len(chars))] = rng.choice("[]{}=\"',.#\n0-e\x00\ufeff")
        return "".join(chars)
    if kind == 7:  # deep nesting or a BOM
        return rng.choice(["\ufeff" + text, text + "x = " + "[" * 5000 + "]" * 5000 + "\n",
                           text + "x = " + "{a = " * 3000 + "1" + "}" * 3000 + "\n"])
    return text.replace("[tank]", rng.choice(["[tank]\n[tank]", "[tank.min]", "[[tank]]", ""]), 1)


def _scenario_numbers_ok(scenario) -> bool:
    def leaves(value):
        if dataclasses.is_dataclass(value):
            for f in dataclasses.fields(value):
                yield from leaves(getattr(value, f.name))
        elif isinstance(value, (list, tuple)):
            for item in value:
                yield from leaves(item)
        elif isinstance(value, np.ndarray) and value.dtype.kind == "f":
            yield from value.reshape(-1).tolist()
        elif isinstance(value, float):
            yield value

    arm = scenario.manipulator
    return (all(math.isfinite(v) for v in leaves(scenario)) and 1 <= arm.num_links <= 10000 and arm.link_length > 0
            and arm.diameter > 0 and 0 < arm.theta_max_deg <= 180 and scenario.obstacles.safety_margin >= 0)


def _few_spheres(text: str, keep: int = 6) -> str:
    """The built-in text with only its first ``keep`` spheres (the same fields, faster to read)."""
    lines = text.splitlines(keepends=True)
    spheres = [k for k, line in enumerate(lines) if line.lstrip().startswith("{ id =")]
    drop = set(spheres[keep:])
    return "".join(line for k, line in enumerate(lines) if k not in drop)


def test_scenario_reader_survives_random_mutations():
    rng = random.Random(13)
    texts = [_few_spheres(builtin_text(name)) for name in builtin_names()]
    accepted = 0
    for case in range(SCENARIO_CASES):
        text = mutate_toml(rng.choice(texts), rng)
        try:
            with one_case(SECONDS_PER_CASE, f"scenario case {case}"):
                scenario = parse_scenario(text, "fuzz.toml")
        except ScenarioError as error:
            assert "fuzz.toml" in str(error) and "\n" not in str(error).strip().splitlines()[0], (case, error)
            continue
        except Exception as error:  # noqa: BLE001 - a crash: report the case
            pytest.fail(f"scenario case {case}: {type(error).__name__}: {error}\n{text[:2000]}")
        accepted += 1
        assert _scenario_numbers_ok(scenario), (case, text)
    assert 0 < accepted < SCENARIO_CASES  # the mutations reach both outcomes


# --- plan.json files -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def small_plan_text(tmp_path_factory):
    text = builtin_text("paper-5.1").replace("portions_per_segment = 60", "portions_per_segment = 8")
    text = _few_spheres(text.replace("theta_max_deg = 30.0", "theta_max_deg = 40.0"), 5)
    path = tmp_path_factory.mktemp("fuzz") / "small.toml"
    path.write_text(text)
    plan = json.loads(dumps_plan(hand_plan(str(path))))
    assert verify_plan(plan).passed
    return json.dumps(plan)


def _leaf_paths(node, prefix=()):
    if isinstance(node, dict):
        for key, value in node.items():
            yield prefix + (key,)
            yield from _leaf_paths(value, prefix + (key,))
    elif isinstance(node, list):
        for k in sorted({0, len(node) - 1, len(node) // 2} & set(range(len(node)))):
            yield prefix + (k,)
            yield from _leaf_paths(node[k], prefix + (k,))


def mutate_plan(text: str, paths: list, rng: random.Random) -> str:
    kind = rng.randrange(6)
    if kind == 0:
        return text[:rng.randrange(len(text))]
    if kind == 1:
        chars = list(text)
        for _ in range(rng.randint(1, 4)):
            chars[rng.randrange(len(chars))] = rng.choice('[]{}:,"0-.eN\x00')
        return "".join(chars)
    plan = json.loads(text)
    for _ in range(rng.randint(1, 2)):
        path = rng.choice(paths)
        node = plan
        try:
            for key in path[:-1]:
                node = node[key]
            if kind == 2 and isinstance(node, dict):
                del node[path[-1]]
            elif kind == 3 and isinstance(node[path[-1]], (int, float)) and not isinstance(node[path[-1]], bool):
                node[path[-1]] = node[path[-1]] * rng.choice([-1, 0.5, 2, 1e6, 1 + 1e-3])
            else:
                node[path[-1]] = copy.deepcopy(rng.choice(HOSTILE_JSON))  # never one object in two places
        except (KeyError, IndexError, TypeError):
            continue  # an earlier mutation removed the way there
    if kind == 5 and rng.random() < 0.1:
        return json.dumps(plan)[:-1] + ', "x": ' + "[" * 100000 + "]" * 100000 + "}"
    return json.dumps(plan)


def _read_fields_ok(plan) -> bool:
    def finite(value):
        if isinstance(value, dict):
            return all(finite(v) for v in value.values())
        if isinstance(value, list):
            return all(finite(v) for v in value)
        return not isinstance(value, float) or math.isfinite(value)

    arm = plan["manipulator"]
    return (all(finite(plan[k]) for k in ("manipulator", "tank", "path", "motion", "obstacles", "targets", "segments",
                                          "safety_margin"))
            and arm["link_length"] > 0 and arm["diameter"] > 0 and 0 < arm["theta_max_deg"] <= 180
            and plan["safety_margin"] >= 0 and arm["feed_limit"] >= 0)


def test_plan_reader_and_verifier_survive_random_mutations(small_plan_text, tmp_path):
    rng = random.Random(1313)
    paths = list(_leaf_paths(json.loads(small_plan_text)))
    passed = refused = 0
    file = tmp_path / "plan.json"
    for case in range(PLAN_CASES):
        text = mutate_plan(small_plan_text, paths, rng)
        file.write_text(text)
        try:
            with one_case(SECONDS_PER_CASE, f"plan case {case}"):
                report = verify_plan(read_plan(file))
        except (PlanFileError, ValueError) as error:
            assert "Traceback" not in str(error)
            refused += 1
            continue
        except Exception as error:  # noqa: BLE001 - a crash: report the case
            pytest.fail(f"plan case {case}: {type(error).__name__}: {error}\n{text[:3000]}")
        if report.passed:
            passed += 1
            assert _read_fields_ok(json.loads(text)), (case, text[:3000])
    assert passed > 0 and refused > 0
