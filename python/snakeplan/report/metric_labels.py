"""Human labels (with units) for the plan's metric and optimiser keys, so no page or table
shows a raw key name such as ``clearance_time_s``."""
from __future__ import annotations

# key -> (label, unit); unit "length" is the scenario's length unit
LABELS: dict[str, tuple[str, str]] = {
    "max_theta_deg": ("largest bending angle (dense re-check)", "°"),
    "max_theta_pose": ("pose of the largest bend (dense numbering)", ""),
    "max_theta_time_s": ("time of the largest bend", "s"),
    "max_theta_joint": ("joint of the largest bend", ""),
    "min_clearance": ("smallest clearance to an envelope", "length"),
    "clearance_pose": ("pose of the smallest clearance (dense numbering)", ""),
    "clearance_time_s": ("time of the smallest clearance", "s"),
    "clearance_link": ("link of the smallest clearance", ""),
    "clearance_obstacle_id": ("obstacle of the smallest clearance", ""),
    "workspace_violation": ("distance outside the tank", "length"),
    "entrance_violation": ("miss of the entrance hole", "length"),
    "feed_excess": ("base rise beyond the feed limit", "length"),
    "max_base_s": ("largest base rise", "length"),
    "violation": ("total constraint violation (θ excess × link length + depths)", "length"),
    "dense_substeps": ("poses per step in the dense re-check", ""),
    "evaluations": ("path evaluations", ""),
    "dense_evaluations": ("dense re-check evaluations", ""),
    "evaluations_to_first_feasible": ("evaluations to the first feasible path", ""),
    "iterations": ("iterations run", ""),
    "restarts": ("swarm restarts", ""),
    "time_to_first_feasible_s": ("time to the first feasible path", "s"),
    "total_time_s": ("total planning time", "s"),
    "stop_reason": ("stopped because", ""),
    "feasible": ("feasible", ""),
    "reason": ("why not feasible", ""),
    "verified": ("independent verification passed", ""),
    "stopped_by_user": ("stopped by the user (Ctrl-C)", ""),
    "seed": ("random seed", ""),
    "threads": ("threads", ""),
    "stop": ("stop rule", ""),
}

_SUFFIX_UNITS = (("_deg", "°"), ("_s", "s"))


def label_of(key: str, length_unit: str) -> tuple[str, str]:
    """(label, unit) for ``key``; an unknown key becomes words, with a unit read from its
    suffix (``_deg``, ``_s``)."""
    if key in LABELS:
        label, unit = LABELS[key]
        return label, length_unit if unit == "length" else unit
    for suffix, unit in _SUFFIX_UNITS:
        if key.endswith(suffix):
            return key[: -len(suffix)].replace("_", " "), unit
    return key.replace("_", " "), ""
