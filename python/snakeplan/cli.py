"""The ``snakeplan`` command (run it through ``snakeplan.console``, which maps faults and signals
to exit codes).

Exit codes: 0 success; 1 infeasible plan or failed verification; 2 bad input (a clean
message naming the file, the field and the problem; nothing is written); 3 the output could not
be written; 130 interrupted; 128 + N another signal (see ``snakeplan.console``).
"""
from __future__ import annotations

import math
import signal
import sys
from pathlib import Path
from typing import Optional

import click
from rich.console import Console
from rich.table import Table

import snakeplan.export as export_module
from snakeplan.atomic_files import OutputError, check_replaceable_file, staged_folder, write_text_atomic
from snakeplan.cli_progress import planning_progress, report_progress
from snakeplan.output_files import PLAN_FILES
from snakeplan.plan_io import PlanFileError, read_plan
from snakeplan.planner_settings import STOP_RULES
from snakeplan.run_info import current_run
from snakeplan.sizes import SizeError
from snakeplan.scenario import ScenarioError, builtin_names, builtin_text, load_scenario

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERRUPTED = 0, 1, 2, 130


class BadInput(click.ClickException):
    """Bad input: message on stderr, exit code 2, no traceback."""

    exit_code = EXIT_BAD_INPUT

    def show(self, file=None) -> None:
        click.echo(f"error: {self.format_message()}", err=True)


def _out() -> Console:
    return Console(highlight=False, soft_wrap=True)


def _err() -> Console:
    return Console(stderr=True, highlight=False)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="snakeplan")
def main() -> None:
    """Obstacle-avoiding paths and joint commands for snake-arm manipulators entering a tank
    through a hole in its floor."""


def _build_report(plan: dict, out_dir: Path, err: Console, quiet: bool, thin_margin: float) -> list[Path]:
    from snakeplan.report import build_report
    from snakeplan.report.builder import ReportOptions

    with report_progress(err, quiet) as progress:
        return build_report(plan, out_dir, ReportOptions(thin_fraction=thin_margin), progress)


def _thin_margin_option(function):
    return click.option("--thin-margin", type=click.FloatRange(min=0.0, max=1.0), default=0.05, show_default=True,
                        help="Flag a constraint margin in the report when it is below this fraction of its scale "
                             "(θmax, the link diameter, the feed limit).")(function)


# --------------------------------------------------------------------------------------
# plan


@main.command("plan", short_help="Plan a scenario; write plan, trajectory and report.")
@click.argument("scenario", metavar="SCENARIO|FILE")
@click.option("--out", "out_dir", required=True, type=click.Path(path_type=Path),
              help="Directory for plan.json, trajectory.csv, the figures and report.html.")
@click.option("--seed", type=click.IntRange(min=0), help="Random seed (same seed, same plan, any thread count).")
@click.option("--threads", type=click.IntRange(min=0), help="OpenMP threads (0 = all cores).")
@click.option("--stop", type=click.Choice(STOP_RULES[::-1]),
              help="Stop at the first feasible path, or search on until the best converges (default).")
@click.option("--swarm-size", type=click.IntRange(min=1), help="Particles (overrides the scenario).")
@click.option("--iterations", type=click.IntRange(min=1), help="Iteration budget (overrides the scenario).")
@click.option("--theta-max", "theta_max_deg", type=float, help="Bend limit in degrees (overrides the scenario).")
@click.option("--links", "num_links", type=click.IntRange(min=1), help="Number of modules (overrides the scenario).")
@click.option("--no-report", is_flag=True, help="Skip the figures, the animation and report.html.")
@click.option("--quiet", "-q", is_flag=True, help="No progress bars.")
@_thin_margin_option
def plan_command(scenario: str, out_dir: Path, seed: Optional[int], threads: Optional[int], stop: Optional[str],
                 swarm_size: Optional[int], iterations: Optional[int], theta_max_deg: Optional[float],
                 num_links: Optional[int], no_report: bool, quiet: bool, thin_margin: float) -> None:
    """Plan SCENARIO (a built-in name, see `snakeplan scenarios`, or a TOML file) and write the
    results into --out. Exits 1 if no feasible path was found (the best attempt is still
    written), 2 on bad input."""
    from snakeplan.pipeline import plan_verify_write
    from snakeplan.planning import plan as run_plan

    overrides = {k: v for k, v in (("seed", seed), ("threads", threads), ("stop", stop), ("swarm_size", swarm_size),
                                   ("iterations", iterations), ("theta_max_deg", theta_max_deg),
                                   ("num_links", num_links)) if v is not None}
    try:
        loaded = load_scenario(scenario)
        loaded = loaded.with_overrides(**overrides) if overrides else loaded
    except ScenarioError as error:
        raise BadInput(str(error)) from None
    if out_dir.exists() and not out_dir.is_dir():
        raise BadInput(f"--out {out_dir}: exists and is not a directory")

    out, err = _out(), _err()
    if loaded.targets.order == "best":
        _plan_inspection(loaded, out_dir, out)
        return
    stop_requested = {"flag": False}

    def on_interrupt(signum, frame) -> None:
        if stop_requested["flag"]:
            raise KeyboardInterrupt
        stop_requested["flag"] = True

    def run():
        previous = signal.signal(signal.SIGINT, on_interrupt) if _main_thread() else None
        try:
            return _plan_with_progress(run_plan, loaded, err, quiet, stop_requested)
        except (ScenarioError, ValueError) as error:
            raise BadInput(str(error)) from None
        finally:
            if previous is not None:
                signal.signal(signal.SIGINT, previous)

    provenance = current_run(scenario, _command_words(click.get_current_context())).run_section()
    try:
        draw = None if no_report else (lambda plan, folder: _build_report(plan, folder, err, quiet, thin_margin))
        outcome = plan_verify_write(run, out_dir, draw=draw, stopped=lambda: stop_requested["flag"],
                                    provenance=provenance)
    except OutputError as error:
        raise BadInput(str(error)) from None
    plan, report = outcome.plan, outcome.verification
    if outcome.report_error:
        err.print(f"warning: the report was not written ({outcome.report_error}); "
                  f"rebuild it with: snakeplan report {out_dir}/plan.json --out {out_dir}")
    _print_summary(out, plan, report, out_dir, sorted(path.name for path in outcome.written))
    if stop_requested["flag"]:
        sys.exit(EXIT_INTERRUPTED)
    if not (plan["metrics"]["feasible"] and report.passed):
        sys.exit(EXIT_FAILED)


def _command_words(ctx: click.Context) -> list[str]:
    """The command as given on the command line (arguments, then the options set there, in
    their declared order), the same under a test runner as in a shell."""
    from click.core import ParameterSource

    arguments, options = [], []
    for param in ctx.command.params:
        if ctx.get_parameter_source(param.name) != ParameterSource.COMMANDLINE:
            continue
        value = ctx.params[param.name]
        if isinstance(param, click.Argument):
            arguments.append(str(value))
            continue
        flag = max(param.opts, key=len)
        if getattr(param, "is_flag", False):
            options += [flag] if value else []
        else:
            options += [flag, str(value)]
    return ["snakeplan", ctx.info_name or ctx.command.name or "", *arguments, *options]


def _plan_inspection(scenario, out_dir: Path, out: Console) -> None:
    """``[targets] order = "best"``: group and order the targets into insertions, write one
    directory per insertion plus inspection.json/.png, verify every insertion."""
    from snakeplan.inspection import plan_scenario_inspection
    from snakeplan.inspection_output import write_inspection
    from snakeplan.verify import verify_plan

    try:
        result = plan_scenario_inspection(scenario)
    except (ScenarioError, ValueError) as error:
        raise BadInput(str(error)) from None
    with staged_folder(out_dir) as folder:
        write_inspection(result, folder)
    passed = True
    for i, group in enumerate(result.groups, start=1):
        report = verify_plan(read_plan(out_dir / f"insertion-{i}" / "plan.json"))
        passed &= report.passed
        out.print(f"insertion {i}: targets {list(group)}, max theta {result.insertions[i - 1].max_theta_deg:.2f} deg, "
                  f"verify {'passed' if report.passed else 'FAILED'}")
    if result.unreachable:
        out.print(f"not reached by any insertion: targets {list(result.unreachable)}")
    time_s = result.total_motion_time_s
    motion = (f"motion time {time_s:.1f} s (timed, in and out)" if time_s is not None
              else "motion time unknown (an insertion has no timing: orders compared by feed)")
    chosen = f", {result.chosen} order chosen" if result.chosen else ""
    out.print(f"total feed {result.total_feed:.1f}, {motion}{chosen}, planning {result.planning_time_s:.1f} s; "
              f"wrote {out_dir}")
    if not (passed and result.feasible):
        sys.exit(EXIT_FAILED)


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _plan_with_progress(run_plan, scenario, err: Console, quiet: bool, stop_requested: dict):
    if quiet:
        return run_plan(scenario, progress=lambda p: not stop_requested["flag"])
    with planning_progress(err) as bar:
        task = bar.add_task("plan", total=None, status="")

        def progress(p) -> bool:
            feasible = "[green]feasible[/]" if p.feasible else "[yellow]not feasible yet[/]"
            bar.update(task, total=p.iterations, completed=min(p.iteration, p.iterations),
                       status=f"J {p.best_objective_deg:.2f}° viol {p.violation:.3g} {feasible}")
            return not stop_requested["flag"]

        result = run_plan(scenario, progress=progress)
        m = result.metrics
        bar.update(task, total=m["iterations"], completed=m["iterations"],
                   status=f"J {m['max_theta_deg']:.2f}° (dense re-check), stopped: {m['stop_reason']}")
    return result


def _fmt_time(value) -> str:
    return "never" if value is None else f"{value * 1000:.1f} ms" if value < 1 else f"{value:.2f} s"


def _blocker_text(b: dict) -> str:
    where = {"bend_limit": f"joint {b['joint']}", "obstacle": f"obstacle {b['obstacle_id']} (link {b['link']})",
             "tank": f"link {b['link']}", "entrance": f"link {b['link']}", "feed": "the base",
             "approach": f"target {b.get('target', -1)}"}.get(b["kind"], "")
    pose = f", pose {b['pose']}" if b.get("pose", -1) >= 0 else ""
    return f"{b['kind']}: {where}{pose}"


def _infeasible_rows(m: dict) -> list[tuple[str, str]]:
    """'blocked by' and 'would be feasible with' rows of an infeasible plan (none when feasible)."""
    if m.get("feasible") or not m.get("blockers"):
        return []
    rows = [("blocked by", "; ".join(_blocker_text(b) for b in m["blockers"]))]
    search = m.get("relaxation")
    if search is not None:
        found = search.get("found")
        if found is None:
            rows.append(("relaxation", f"none found in {search['time_s']:.1f} s "
                                       f"({len(search['tried'])} tried)"))
        else:
            text = (f"{int(found['value'] - found['current'])} more module(s): num_links = {int(found['value'])}"
                    if found["setting"] == "num_links" else f"{found['setting']} = {found['value']:g} (now {found['current']:g})")
            rows.append(("would be feasible with", f"{text} [{found['how']}, {search['time_s']:.1f} s]"))
    return rows


def _print_summary(out: Console, plan: dict, report, out_dir: Path, written: list[str]) -> None:
    m = plan["metrics"]
    theta_max = plan["manipulator"]["theta_max_deg"]
    table = Table(title=f"snakeplan: {plan['scenario']['name']}", show_header=False)
    table.add_column("metric", style="bold")
    table.add_column("value")
    table.add_row("feasible", "[green]yes[/]" if m["feasible"] else f"[red]no[/] ({m.get('reason') or 'see metrics'})")
    for row in _infeasible_rows(m):
        table.add_row(*row)
    table.add_row("max theta vs theta_max", f"{m['max_theta_deg']:.3f} deg / {theta_max:g} deg "
                  f"(margin {theta_max - m['max_theta_deg']:.2f} deg)")
    clearance = m.get("min_clearance")
    table.add_row("min clearance", "no obstacles" if clearance is None else f"{clearance:.4f} {plan['scenario'].get('units', '')}")
    table.add_row("evaluations", f"{m.get('evaluations', 0)} (+{m.get('dense_evaluations', 0)} dense)")
    table.add_row("time to first feasible", _fmt_time(m.get("time_to_first_feasible_s")))
    table.add_row("total time", _fmt_time(m.get("total_time_s")))
    motion = m.get("motion_time_s")
    table.add_row("motion time", "not timed" + (f" ({m['timing_error']})" if m.get("timing_error") else "")
                  if motion is None else f"{motion:.1f} s (time-optimal under the limits)")
    table.add_row("independent verification", "[green]passed[/]" if report.passed else
                  "[red]FAILED[/]: " + "; ".join(c.name for c in report.failed))
    via = plan.get("optimizer", {}).get("via_points") or []
    if sum(via):
        table.add_row("via points", f"{sum(via)} added ({', '.join(f'target {k}: {v}' for k, v in enumerate(via) if v)}): "
                      f"one segment per target could not follow the route; {len(plan['segments'])} segments")
    if m.get("stopped_by_user"):
        table.add_row("note", "stopped by the user (Ctrl-C): the best path so far")
    out.print(table)
    out.print(f"wrote {out_dir}/: " + ", ".join(written))


# --------------------------------------------------------------------------------------
# scenarios


@main.command("scenarios", short_help="List the built-in scenarios, or print one.")
@click.option("--show", "show", metavar="NAME", help="Print the scenario file of a built-in (copy and edit it).")
def scenarios_command(show: Optional[str]) -> None:
    """List the built-in scenarios, or print one with --show NAME."""
    if show is not None:
        try:
            click.echo(builtin_text(show), nl=False)
        except ScenarioError as error:
            raise BadInput(str(error)) from None
        return
    table = Table(title="built-in scenarios")
    for column in ("name", "targets", "theta_max", "obstacles", "description"):
        table.add_column(column)
    for name in builtin_names():
        s = load_scenario(name)
        targets = " -> ".join("(" + ", ".join(f"{v:g}" for v in t) + ")" for t in s.targets.points)
        table.add_row(name, targets, f"{s.manipulator.theta_max_deg:g} deg", str(len(s.obstacles.items)), s.description)
    _out().print(table)
    click.echo("Copy one with: snakeplan scenarios --show NAME > my.toml")


# --------------------------------------------------------------------------------------
# report, verify, export


def _read(plan_file: Path) -> dict:
    from snakeplan.plan_values import PlanValueError, check_plan_values

    try:
        plan = read_plan(plan_file)
        check_plan_values(plan)
        return plan
    except (PlanFileError, PlanValueError) as error:
        raise BadInput(f"{plan_file}: {error}" if isinstance(error, PlanValueError) else str(error)) from None


@main.command("report", short_help="Rebuild the figures and report.html of a plan.")
@click.argument("plan_file", metavar="PLAN.json", type=click.Path(path_type=Path))
@click.option("--out", "out_dir", required=True, type=click.Path(path_type=Path), help="Directory for the figures and report.html.")
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
@_thin_margin_option
def report_command(plan_file: Path, out_dir: Path, quiet: bool, thin_margin: float) -> None:
    """Rebuild the figures, the animation and report.html of a plan (plan.json and
    trajectory.csv in --out are left as they are)."""
    plan = _read(plan_file)
    try:
        with staged_folder(out_dir, keep=PLAN_FILES) as staging:
            try:
                written = sorted(path.name for path in _build_report(plan, staging, _err(), quiet, thin_margin))
            except ValueError as error:
                raise BadInput(f"{plan_file}: {error}") from None
    except OutputError as error:
        raise BadInput(str(error)) from None
    click.echo(f"wrote {len(written)} files into {out_dir}/: " + ", ".join(written))


@main.command("verify", short_help="Re-check a plan independently of the optimiser.")
@click.argument("plan_file", metavar="PLAN.json", type=click.Path(path_type=Path))
@click.option("--substeps", type=click.IntRange(min=1), help="Poses per portion of the dense replay (default: max(10, the plan's)).")
def verify_command(plan_file: Path, substeps: Optional[int]) -> None:
    """Re-check a plan independently of the optimiser: link lengths, joints on the path,
    theta <= theta_max, clearance (all links, poses, obstacles), workspace, entrance crossing,
    feed limit, targets reached. Exits 1 if any check fails."""
    from snakeplan.verify import verify_plan

    plan = _read(plan_file)
    try:
        report = verify_plan(plan, substeps)
    except SizeError as error:
        raise BadInput(f"--{error}") from None
    except (KeyError, TypeError, ValueError, IndexError) as error:
        raise BadInput(f"{plan_file}: cannot be checked: {error}") from None
    table = Table(title=f"verify {plan_file} ({report.num_poses} poses, {report.substeps} per portion)")
    table.add_column("check")
    table.add_column("result")
    table.add_column("detail")
    for check in report.checks:
        table.add_row(check.name, "[green]pass[/]" if check.passed else "[red]FAIL[/]", check.detail)
    _out().print(table)
    if report.passed:
        click.echo("all checks passed")
    else:
        click.echo("FAILED: " + ", ".join(c.name for c in report.failed))
        sys.exit(EXIT_FAILED)


@main.command("export", short_help="Write the timed joint trajectory (CSV or JSON).")
@click.argument("plan_file", metavar="PLAN.json", type=click.Path(path_type=Path))
@click.option("--format", "fmt", type=click.Choice(export_module.FORMATS), default=None,
              help="csv or json (default: the --out suffix; csv on standard output).")
@click.option("--period", type=float, help=f"Sample period in seconds (default {export_module.DEFAULT_PERIOD:g}).")
@click.option("--out", "out_file", type=click.Path(path_type=Path), help="Output file (default: standard output).")
def export_command(plan_file: Path, fmt: Optional[str], period: Optional[float], out_file: Optional[Path]) -> None:
    """Write the timed joint trajectory: time_s, s, s-dot, the module angles and the tip, sampled
    every PERIOD seconds along the time-optimal timing under the plan's limits."""
    if out_file is not None:
        try:
            check_replaceable_file(out_file)
        except OutputError as error:
            raise BadInput(str(error)) from None
        if out_file.exists() and plan_file.exists() and out_file.samefile(plan_file):
            raise BadInput(f"--out {out_file}: is the plan being exported; choose another file")
    plan = _read(plan_file)
    if period is not None and not (math.isfinite(period) and period > 0):
        raise BadInput(f"--period: must be a finite number > 0, got {period}")
    if out_file is not None:
        if out_file.is_dir():
            raise BadInput(f"--out {out_file}: is a directory")
        if not out_file.resolve().parent.is_dir():
            raise BadInput(f"--out {out_file}: the directory does not exist")
        try:
            fmt = export_module.format_for(out_file, fmt)
        except ValueError as error:
            raise BadInput(f"--out {out_file}: {error}") from None
    try:
        traj = export_module.trajectory(plan, period)
    except SizeError as error:
        raise BadInput(f"--{error}") from None
    except ValueError as error:
        raise BadInput(f"{plan_file}: {error}") from None
    text = export_module.trajectory_text(traj, fmt or "csv")
    if out_file is None:
        click.echo(text, nl=False)
        return
    write_text_atomic(out_file, text)
    click.echo(f"wrote {len(traj.time)} rows at {traj.period:g} s ({fmt}) to {out_file}", err=True)


def _register_extensions() -> None:
    from snakeplan.reach.cli_commands import register_commands  # snakeplan coverage / sweep

    register_commands(main)


_register_extensions()

if __name__ == "__main__":  # `python -m snakeplan` (snakeplan.console) also maps faults and signals
    main()
