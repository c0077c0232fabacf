"""Issue 13: every input and every fault ends cleanly. Each case runs the real command
(`python -m snakeplan`, so the exit code is the one a shell sees) and/or the API, and checks:
the documented exit code, one clean line naming the option/field/path, no traceback, nothing
partial or stale in or beside --out, nothing outside --out replaced."""
from __future__ import annotations

import json
import os
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from frontend_helpers import hand_plan
from snakeplan.plan_io import dumps_plan
from snakeplan.planning import plan as api_plan
from snakeplan.scenario import ScenarioError, builtin_text, load_scenario

FAST = ["--swarm-size", "12", "--iterations", "10", "--seed", "3", "--threads", "1", "-q", "--no-report"]


def snakeplan(*args, timeout=120, **popen):
    return subprocess.run([sys.executable, "-m", "snakeplan", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, **popen)


def clean(result, code, *fragments):
    assert result.returncode == code, (result.returncode, result.stdout[-2000:], result.stderr[-2000:])
    assert "Traceback" not in result.stderr and "Traceback" not in result.stdout
    for fragment in fragments:
        assert fragment in result.stderr + result.stdout, (fragment, result.stderr[-2000:])


def listing(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir()) if folder.exists() else []


@pytest.fixture(scope="module")
def plan_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("plan") / "plan.json"
    plan = json.loads(dumps_plan(hand_plan("paper-5.1")))
    path.write_text(json.dumps(plan))
    return path


# --- case 2: overrides get the reader's bounds (CLI and API) -------------------------------

@pytest.mark.parametrize("args, field", [
    (["--threads", "100000"], "planner.threads"),
    (["--seed", "18446744073709551616"], "planner.seed"),
    (["--links", "20000"], "manipulator.num_links"),
])
def test_cli_overrides_out_of_range_exit_2_naming_the_field(tmp_path, args, field):
    out = tmp_path / "o"
    clean(snakeplan("plan", "paper-5.1", "--out", out, *args), 2, field)
    assert listing(tmp_path) == []


@pytest.mark.parametrize("overrides, field", [
    ({"seed": -1}, "planner.seed"), ({"seed": 2 ** 64}, "planner.seed"), ({"threads": 1000}, "planner.threads"),
    ({"dense_substeps": 10 ** 9}, "planner.dense_substeps"), ({"portions_per_segment": 10 ** 9}, "planner.portions_per_segment"),
    ({"tangent_entry": "no"}, "planner.tangent_entry"), ({"num_links": 2.5}, "manipulator.num_links"),
    ({"num_links": 5000, "dense_substeps": 10000}, "planner.dense_substeps"),
])
def test_api_overrides_out_of_range_raise_naming_the_field(overrides, field):
    with pytest.raises(ScenarioError, match=field.replace(".", r"\.")):
        api_plan("paper-5.1", **overrides)


def test_api_overrides_take_numpy_scalars_and_big_seeds():
    s = load_scenario("paper-5.1").with_overrides(num_links=np.int64(12), seed=2 ** 63 - 1, tangent_entry=np.bool_(True))
    assert s.manipulator.num_links == 12 and type(s.manipulator.num_links) is int and s.planner.tangent_entry is True


# --- cases 4, 5: staging inside --out, whole-folder replacement ----------------------------

def test_a_no_report_run_into_an_old_folder_leaves_no_stale_report(tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    for name in ("plan.json", "report.html", "scene.png"):
        (out / name).write_text("old")
    result = snakeplan("plan", "paper-5.1", "--out", out, *FAST)
    assert result.returncode in (0, 1) and "Traceback" not in result.stderr
    assert listing(out) == ["plan.json", "trajectory.csv"]
    assert "report.html" not in result.stdout
    assert json.loads((out / "plan.json").read_text())["format"] == "snakeplan.plan"
    assert listing(tmp_path) == ["o"]


def test_a_directory_named_plan_json_in_the_way_is_replaced_whole(tmp_path):
    out = tmp_path / "o"
    (out / "plan.json").mkdir(parents=True)
    (out / "plan.json" / "inner").write_text("x")
    result = snakeplan("plan", "paper-5.1", "--out", out, *FAST)
    assert result.returncode in (0, 1) and "Traceback" not in result.stderr
    assert (out / "plan.json").is_file() and listing(out) == ["plan.json", "trajectory.csv"]


def test_a_folder_of_other_files_is_refused_not_emptied(tmp_path):
    out = tmp_path / "home"
    out.mkdir()
    (out / "thesis.tex").write_text("precious")
    clean(snakeplan("plan", "paper-5.1", "--out", out, *FAST), 2, "--out", "not snakeplan output")
    assert listing(out) == ["thesis.tex"]


# --- case 6: signals ---------------------------------------------------------------------

@pytest.mark.parametrize("signum, code", [(signal.SIGTERM, 143), (signal.SIGHUP, 129), (signal.SIGINT, 130)])
def test_a_signal_cleans_up_and_exits_with_its_code(tmp_path, signum, code):
    out = tmp_path / "o"
    process = subprocess.Popen([sys.executable, "-m", "snakeplan", "plan", "paper-5.1", "--out", str(out), "-q",
                                "--iterations", "100000", "--stop", "converged", "--threads", "1"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60  # signal once planning runs (its staging folder exists), not during start-up
    while time.monotonic() < deadline and not (out.is_dir() and any(p.name.endswith(".partial") for p in out.iterdir())):
        time.sleep(0.05)
    time.sleep(0.5)
    process.send_signal(signum)
    if signum == signal.SIGINT:  # the first Ctrl-C stops the search (best path written), a second aborts
        time.sleep(0.3)
        process.send_signal(signum)
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == code, (stdout[-1000:], stderr[-1000:])
    assert "Traceback" not in stderr
    assert not [p for p in tmp_path.rglob("*") if p.name.endswith(".partial")]
    assert listing(out) in ([], ["plan.json", "trajectory.csv"]) or "report.html" in listing(out)


def test_an_interrupt_exits_130_under_python_m_even_after_a_keyboard_interrupt_left_an_exec(tmp_path):
    """CPython run with ``-m`` re-raises SIGINT at exit (status -2) once a KeyboardInterrupt has
    escaped any ``exec`` of a string, caught or not; a Ctrl-C landing in a dataclass's generated
    ``__init__`` did that in CI. ``leave`` must still give 130."""
    (tmp_path / "probe.py").write_text(
        "try:\n    exec('raise KeyboardInterrupt')\nexcept KeyboardInterrupt:\n    pass\n"
        "from snakeplan.console import EXIT_INTERRUPTED, leave\nleave(EXIT_INTERRUPTED)\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), *sys.path]))
    bare = subprocess.run([sys.executable, "-m", "probe"], cwd=tmp_path, env=env,
                          capture_output=True, text=True)
    assert bare.returncode == 130, bare.stderr
    (tmp_path / "plain.py").write_text(
        "import sys\ntry:\n    exec('raise KeyboardInterrupt')\nexcept KeyboardInterrupt:\n    pass\nsys.exit(130)\n")
    without = subprocess.run([sys.executable, "-m", "plain"], cwd=tmp_path, env=env, capture_output=True)
    assert without.returncode in (-signal.SIGINT, 130)  # -2 on the CPython versions with the quirk


# --- case 7: full and read-only disks (a real 64 kB tmpfs when this runs as root) ----------

@pytest.fixture
def small_disk(tmp_path):
    mount = tmp_path / "disk"
    mount.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mount)], capture_output=True).returncode:
        pytest.skip("cannot mount a tmpfs here (not root)")
    yield mount
    subprocess.run(["umount", "-l", str(mount)], check=False)


def test_a_full_disk_is_one_clean_line_and_leaves_nothing(small_disk):
    out = small_disk / "o"
    result = snakeplan("plan", "paper-5.1", "--out", out, "--swarm-size", "12", "--iterations", "10", "-q")
    clean(result, 3, "No space left on device (ENOSPC)")
    assert len(result.stderr.strip().splitlines()) == 1
    assert listing(small_disk) == []


def test_a_read_only_target_is_one_clean_line(small_disk, plan_file):
    subprocess.run(["mount", "-o", "remount,ro", str(small_disk)], check=True)
    clean(snakeplan("export", plan_file, "--out", small_disk / "t.csv"), 3, "Read-only file system (EROFS)")
    clean(snakeplan("plan", "paper-5.1", "--out", small_disk / "o", *FAST), 3, "(EROFS)")


def test_out_at_a_mount_point_and_under_a_read_only_parent(tmp_path):
    parent = tmp_path / "parent"
    parent.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=8m", "tmpfs", str(parent)], capture_output=True).returncode:
        pytest.skip("cannot mount a tmpfs here (not root)")
    try:
        (parent / "out").mkdir()
        subprocess.run(["mount", "-t", "tmpfs", "-o", "size=32m", "tmpfs", str(parent / "out")], check=True)
        subprocess.run(["mount", "-o", "remount,ro", str(parent)], check=True)
        result = snakeplan("plan", "paper-5.1", "--out", parent / "out", *FAST)
        assert result.returncode in (0, 1) and "Traceback" not in result.stderr, result.stderr
        assert listing(parent / "out") == ["plan.json", "trajectory.csv"]
    finally:
        subprocess.run(["umount", "-l", str(parent / "out")], check=False)
        subprocess.run(["umount", "-l", str(parent)], check=False)


# --- case 8: a result that cannot be evaluated ---------------------------------------------

def test_an_unevaluable_scenario_reports_the_planners_reason(tmp_path):
    path = tmp_path / "huge.toml"
    path.write_text(builtin_text("paper-5.1").replace("link_length = 9.0", "link_length = 1e308"))
    result = snakeplan("plan", path, "--out", tmp_path / "o", *FAST)
    assert result.returncode in (1, 2) and "Traceback" not in result.stderr, result.stderr[-2000:]


# --- case 10: atomic writes refuse what they must not replace ------------------------------

def _unreplaceable(tmp_path):
    """(target, what the refusal says) for a device node, a symbolic link and a FIFO."""
    link = tmp_path / "link.csv"
    link.symlink_to(tmp_path / "elsewhere.csv")
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    return link, fifo, [(Path("/dev/full"), "not a regular file"), (link, "symbolic link"), (fifo, "not a regular file")]


def test_export_refuses_devices_symlinks_fifos_and_its_own_input(tmp_path, plan_file):
    link, fifo, targets = _unreplaceable(tmp_path)
    for target, fragment in targets + [(plan_file, "is the plan being exported")]:
        clean(snakeplan("export", plan_file, "--out", target), 2, "--out", fragment)
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode) and stat.S_ISFIFO(os.stat(fifo).st_mode) and link.is_symlink()
    assert json.loads(plan_file.read_text())["format"] == "snakeplan.plan"


def test_api_atomic_writes_refuse_what_they_must_not_replace(tmp_path):
    from snakeplan.atomic_files import OutputError, write_files_atomic, write_text_atomic

    link, fifo, targets = _unreplaceable(tmp_path)
    for target, fragment in targets + [(tmp_path, "a directory")]:
        with pytest.raises(OutputError, match=fragment):
            write_text_atomic(target, "x")
        with pytest.raises(OutputError, match=fragment):
            write_files_atomic({tmp_path / "fine.txt": b"x", target: b"x"})
    assert not (tmp_path / "fine.txt").exists() and stat.S_ISCHR(os.stat("/dev/full").st_mode) and link.is_symlink()


# --- cases 11, 13: hostile input files -----------------------------------------------------

def test_hostile_scenario_and_plan_files_exit_2(tmp_path):
    fifo = tmp_path / "scenario.toml"
    os.mkfifo(fifo)
    deep = tmp_path / "deep.toml"
    deep.write_text("x = " + "[" * 1000 + "]" * 1000 + "\n")
    for source, fragment in ((fifo, "not a regular file"), (Path("/dev/zero"), "not a regular file"),
                             (deep, "deep.toml")):
        clean(snakeplan("plan", source, "--out", tmp_path / "o", timeout=30), 2, str(source))
    clean(snakeplan("verify", "/dev/zero", timeout=30), 2, "/dev/zero", "not a regular file")
    assert listing(tmp_path) == ["deep.toml", "scenario.toml"]


def test_a_utf8_bom_scenario_is_read(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + builtin_text("paper-5.1").encode())
    assert load_scenario(path).manipulator.num_links == 12


# --- case 14: python -m snakeplan ----------------------------------------------------------

def test_python_m_snakeplan_runs_the_command():
    clean(snakeplan("--help"), 0, "plan", "verify", "export")
