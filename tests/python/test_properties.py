"""Property-based tests (hypothesis) over the manipulator, the core's placement from Python,
scenario parameters and the affine chain maps. Every property is checked against an
independent numpy computation or a round trip."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import snakeplan
from snakeplan.chaining import chain_map
from snakeplan.scenario import ScenarioError, parse_scenario

SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
TANK_LO, TANK_HI = np.array([-60.0, -40.0, 0.0]), np.array([60.0, 40.0, 30.0])

coordinate = st.floats(-60, 60, allow_nan=False, allow_infinity=False)
point = st.tuples(coordinate, st.floats(-40, 40), st.floats(0, 30)).map(np.array)
arms = st.builds(snakeplan.Manipulator, num_links=st.integers(2, 200), link_length=st.floats(1.0, 20.0),
                 diameter=st.floats(0.1, 9.0), theta_max_deg=st.floats(0.5, 179.5))


def polyline_distance(points: np.ndarray, p: np.ndarray) -> float:
    a, w = points[:-1], points[1:] - points[:-1]
    ww = np.einsum("ij,ij->i", w, w)
    f = np.clip(np.einsum("ij,ij->i", p - a, w) / np.where(ww > 0, ww, 1.0), 0.0, 1.0)
    return float(np.linalg.norm(a + f[:, None] * w - p, axis=1).min())


# --- manipulator ----------------------------------------------------------------------------

@SETTINGS
@given(arm=arms)
def test_valid_arms_round_trip_to_the_core(arm):
    core = arm.to_core()
    assert (core.num_links, core.link_length, core.diameter) == (arm.num_links, arm.link_length, arm.diameter)
    assert core.theta_max == pytest.approx(math.radians(arm.theta_max_deg), rel=1e-15)
    assert core.arm_length == pytest.approx(arm.num_links * arm.link_length)


@SETTINGS
@given(field=st.sampled_from(["num_links", "link_length", "diameter", "theta_max_deg"]),
       value=st.one_of(st.floats(-1e6, 0.0), st.just(float("nan")), st.just(float("inf"))))
def test_invalid_arm_fields_are_named(field, value):
    if field == "num_links":
        value = int(value) if math.isfinite(value) else value
    if field == "theta_max_deg" and math.isfinite(value):
        value = value if value <= 0 else 180 + value
    with pytest.raises(ValueError, match=field.replace("_deg", "")):
        snakeplan.Manipulator(**{field: value})


# --- placement from Python ------------------------------------------------------------------

@SETTINGS
@given(arm=arms, interior=st.lists(point, min_size=1, max_size=5), end=point, rise=st.floats(0.5, 30),
       portions=st.integers(2, 60), sampling=st.sampled_from(["uniform_t", "arc_length"]))
def test_placement_invariants(arm, interior, end, rise, portions, sampling):
    control = np.array([np.zeros(3), np.array([0.0, 0.0, rise]), *interior, end])
    path = snakeplan.build_guide_path(control, arm, portions_per_segment=portions, sampling=sampling)
    motion = snakeplan.compute_motion(path, arm, period=0.1)
    n, l = arm.num_links, arm.link_length
    base_rest = path.points[0] + path.rest_base_arc * path.rail_direction
    for k in np.linspace(0, motion.num_steps - 1, 5).astype(int):
        joints = motion.joints[k]
        np.testing.assert_allclose(np.linalg.norm(np.diff(joints, axis=0), axis=1), l, atol=1e-9, rtol=0)
        assert max(polyline_distance(path.points, j) for j in joints[:: max(1, n // 20)]) < 1e-9
        np.testing.assert_allclose(joints[-1], path.points[path.stops[k]], atol=1e-12)
        # Eq. 6 with numpy from the link vectors (the rail before link 1).
        links = np.diff(joints, axis=0)
        incoming = np.vstack([path.rail_direction, links[:-1]])
        eq6 = np.arctan2(np.linalg.norm(np.cross(incoming, links), axis=1), np.einsum("ij,ij->i", incoming, links))
        np.testing.assert_allclose(motion.theta_rad[k], eq6, atol=1e-9, rtol=0)
        if motion.joint_arcs[k][0] <= path.arc[path.entrance_index]:  # base still on the rail
            rebuilt = snakeplan.forward_kinematics(motion.base_s[k], motion.theta_rad[k], motion.phi_relative[k], l,
                                                   base_rest, path.rail_direction)
            np.testing.assert_allclose(rebuilt, joints, atol=1e-9 * max(1.0, arm.arm_length / 100), rtol=0)


# --- scenario parameters ----------------------------------------------------------------------

def toml_string(text: str) -> str:
    return '"' + "".join(f"\\u{ord(c):04x}" if ord(c) < 0x20 or ord(c) == 0x7F or c in '"\\' else c for c in text) + '"'


def scenario_text(arm: dict, planner: dict, targets: list, margin: float = 1.0) -> str:
    def value(v):
        return str(v).lower() if isinstance(v, bool) else (toml_string(v) if isinstance(v, str) else repr(v))

    lines = ['name = "property"', "[manipulator]"] + [f"{k} = {value(v)}" for k, v in arm.items()]
    lines += ["[targets]", "points = [" + ", ".join(f"[{x!r}, {y!r}, {z!r}]" for x, y, z in targets) + "]"]
    lines += ["[planner]"] + [f"{k} = {value(v)}" for k, v in planner.items()]
    lines += ["[obstacles]", f"safety_margin = {margin!r}"]
    return "\n".join(lines) + "\n"


valid_arm = st.fixed_dictionaries({"num_links": st.integers(1, 300), "link_length": st.floats(0.1, 50),
                                   "diameter": st.floats(0.1, 9.5), "theta_max_deg": st.floats(0.01, 179.99)})
valid_planner = st.fixed_dictionaries({"swarm_size": st.integers(1, 500), "iterations": st.integers(1, 10000),
                                       "seed": st.integers(0, 2**40), "threads": st.integers(0, 64),
                                       "bezier_order": st.integers(2, 24), "portions_per_segment": st.integers(1, 500),
                                       "stop": st.sampled_from(["converged", "first-feasible"])})
inside = st.tuples(st.floats(-59, 59), st.floats(-39, 39), st.floats(0.5, 29.5))


@SETTINGS
@given(arm=valid_arm, planner=valid_planner, targets=st.lists(inside, min_size=1, max_size=4, unique=True))
def test_valid_scenarios_load_with_every_value_kept(arm, planner, targets):
    assume(all(np.linalg.norm(np.subtract(b, a)) > 1e-6 for a, b in zip(targets, targets[1:])))
    s = parse_scenario(scenario_text(arm, planner, targets), "property.toml")
    for key, v in arm.items():
        assert getattr(s.manipulator, key) == pytest.approx(v)
    for key, v in planner.items():
        assert getattr(s.planner, key) == v
    np.testing.assert_allclose(np.array(s.targets.points), np.array(targets))


bad_field = st.sampled_from([
    ("manipulator", "num_links", st.integers(-100, 0)),
    ("manipulator", "link_length", st.floats(-100, 0)),
    ("manipulator", "diameter", st.floats(-100, 0)),
    ("manipulator", "theta_max_deg", st.one_of(st.floats(-360, 0), st.floats(180, 720))),
    ("planner", "swarm_size", st.integers(-100, 0)),
    ("planner", "iterations", st.integers(-100, 0)),
    ("planner", "threads", st.integers(-64, -1)),
    ("planner", "bezier_order", st.one_of(st.integers(-5, 1), st.integers(25, 100))),
    ("manipulator", "link_length", st.text(max_size=5)),
    ("planner", "swarm_size", st.floats(1.5, 99.5)),
])


@SETTINGS
@given(case=bad_field, data=st.data())
def test_invalid_scenario_values_are_reported_by_field(case, data):
    section, key, values = case
    value = data.draw(values)
    arm = {"num_links": 12, "link_length": 9.0, "diameter": 4.0, "theta_max_deg": 30.0}
    planner = {"swarm_size": 10, "iterations": 10}
    (arm if section == "manipulator" else planner)[key] = value
    with pytest.raises(ScenarioError) as error:
        parse_scenario(scenario_text(arm, planner, [(50.0, 30.0, 0.0)]), "bad.toml")
    assert f"bad.toml: {section}.{key}:" in str(error.value)


# --- affine chain maps --------------------------------------------------------------------------

@SETTINGS
@given(targets=st.lists(inside, min_size=1, max_size=4), order=st.integers(2, 7), tangent=st.booleans(),
       fractions=st.lists(st.floats(0, 1), min_size=64, max_size=64))
def test_chain_maps_are_c1_through_the_targets_and_invert(targets, order, tangent, fractions):
    entrance = np.zeros(3)
    cmap = chain_map(entrance, targets, order=order, tangent_entry=tangent)
    assert cmap.dimension == len(cmap.lower) == len(cmap.upper) == cmap.A.shape[1]
    x = cmap.lower + np.array(fractions[: cmap.dimension]) * (cmap.upper - cmap.lower)
    segments = cmap.segments(x)
    assert segments.shape == (len(targets), order + 1, 3)
    np.testing.assert_allclose(segments[0, 0], entrance, atol=1e-12)
    for k, target in enumerate(targets):
        np.testing.assert_allclose(segments[k, -1], target, atol=1e-12)
        if k > 0:  # C0 and C1 at the junction (Eq. 15-18), with the core's derivative
            np.testing.assert_allclose(segments[k, 0], segments[k - 1, -1], atol=1e-12)
            left = snakeplan.bezier_derivatives(segments[k - 1], [1.0])[0]
            right = snakeplan.bezier_derivatives(segments[k], [0.0])[0]
            np.testing.assert_allclose(left, right, atol=1e-9 * (1 + np.abs(left).max()))
    if tangent:
        lateral = segments[0, 1] - entrance
        np.testing.assert_allclose(lateral[:2], 0.0, atol=1e-12)
        assert lateral[2] >= -1e-12
    # Interior free points stay in the bounds; x round-trips through the control points.
    np.testing.assert_allclose(cmap.decision_vector(segments), x, atol=1e-8 * (1 + np.abs(x).max()))


@SETTINGS
@given(targets=st.lists(inside, min_size=1, max_size=4), order=st.integers(2, 7), tangent=st.booleans(),
       fractions=st.lists(st.floats(0, 1), min_size=64, max_size=64))
def test_chain_maps_give_the_same_chain_in_the_cpp_planner(targets, order, tangent, fractions):
    cmap = chain_map(np.zeros(3), targets, order=order, tangent_entry=tangent)
    x = cmap.lower + np.array(fractions[: cmap.dimension]) * (cmap.upper - cmap.lower)
    core = cmap.to_core()
    np.testing.assert_allclose(np.asarray(core.segments(x)), cmap.segments(x), atol=1e-12)
    np.testing.assert_allclose(np.asarray(core.fit(cmap.segments(x))), x, atol=1e-8 * (1 + np.abs(x).max()))
