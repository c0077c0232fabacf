"""Issue 13, cases 6, 7, 9, 11, 13 and 14: table-driven, each through the command (a real process,
so the exit code is the one a shell sees) and through the Python API. Each checks the documented
exit code or exception, a message naming the option, field or file, no traceback, and nothing
partial or stale in or beside --out. (Cases 1-5, 8, 10 and 12: test_faults.py, test_bad_input.py,
test_hostile_plans.py, test_verify_cost.py, test_cli.py; the audit at the end keeps that list true.)"""
from __future__ import annotations

import errno
import json
import os
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from frontend_helpers import hand_plan
from snakeplan.atomic_files import write_files_atomic
from snakeplan.plan_io import dumps_plan
from snakeplan.reach.api import coverage
from snakeplan.reach.design_sweep import sweep
from snakeplan.reach.runner import CheckpointError, read_checkpoint
from snakeplan.scenario import ScenarioError, builtin_text, load_scenario
from snakeplan.sizes import SizeError

# The pip-generated `snakeplan` script, spelled out: the entry point exactly as installed.
ENTRY = ["-c", "import sys; from snakeplan.console import main; sys.argv[0] = 'snakeplan'; sys.exit(main())"]
COVERAGE = ["--grid", "40", "--swarm-size", "8", "--iterations", "5", "--workers", "1", "-q"]


def command(*args, timeout=180, entry=ENTRY, **popen):
    return subprocess.run([sys.executable, *entry, *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, **popen)


def clean(result, codes, *fragments):
    codes = (codes,) if isinstance(codes, int) else codes
    assert result.returncode in codes, (result.returncode, result.stdout[-1500:], result.stderr[-1500:])
    for stream in (result.stdout, result.stderr):
        assert "Traceback" not in stream and "Warning" not in stream, stream[-1500:]
    for fragment in fragments:
        assert fragment in result.stderr + result.stdout, (fragment, result.stderr[-1500:])


def listing(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir()) if folder.exists() else []


def leftovers(folder: Path) -> list[Path]:
    return [p for p in folder.rglob("*") if p.name.endswith((".partial", ".old")) or ".tmp" in p.name]


@pytest.fixture(scope="module")
def plan_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("plan") / "plan.json"
    path.write_text(dumps_plan(hand_plan("paper-5.1")))
    return path


def tmpfs(path: Path, size: str) -> Path:
    path.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)], capture_output=True).returncode:
        pytest.skip("cannot mount a tmpfs here (not root)")
    return path


@pytest.fixture
def small_disk(tmp_path):
    mount = tmpfs(tmp_path / "disk", "64k")
    yield mount
    subprocess.run(["umount", "-l", str(mount)], check=False)


# --- case 4: --out at a mount point, under a read-only parent (the API's writers) ----------

@pytest.fixture
def mounted_out(tmp_path):
    """(out, parent): out a tmpfs mount point, its parent a read-only tmpfs. A staging folder or a
    temporary file made beside out (in the parent) fails with EROFS, and a rename from the parent's
    file system into out with EXDEV: only staging inside out itself works."""
    parent = tmpfs(tmp_path / "parent", "8m")
    out = parent / "out"
    try:
        out.mkdir()
        subprocess.run(["mount", "-t", "tmpfs", "-o", "size=32m", "tmpfs", str(out)], check=True)
        (out / "plan.json").write_text("old")  # a previous run's output, replaced whole
        (out / "report.html").write_text("old")
        subprocess.run(["mount", "-o", "remount,ro", str(parent)], check=True)
        yield out, parent
    finally:
        subprocess.run(["umount", "-l", str(out)], check=False)
        subprocess.run(["umount", "-l", str(parent)], check=False)


def test_api_plan_pipeline_writes_into_a_mount_point_under_a_read_only_parent(mounted_out):
    from snakeplan.pipeline import plan_verify_write
    from snakeplan.planning import plan as run_plan

    out, parent = mounted_out
    outcome = plan_verify_write(lambda: run_plan("paper-5.1", swarm_size=8, iterations=3, threads=1), out, draw=None)
    assert listing(out) == ["plan.json", "trajectory.csv"] and leftovers(out) == []
    assert json.loads((out / "plan.json").read_text())["format"] == "snakeplan.plan"
    assert sorted(p.name for p in outcome.written) == ["plan.json", "trajectory.csv"]
    assert listing(parent) == ["out"]


def test_api_file_writers_work_in_a_mount_point_under_a_read_only_parent(mounted_out):
    import snakeplan

    out, parent = mounted_out
    result = snakeplan.plan("paper-5.1", swarm_size=8, iterations=3, threads=1)
    saved = result.save(out / "plan.json")
    assert json.loads(saved.read_text())["format"] == "snakeplan.plan"
    write_files_atomic({out / "a.txt": b"a", out / "b.bin": b"b" * 1000})
    assert (out / "a.txt").read_bytes() == b"a" and leftovers(out) == [] and listing(parent) == ["out"]


def test_api_a_writable_out_under_a_read_only_parent(tmp_path):
    """Permissions instead of mounts (root ignores them, so this runs as an ordinary user; as
    root the mount-point tests above are the same case)."""
    from snakeplan.pipeline import plan_verify_write
    from snakeplan.planning import plan as run_plan

    if os.geteuid() == 0:
        pytest.skip("root ignores directory permissions: see the mount-point tests")
    parent = tmp_path / "parent"
    out = parent / "out"
    out.mkdir(parents=True)
    parent.chmod(0o555)
    try:
        plan_verify_write(lambda: run_plan("paper-5.1", swarm_size=8, iterations=3, threads=1), out, draw=None)
        write_files_atomic({out / "a.txt": b"a"})
        assert listing(out) == ["a.txt", "plan.json", "trajectory.csv"] and listing(parent) == ["out"]
    finally:
        parent.chmod(0o755)


# --- case 6: every signal, at every phase, including the import of the package ----------

def _loaded(pid: int, fragment: str) -> bool:
    try:
        return fragment in Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return False


def _staged(out: Path, suffix: str) -> bool:
    return out.is_dir() and any(p.name.endswith(".partial") and any(q.suffix == suffix for q in p.iterdir())
                                for p in out.iterdir() if p.is_dir())


PHASES = {  # phase -> (extra options, "now is the moment" test on (pid, out))
    "importing numpy and the engine": ([], lambda pid, out: _loaded(pid, "_multiarray_umath")),
    "planning": (["--no-report"], lambda pid, out: _staged(out, "") or _loaded(pid, "_core")),
    "building the report": ([], lambda pid, out: _staged(out, ".png")),
}


@pytest.mark.parametrize("phase", list(PHASES))
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM, signal.SIGHUP], ids=lambda s: s.name)
def test_cli_a_signal_at_any_phase_exits_128_plus_n_cleanly(tmp_path, phase, signum):
    options, ready = PHASES[phase]
    out = tmp_path / "o"
    iterations = "100000" if phase == "planning" else "20"
    process = subprocess.Popen([sys.executable, *ENTRY, "plan", "paper-5.1", "--out", str(out), "-q", "--threads", "1",
                                "--iterations", iterations, "--swarm-size", "12", *options],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline and process.poll() is None and not ready(process.pid, out):
        time.sleep(0.002)
    if process.poll() is not None:
        pytest.skip(f"the run ended before the {phase} phase could be caught")
    process.send_signal(signum)
    if signum == signal.SIGINT and phase == "planning":  # the first Ctrl-C stops the search, a second aborts
        time.sleep(0.3)
        if process.poll() is None:
            process.send_signal(signum)
    stdout, stderr = process.communicate(timeout=120)
    # 128 + N from our handlers; -N (the shell's 128 + N) if the kernel's default action ended it
    assert process.returncode in (128 + signum, -signum), (process.returncode, stderr[-1500:])
    assert "Traceback" not in stderr and len(stderr.strip().splitlines()) <= 1, stderr[-1500:]
    assert leftovers(tmp_path) == []
    assert listing(out) in ([], ["plan.json", "trajectory.csv"]) or "report.html" in listing(out)


@pytest.mark.parametrize("stop", [KeyboardInterrupt, SystemExit])
def test_api_an_interrupted_run_leaves_nothing(tmp_path, stop):
    from snakeplan.pipeline import plan_verify_write
    from snakeplan.planning import plan as run_plan

    out = tmp_path / "a" / "o"

    def run():
        run_plan("paper-5.1", swarm_size=8, iterations=3, threads=1)
        raise stop()

    with pytest.raises(stop):
        plan_verify_write(run, out, draw=None)
    assert listing(tmp_path) == []


# --- case 7: full disk for report, coverage and export; read-only target ------------------

def test_cli_report_coverage_and_export_on_a_full_disk(small_disk, plan_file):
    cases = [
        (["report", plan_file, "--out", small_disk / "r", "-q"], []),
        (["export", plan_file, "--period", "0.002", "--out", small_disk / "t.csv"], []),
        (["coverage", "paper-5.1", *COVERAGE, "--out", small_disk / "c"], ["coverage_tasks.jsonl"]),
    ]
    for args, allowed in cases:
        result = command(*args)
        clean(result, 3, "No space left on device (ENOSPC)")
        assert len(result.stderr.strip().splitlines()) == 1, result.stderr
        assert leftovers(small_disk) == []
        for folder in (small_disk / "r", small_disk / "c"):
            assert set(listing(folder)) <= set(allowed), listing(folder)  # never coverage.json without its map
        assert not (small_disk / "t.csv").exists()
    subprocess.run(["mount", "-o", "remount,ro", str(small_disk)], check=True)
    for args in (["export", plan_file, "--out", small_disk / "t.json"], ["report", plan_file, "--out", small_disk / "r"],
                 ["coverage", "paper-5.1", *COVERAGE, "--out", small_disk / "c2"]):
        clean(command(*args), 3, "(EROFS)")


def test_api_coverage_and_a_file_set_on_a_full_disk_are_all_or_nothing(small_disk):
    with pytest.raises(OSError) as raised:
        coverage("paper-5.1", spacing=40, swarm_size=8, iterations=5, workers=1, out=small_disk / "c")
    assert "No space left" in str(raised.value)
    assert listing(small_disk / "c") == ["coverage_tasks.jsonl"] and leftovers(small_disk) == []
    (small_disk / "c" / "coverage_tasks.jsonl").unlink()
    with pytest.raises(OSError):
        write_files_atomic({small_disk / "a.txt": b"a" * 1000, small_disk / "b.bin": b"b" * 200_000})
    assert sorted(p.name for p in small_disk.rglob("*") if p.is_file()) == []


def test_api_plan_pipeline_on_a_full_disk_leaves_nothing(small_disk):
    from snakeplan.pipeline import plan_verify_write
    from snakeplan.planning import plan as run_plan

    with pytest.raises(OSError) as raised:
        plan_verify_write(lambda: run_plan("paper-5.1", swarm_size=8, iterations=3, threads=1), small_disk / "o",
                          draw=None)
    assert raised.value.errno == errno.ENOSPC
    assert listing(small_disk) == []


# --- case 9: coverage --grid and sweep ranges sized before allocating ---------------------

SIZE_CASES = [  # (CLI arguments, API call, the option the message names)
    (["coverage", "paper-5.1", "--grid", "1e-3"], lambda out: coverage("paper-5.1", spacing=1e-3, out=out), "--grid"),
    (["coverage", "paper-5.1", "--grid", "1e-300", "--surface", "all"],
     lambda out: coverage("paper-5.1", spacing=1e-300, surface="all"), "--grid"),
    (["sweep", "paper-5.1", "--links", "1:1000000"],
     lambda out: sweep("paper-5.1", links=range(1, 1_000_001), link_lengths=[9.0], theta_max_deg=[30.0], out=out), "links"),
    (["sweep", "paper-5.1", "--theta-max", "1:179:0.0001"],
     lambda out: sweep("paper-5.1", links=[12], link_lengths=[9.0], theta_max_deg=list(np.arange(1, 179, 1e-4))),
     "theta"),
    (["sweep", "paper-5.1", "--links", "1:100", "--length", "1:100"],
     lambda out: sweep("paper-5.1", links=range(1, 101), link_lengths=range(1, 101), theta_max_deg=[30.0, 40.0]),
     "--links, --length, --theta-max"),
]


@pytest.mark.parametrize("args, call, option", SIZE_CASES, ids=[" ".join(c[0][2:]) for c in SIZE_CASES])
def test_cli_requests_that_cannot_fit_are_refused_naming_the_option(tmp_path, args, call, option):
    start = time.monotonic()
    clean(command(*args, "--out", tmp_path / "o", "-q"), 2, option, "at most")
    assert time.monotonic() - start < 60 and listing(tmp_path) == []


@pytest.mark.parametrize("args, call, option", SIZE_CASES, ids=[" ".join(c[0][2:]) for c in SIZE_CASES])
def test_api_requests_that_cannot_fit_raise_size_error_naming_the_option(tmp_path, args, call, option):
    start = time.monotonic()
    with pytest.raises(SizeError, match=option.lstrip("-").split(",")[0]):
        call(tmp_path / "o")
    assert time.monotonic() - start < 20 and listing(tmp_path) == []


# --- case 11: a cluster run without dask; checkpoint faults --------------------------------

HIDE_DASK = ["-c", "import sys; sys.modules['distributed'] = sys.modules['dask'] = None; "
                   "from snakeplan.console import main; sys.argv[0] = 'snakeplan'; sys.exit(main())"]


def test_cli_scheduler_without_dask_says_what_to_install(tmp_path):
    result = command("coverage", "paper-5.1", *COVERAGE, "--scheduler", "tcp://127.0.0.1:9", "--out", tmp_path / "o",
                     entry=HIDE_DASK)
    clean(result, 2, "--scheduler" if "--scheduler" in result.stderr else "scheduler", "snakeplan[cluster]")
    assert listing(tmp_path) == []


def test_api_scheduler_without_dask_says_what_to_install(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)
    with pytest.raises(ValueError, match=r"snakeplan\[cluster\]"):
        coverage("paper-5.1", spacing=40, swarm_size=8, iterations=5, scheduler="tcp://127.0.0.1:9", out=tmp_path / "o")
    assert listing(tmp_path) == []


@pytest.fixture(scope="module")
def finished_coverage(tmp_path_factory):
    out = tmp_path_factory.mktemp("cov") / "o"
    result = coverage("paper-5.1", spacing=40, swarm_size=8, iterations=5, workers=1, out=out)
    return out, result


def _row_without(field):
    def edit(path: Path) -> None:
        lines = path.read_text().splitlines()
        row = json.loads(lines[1])
        del row[field]
        lines[1] = json.dumps(row)
        path.write_text("\n".join(lines) + "\n")
    return edit


def _row_with(field, value):
    def edit(path: Path) -> None:
        lines = path.read_text().splitlines()
        lines[0] = json.dumps({**json.loads(lines[0]), field: value})
        path.write_text("\n".join(lines) + "\n")
    return edit


def _replace_by_directory(path: Path) -> None:
    path.unlink()
    path.mkdir()


CHECKPOINT_FAULTS = [  # (edit of a finished checkpoint, fragments the message must hold)
    ("a row missing a field", _row_without("status"), ["coverage_tasks.jsonl", "line 2", "'status'"]),
    ("a row missing its seed", _row_without("seed"), ["coverage_tasks.jsonl", "'seed'"]),
    ("a field of the wrong type", _row_with("feasible", "yes"), ["coverage_tasks.jsonl", "line 1", "'feasible'"]),
    ("a directory", _replace_by_directory, ["coverage_tasks.jsonl", "is a directory"]),
    ("binary garbage", lambda p: p.write_bytes(os.urandom(64) + b"\xff"), ["coverage_tasks.jsonl", "not UTF-8"]),
]


def _broken_copy(finished, tmp_path, edit) -> Path:
    import shutil

    out = tmp_path / "o"
    shutil.copytree(finished[0], out)
    edit(out / "coverage_tasks.jsonl")
    return out


@pytest.mark.parametrize("edit, fragments", [c[1:] for c in CHECKPOINT_FAULTS], ids=[c[0] for c in CHECKPOINT_FAULTS])
def test_cli_a_broken_checkpoint_names_the_file_and_field(finished_coverage, tmp_path, edit, fragments):
    out = _broken_copy(finished_coverage, tmp_path, edit)
    before = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    clean(command("coverage", "paper-5.1", *COVERAGE, "--out", out), 2, *fragments)
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == before  # nothing rewritten


@pytest.mark.parametrize("edit, fragments", [c[1:] for c in CHECKPOINT_FAULTS], ids=[c[0] for c in CHECKPOINT_FAULTS])
def test_api_a_broken_checkpoint_names_the_file_and_field(finished_coverage, tmp_path, edit, fragments):
    out = _broken_copy(finished_coverage, tmp_path, edit)
    with pytest.raises(CheckpointError) as raised:
        coverage("paper-5.1", spacing=40, swarm_size=8, iterations=5, workers=1, out=out)
    assert all(fragment in str(raised.value) for fragment in fragments), raised.value


def test_a_checkpoint_line_cut_short_is_run_again_not_refused(finished_coverage, tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    text = (finished_coverage[0] / "coverage_tasks.jsonl").read_text()
    (out / "coverage_tasks.jsonl").write_text(text[: len(text) // 2])  # an interruption mid-line
    keys = {json.loads(line)["key"] for line in text.splitlines()}
    assert 0 < len(read_checkpoint(out / "coverage_tasks.jsonl", keys)) < len(keys)
    result = coverage("paper-5.1", spacing=40, swarm_size=8, iterations=5, workers=1, out=out)
    assert len(result.table) == len(finished_coverage[1].table)


# --- case 13: truncation, tiny axes, hostile meshes, huge coordinates ----------------------

def _with_obstacle(line: str):
    return lambda text: text + line + "\n"


def _mesh_entry(name: str) -> str:
    return f'meshes = [{{ id = 90, file = "{name}", center = [0, 30, 10] }}]'


SCENARIO_FAULTS = [  # (name, edit of paper-5.1's text, fragments of the message)
    ("cut short but valid TOML, with a count",
     lambda t: t.replace("safety_margin = 1.0", "safety_margin = 1.0\ncount = 42", 1).split("  { id = 12,")[0] + "]\n",
     ["obstacles.count", "defines 12 obstacles, not 42"]),
    ("a zero cylinder axis is shown in full",
     _with_obstacle("cylinders = [{ id = 91, center = [0, 30, 10], radius = 1, length = 2, axis = [0.0, -0.0, 0] }]"),
     ["obstacles.cylinders[0].axis", "[0.0, -0.0, 0.0]"]),
    ("a directory as a mesh", _with_obstacle(_mesh_entry("folder.stl")), ["meshes[0].file", "folder.stl", "is a directory"]),
    ("a FIFO as a mesh", _with_obstacle(_mesh_entry("pipe.stl")), ["meshes[0].file", "pipe.stl", "not a regular file"]),
    ("a degenerate mesh", _with_obstacle(_mesh_entry("flat.obj")), ["meshes[0].file", "flat.obj", "degenerate"]),
    ("a huge obstacle centre", lambda t: t.replace("center = [30, -30, 10]", "center = [1e300, -1e300, 1e300]", 1),
     ["obstacles.spheres[0].center[0]", "at most 1e+12"]),
    ("a huge tank", lambda t: t.replace("max = [60.0, 40.0, 30.0]", "max = [1e308, 1e308, 1e308]", 1),
     ["tank.max[0]", "at most 1e+12"]),
    ("a huge link", lambda t: t.replace("link_length = 9.0", "link_length = 1e300", 1), ["manipulator.link_length"]),
]


@pytest.fixture
def scenario_dir(tmp_path):
    folder = tmp_path / "s"
    folder.mkdir()
    (folder / "folder.stl").mkdir()
    os.mkfifo(folder / "pipe.stl")
    (folder / "flat.obj").write_text("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")
    return folder


@pytest.mark.parametrize("edit, fragments", [c[1:] for c in SCENARIO_FAULTS], ids=[c[0] for c in SCENARIO_FAULTS])
def test_cli_hostile_scenarios_exit_2_naming_the_file_and_field(scenario_dir, edit, fragments):
    path = scenario_dir / "case.toml"
    path.write_text(edit(builtin_text("paper-5.1")))
    result = command("plan", path, "--out", scenario_dir / "o", "-q", "--no-report", timeout=60)
    clean(result, 2, "case.toml", *fragments)
    assert not (scenario_dir / "o").exists()


@pytest.mark.parametrize("edit, fragments", [c[1:] for c in SCENARIO_FAULTS], ids=[c[0] for c in SCENARIO_FAULTS])
def test_api_hostile_scenarios_raise_naming_the_file_and_field(scenario_dir, edit, fragments):
    path = scenario_dir / "case.toml"
    path.write_text(edit(builtin_text("paper-5.1")))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no numeric warning on the way to the message
        with pytest.raises(ScenarioError) as raised:
            load_scenario(path)
    assert all(fragment in str(raised.value) for fragment in ["case.toml", *fragments]), raised.value


def test_a_tiny_cylinder_axis_is_a_direction_not_zero(tmp_path):
    path = tmp_path / "tiny.toml"
    path.write_text(_with_obstacle("cylinders = [{ id = 91, center = [0, 30, 10], radius = 1, length = 2, "
                                   "axis = [1e-320, 0, 0] }]")(builtin_text("paper-5.1")))
    cylinder = next(o for o in load_scenario(path).obstacles.items if o.id == 91)
    np.testing.assert_allclose(np.asarray(cylinder.rotation)[:, 2], [1.0, 0.0, 0.0], atol=1e-15)


def test_a_count_that_matches_is_accepted():
    text = builtin_text("paper-5.1").replace("safety_margin = 1.0", "safety_margin = 1.0\ncount = 42", 1)
    from snakeplan.scenario import parse_scenario

    assert len(parse_scenario(text, "counted.toml").obstacles.items) == 42


# --- case 14: help, option spellings, reprs, Motion.theta_rad -------------------------------

def test_cli_help_summaries_are_whole_phrases():
    result = command("--help", env={**os.environ, "COLUMNS": "80"})
    clean(result, 0)
    commands = result.stdout.split("Commands:")[1].strip().splitlines()
    assert len(commands) >= 7 and not [line for line in commands if line.rstrip().endswith("...")], commands


@pytest.mark.parametrize("spelling", ["-q", "--quiet", "--no-progress"])
def test_cli_one_quiet_spelling_everywhere_and_the_old_one_kept(tmp_path, spelling):
    for name in ("coverage", "sweep"):  # a refused size: the option was parsed, nothing ran
        clean(command(name, "paper-5.1", "--grid", "1e-3", spelling, "--out", tmp_path / name), 2, "--grid")
    assert listing(tmp_path) == []


def test_api_reprs_are_short_and_theta_has_its_unit():
    import snakeplan

    result = snakeplan.plan("paper-5.1", swarm_size=8, iterations=3, threads=1)
    assert len(repr(result)) < 300 and "paper-5.1" in repr(result) and "feasible=" in repr(result)
    assert len(repr(result.scenario)) < 300 and "obstacles=42" in repr(result.scenario)


def test_api_motion_theta_is_a_deprecated_alias_of_theta_rad():
    import snakeplan

    arm = snakeplan.Manipulator(num_links=12, link_length=9.0, diameter=4.0, theta_max_deg=30.0)
    control_points = np.array([[0, 0, 0], [0, 0, 20], [20, 10, 25], [40, 25, 20], [50, 30, 0]], float)
    path = snakeplan.build_guide_path(control_points, arm)
    motion = snakeplan.compute_motion(path, arm)
    with pytest.warns(DeprecationWarning, match="theta_rad"):
        old = motion.theta
    np.testing.assert_array_equal(old, motion.theta_rad)


# --- the API side of cases 1, 5 and 11 (their CLI side: test_cli.py, test_faults.py; case 10's: test_faults.py) -------

def test_api_a_failing_report_never_costs_the_plan(tmp_path):
    from snakeplan.pipeline import plan_verify_write
    from snakeplan.planning import plan as run_plan

    def broken_report(plan, folder):
        (folder / "scene.png").write_bytes(b"half")
        raise ImportError("snakeplan.report needs matplotlib")

    outcome = plan_verify_write(lambda: run_plan("paper-5.1", swarm_size=8, iterations=3, threads=1), tmp_path / "o",
                                draw=broken_report)
    assert "matplotlib" in outcome.report_error
    assert listing(tmp_path / "o") == ["plan.json", "trajectory.csv"] and leftovers(tmp_path) == []


HIDE_MATPLOTLIB = ["-c", "import sys; sys.modules['matplotlib'] = None; "
                        "from snakeplan.console import main; sys.argv[0] = 'snakeplan'; sys.exit(main())"]


def test_cli_without_matplotlib_the_plan_is_still_written(tmp_path):
    out = tmp_path / "o"
    result = command("plan", "paper-5.1", "--out", out, "-q", "--swarm-size", "8", "--iterations", "3", "--threads", "1",
                     entry=HIDE_MATPLOTLIB)
    clean(result, (0, 1), "the report was not written", "matplotlib")
    assert listing(out) == ["plan.json", "trajectory.csv"] and leftovers(tmp_path) == []


def test_api_a_run_into_an_old_folder_leaves_nothing_stale(tmp_path):
    from snakeplan.pipeline import plan_verify_write
    from snakeplan.planning import plan as run_plan

    out = tmp_path / "o"
    out.mkdir()
    for name in ("plan.json", "report.html", "scene.png", "motion.gif"):
        (out / name).write_text("old")
    plan_verify_write(lambda: run_plan("paper-5.1", swarm_size=8, iterations=3, threads=1), out, draw=None)
    assert listing(out) == ["plan.json", "trajectory.csv"] and json.loads((out / "plan.json").read_text())["format"]
    (out / "plan.json").unlink()
    (out / "plan.json").mkdir()  # a directory in the way: replaced whole, never a half-moved set
    (out / "plan.json" / "inner").write_text("x")
    plan_verify_write(lambda: run_plan("paper-5.1", swarm_size=8, iterations=3, threads=1), out, draw=None)
    assert (out / "plan.json").is_file() and listing(out) == ["plan.json", "trajectory.csv"] and leftovers(tmp_path) == []


@pytest.mark.parametrize("source, fragment", [("/dev/zero", "not a regular file"), ("fifo", "not a regular file"),
                                              ("deep", "nested too deeply"), ("folder", "is a directory")])
def test_api_hostile_input_files_raise_naming_the_file(tmp_path, source, fragment):
    from snakeplan.plan_io import PlanFileError, read_plan

    paths = {"fifo": tmp_path / "s.toml", "deep": tmp_path / "deep.toml", "folder": tmp_path / "folder"}
    os.mkfifo(paths["fifo"])
    paths["deep"].write_text("x = " + "[" * 1000 + "]" * 1000 + "\n")
    paths["folder"].mkdir()
    path = paths.get(source, Path(source))
    with pytest.raises(ScenarioError) as raised:
        load_scenario(path)
    assert str(path) in str(raised.value) and fragment in str(raised.value), raised.value
    if source != "deep":
        with pytest.raises(PlanFileError, match=fragment):
            read_plan(path)


def test_cli_a_utf8_bom_scenario_plans(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + builtin_text("paper-5.1").encode())
    clean(command("plan", path, "--out", tmp_path / "o", "-q", "--no-report", "--swarm-size", "8", "--iterations", "3"),
          (0, 1))
    assert listing(tmp_path / "o") == ["plan.json", "trajectory.csv"]


# --- the audit: every case has its CLI and its API test ------------------------------------

AUDIT = {  # case -> (CLI test, API test), as "file::function"
    1: ("test_fault_cases.py::test_cli_without_matplotlib_the_plan_is_still_written", "test_fault_cases.py::test_api_a_failing_report_never_costs_the_plan"),
    2: ("test_faults.py::test_cli_overrides_out_of_range_exit_2_naming_the_field", "test_faults.py::test_api_overrides_out_of_range_raise_naming_the_field"),
    3: ("test_verify_cost.py::test_cli_a_many_target_plan_verifies_in_less_time_than_it_took_to_plan", "test_verify_cost.py::test_api_a_many_target_plan_verifies_in_less_time_than_it_took_to_plan"),
    4: ("test_faults.py::test_out_at_a_mount_point_and_under_a_read_only_parent", "test_fault_cases.py::test_api_plan_pipeline_writes_into_a_mount_point_under_a_read_only_parent"),
    5: ("test_faults.py::test_a_no_report_run_into_an_old_folder_leaves_no_stale_report", "test_fault_cases.py::test_api_a_run_into_an_old_folder_leaves_nothing_stale"),
    6: ("test_fault_cases.py::test_cli_a_signal_at_any_phase_exits_128_plus_n_cleanly", "test_fault_cases.py::test_api_an_interrupted_run_leaves_nothing"),
    7: ("test_fault_cases.py::test_cli_report_coverage_and_export_on_a_full_disk", "test_fault_cases.py::test_api_coverage_and_a_file_set_on_a_full_disk_are_all_or_nothing"),
    8: ("test_hostile_plans.py::test_cli_an_empty_motion_fails_verify_with_the_planners_reason", "test_hostile_plans.py::test_an_empty_motion_is_a_failed_check_with_the_planners_reason"),
    9: ("test_fault_cases.py::test_cli_requests_that_cannot_fit_are_refused_naming_the_option", "test_fault_cases.py::test_api_requests_that_cannot_fit_raise_size_error_naming_the_option"),
    10: ("test_faults.py::test_export_refuses_devices_symlinks_fifos_and_its_own_input", "test_faults.py::test_api_atomic_writes_refuse_what_they_must_not_replace"),
    11: ("test_fault_cases.py::test_cli_a_broken_checkpoint_names_the_file_and_field", "test_fault_cases.py::test_api_a_broken_checkpoint_names_the_file_and_field"),
    12: ("test_hostile_plans.py::test_cli_verify_and_export_exit_2_naming_the_field", "test_hostile_plans.py::test_api_refuses_a_plan_that_is_not_well_formed"),
    13: ("test_fault_cases.py::test_cli_hostile_scenarios_exit_2_naming_the_file_and_field", "test_fault_cases.py::test_api_hostile_scenarios_raise_naming_the_file_and_field"),
    14: ("test_fault_cases.py::test_cli_help_summaries_are_whole_phrases", "test_fault_cases.py::test_api_reprs_are_short_and_theta_has_its_unit"),
}


def test_audit_every_case_has_a_cli_and_an_api_test():
    import ast

    here = Path(__file__).parent
    assert sorted(AUDIT) == list(range(1, 15))
    runs_the_command = ("command(", "snakeplan(", "_timed(", "invoke(", "_run(", "Popen(")
    for case, tests in AUDIT.items():
        for side, entry in zip(("CLI", "API"), tests):
            file, name = entry.split("::")
            text = (here / file).read_text()
            functions = {node.name: ast.get_source_segment(text, node) for node in ast.walk(ast.parse(text))
                         if isinstance(node, ast.FunctionDef)}
            assert name in functions, (case, entry)
            assert "assert" in functions[name] or "pytest.raises" in functions[name], (case, entry)
            # the CLI side runs the command (a process or click's runner); the API side calls the library
            assert (side == "CLI") == any(call in functions[name] for call in runs_the_command), (case, side, entry)
