"""The output folder holds exactly this run's files (its whole content is replaced: nothing
stale from an older run survives), the summary lists what was written, plan.json records how it was made, and
report building shows progress."""
from __future__ import annotations

import json
import re

from click.testing import CliRunner

from snakeplan import cli
from snakeplan.output_files import PLAN_FILES, REPORT_FILES

FAST = ["--swarm-size", "24", "--iterations", "40", "--seed", "3", "--threads", "1"]


def _listing(directory):
    return sorted(p.name for p in directory.iterdir())


def _written(output: str) -> list[str]:
    line = next(line for line in output.splitlines() if line.startswith("wrote "))
    return sorted(line.split(": ", 1)[1].split(", "))


def test_a_run_replaces_the_older_runs_files_and_lists_what_it_wrote(tmp_path):
    runner = CliRunner()
    out = tmp_path / "run"
    first = runner.invoke(cli.main, ["plan", "paper-5.1", "--out", str(out)] + FAST)
    assert first.exit_code == 0, first.output
    assert _listing(out) == sorted(PLAN_FILES + REPORT_FILES) == _written(first.output)
    assert re.search(r"planning .*40/40 \d+\.\d s", first.output)  # elapsed in tenths, not 0:00:00
    assert re.search(r"report .*9/9 \d+\.\d s", first.output)  # report building has its own bar
    (out / "notes.txt").write_text("mine")
    second = runner.invoke(cli.main, ["plan", "paper-5.1", "--out", str(out), "--no-report", "--quiet"] + FAST)
    assert second.exit_code == 0, second.output
    assert _listing(out) == sorted(PLAN_FILES)  # the folder is replaced whole: no report.html of the first run survives
    assert _written(second.output) == sorted(PLAN_FILES)
    plan = json.loads((out / "plan.json").read_text())
    assert plan["run"]["command"].startswith("snakeplan plan paper-5.1 --out") and "--no-report" in plan["run"]["command"]
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\+00:00", plan["run"]["created"])


def test_report_command_keeps_the_plan_files_next_to_the_report(tmp_path):
    runner = CliRunner()
    out = tmp_path / "run"
    assert runner.invoke(cli.main, ["plan", "paper-5.1", "--out", str(out), "--no-report", "-q"] + FAST).exit_code == 0
    before = (out / "plan.json").read_bytes()
    result = runner.invoke(cli.main, ["report", str(out / "plan.json"), "--out", str(out), "--quiet",
                                      "--thin-margin", "0.5"])
    assert result.exit_code == 0, result.output
    assert _listing(out) == sorted(PLAN_FILES + REPORT_FILES)
    assert (out / "plan.json").read_bytes() == before
    assert _written(result.output) == sorted(REPORT_FILES)
    page = (out / "report.html").read_text(encoding="utf-8")
    assert "below 50%" in page and "thin margin" in page  # 23.6° of 30° leaves less than half of θmax
