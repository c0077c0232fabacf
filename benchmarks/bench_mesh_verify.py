"""verify against plan on the rib mesh of issue 14: the re-check must cost less than the planning.

The paper's tank (Sec. 5.1, one target at (50, 30, 0)) with its spheres replaced by one rib, a
2 cm plate across x = 24..26 with a 16 x 16 cm opening, written as one binary STL of 4 boxes
whose faces are split into k x k quads (48 k^2 triangles: k = 10 gives 4,800, k = 46 101,568).
Each size is planned (seed 1) and its plan re-checked by `verify_plan` (dense replay, 10 poses
per portion; meshes through snakeplan.mesh_distance).

    python benchmarks/bench_mesh_verify.py [--k 10 46] [--stop converged|first-feasible]
"""
from __future__ import annotations

import argparse
import json
import re
import struct
import tempfile
import time
from pathlib import Path

import numpy as np

from snakeplan.plan_io import dumps_plan
from snakeplan.planning import plan
from snakeplan.scenario import builtin_text
from snakeplan.verify import verify_plan

RIB = [((24, -40, 0), (26, 7, 30)), ((24, 23, 0), (26, 40, 30)), ((24, 7, 0), (26, 23, 12)), ((24, 7, 28), (26, 23, 30))]


def box_triangles(lo, hi, k: int) -> np.ndarray:
    """(12 k^2, 3, 3) outward-wound triangles of the box [lo, hi], each face split into k x k quads."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    out = []
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for side in (0, 1):
            grid = np.zeros((k + 1, k + 1, 3))
            grid[..., axis] = hi[axis] if side else lo[axis]
            grid[..., u] = (lo[u] + (hi[u] - lo[u]) * np.arange(k + 1) / k)[:, None]
            grid[..., v] = (lo[v] + (hi[v] - lo[v]) * np.arange(k + 1) / k)[None, :]
            p00, p10, p11, p01 = grid[:-1, :-1], grid[1:, :-1], grid[1:, 1:], grid[:-1, 1:]
            if side:
                out += [np.stack([p00, p10, p11], -2), np.stack([p00, p11, p01], -2)]
            else:
                out += [np.stack([p00, p11, p10], -2), np.stack([p00, p01, p11], -2)]
    return np.concatenate([t.reshape(-1, 3, 3) for t in out])


def write_stl(path: Path, triangles: np.ndarray) -> None:
    with path.open("wb") as f:
        f.write(b"rib".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        record = np.zeros(len(triangles), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
        record["v"] = triangles
        f.write(record.tobytes())


def scenario_text(stl: Path, stop: str) -> str:
    text = builtin_text("paper-5.1")
    text = re.sub(r"(?ms)^spheres = \[.*?^\]\n", f'meshes = [{{ id = 100, file = "{stl.name}" }}]\n', text)
    return re.sub(r'(?m)^stop = "converged"', f'stop = "{stop}"', text)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--k", type=int, nargs="+", default=[10, 46])
    parser.add_argument("--stop", default="converged", choices=["converged", "first-feasible"])
    args = parser.parse_args()
    print(f"{'triangles':>10} {'plan s':>9} {'verify s':>9} {'verify/plan':>12}  feasible  verify  min clearance (plan / verify)")
    for k in args.k:
        with tempfile.TemporaryDirectory() as folder:
            stl = Path(folder) / "rib.stl"
            triangles = np.concatenate([box_triangles(lo, hi, k) for lo, hi in RIB])
            write_stl(stl, triangles)
            path = Path(folder) / "rib.toml"
            path.write_text(scenario_text(stl, args.stop))
            start = time.perf_counter()
            result = plan(path, seed=1)
            plan_s = time.perf_counter() - start
            data = json.loads(dumps_plan(result.to_dict()))
        start = time.perf_counter()
        report = verify_plan(data)
        verify_s = time.perf_counter() - start
        metrics = data["metrics"]
        print(f"{len(triangles):>10} {plan_s:9.2f} {verify_s:9.2f} {verify_s / plan_s:12.3f}  {str(metrics['feasible']):>8}  "
              f"{'passed' if report.passed else 'FAILED ' + ','.join(c.name for c in report.failed):>6}  "
              f"{metrics.get('min_clearance', float('nan')):.4f} / {report.min_clearance:.4f}")


if __name__ == "__main__":
    main()
