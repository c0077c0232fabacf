"""The ``snakeplan`` command.

Exit codes: 0 success; 1 infeasible plan or failed verification; 2 bad input (a clean
message naming the file, the field and the problem; nothing is written).
"""
from __future__ import annotations

import math
import signal
import sys
from pathlib import Path
from typing import Optional

import click
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

import snakeplan.export as export_module
from snakeplan.atomic_files import OutputError, staged_folder, write_text_atomic
from snakeplan.plan_io import PlanFileError, read_plan
from snakeplan.scenario import ScenarioError, builtin_names, builtin_text, load_scenario

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2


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


def _build_report(plan: dict, out_dir: Path) -> list[Path]:
    from snakeplan.pipeline import draw_report

    return draw_report(plan, out_dir)


# --------------------------------------------------------------------------------------
# plan


@main.command("plan")
@click.argument("scenario", metavar="SCENARIO|FILE")
@click.option("--out", "out_dir", required=True, type=click.Path(path_type=Path),
              help="Directory for plan.json, trajectory.csv, the figures and report.html.")
@click.option("--seed", type=click.IntRange(min=0), help="Random seed (same seed, same plan, any thread count).")
@click.option("--threads", type=click.IntRange(min=0), help="OpenMP threads (0 = all cores).")
@click.option("--stop", type=click.Choice(["first-feasible", "converged"]),
              help="Stop at the first feasible path, or search on until the best converges (default).")
@click.option("--swarm-size", type=click.IntRange(min=1), help="Particles (overrides the scenario).")
@click.option("--iterations", type=click.IntRange(min=1), help="Iteration budget (overrides the scenario).")
@click.option("--theta-max", "theta_max_deg", type=float, help="Bend limit in degrees (overrides the scenario).")
@click.option("--links", "num_links", type=click.IntRange(min=1), help="Number of modules (overrides the scenario).")
@click.option("--no-report", is_flag=True, help="Skip the figures, the animation and report.html.")
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
def plan_command(scenario: str, out_dir: Path, seed: Optional[int], threads: Optional[int], stop: Optional[str],
                 swarm_size: Optional[int], iterations: Optional[int], theta_max_deg: Optional[float],
                 num_links: Optional[int], no_report: bool, quiet: bool) -> None:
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

    try:
        draw = None if no_report else (lambda plan, folder: _build_report(plan, folder))
        outcome = plan_verify_write(run, out_dir, draw=draw, stopped=lambda: stop_requested["flag"])
    except OutputError as error:
        raise BadInput(str(error)) from None
    plan, report = outcome.plan, outcome.verification
    _print_summary(out, plan, report, out_dir)
    if not (plan["metrics"]["feasible"] and report.passed):
        sys.exit(EXIT_FAILED)


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _plan_with_progress(run_plan, scenario, err: Console, quiet: bool, stop_requested: dict):
    if quiet:
        return run_plan(scenario, progress=lambda p: not stop_requested["flag"])
    columns = (TextColumn("[bold]planning[/]"), BarColumn(bar_width=20), MofNCompleteColumn(), TimeElapsedColumn(),
               TextColumn("{task.fields[status]}"))
    with Progress(*columns, console=err, transient=False) as bar:
        task = bar.add_task("plan", total=None, status="")

        def progress(p) -> bool:
            feasible = "[green]feasible[/]" if p.feasible else "[yellow]not feasible yet[/]"
            bar.update(task, total=p.iterations, completed=min(p.iteration, p.iterations),
                       status=f"J {p.best_objective_deg:.2f}° viol {p.violation:.3g} {feasible}")
            return not stop_requested["flag"]

        result = run_plan(scenario, progress=progress)
        m = result.metrics
        bar.update(task, completed=m["iterations"],
                   status=f"J {m['max_theta_deg']:.2f}° (dense re-check), stopped: {m['stop_reason']}")
    return result


def _fmt_time(value) -> str:
    return "never" if value is None else f"{value * 1000:.1f} ms" if value < 1 else f"{value:.2f} s"


def _print_summary(out: Console, plan: dict, report, out_dir: Path) -> None:
    m = plan["metrics"]
    theta_max = plan["manipulator"]["theta_max_deg"]
    table = Table(title=f"snakeplan: {plan['scenario']['name']}", show_header=False)
    table.add_column("metric", style="bold")
    table.add_column("value")
    table.add_row("feasible", "[green]yes[/]" if m["feasible"] else f"[red]no[/] ({m.get('reason') or 'see metrics'})")
    table.add_row("max theta vs theta_max", f"{m['max_theta_deg']:.3f} deg / {theta_max:g} deg")
    clearance = m.get("min_clearance")
    table.add_row("min clearance", "no obstacles" if clearance is None else f"{clearance:.4f} {plan['scenario'].get('units', '')}")
    table.add_row("evaluations", f"{m.get('evaluations', 0)} (+{m.get('dense_evaluations', 0)} dense)")
    table.add_row("time to first feasible", _fmt_time(m.get("time_to_first_feasible_s")))
    table.add_row("total time", _fmt_time(m.get("total_time_s")))
    table.add_row("independent verification", "[green]passed[/]" if report.passed else
                  "[red]FAILED[/]: " + "; ".join(c.name for c in report.failed))
    if m.get("stopped_by_user"):
        table.add_row("note", "stopped by the user (Ctrl-C): the best path so far")
    out.print(table)
    out.print(f"wrote {out_dir}/: plan.json, trajectory.csv" + ("" if not (out_dir / "report.html").exists()
                                                              else ", figures, motion.gif, report.html"))


# --------------------------------------------------------------------------------------
# scenarios


@main.command("scenarios")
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
    try:
        return read_plan(plan_file)
    except PlanFileError as error:
        raise BadInput(str(error)) from None


@main.command("report")
@click.argument("plan_file", metavar="PLAN.json", type=click.Path(path_type=Path))
@click.option("--out", "out_dir", required=True, type=click.Path(path_type=Path), help="Directory for the figures and report.html.")
def report_command(plan_file: Path, out_dir: Path) -> None:
    """Rebuild the figures, the animation and report.html of a plan."""
    plan = _read(plan_file)
    try:
        with staged_folder(out_dir) as staging:
            try:
                written = _build_report(plan, staging)
            except ValueError as error:
                raise BadInput(f"{plan_file}: {error}") from None
    except OutputError as error:
        raise BadInput(str(error)) from None
    click.echo(f"wrote {len(written)} files into {out_dir}/")


@main.command("verify")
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


@main.command("export")
@click.argument("plan_file", metavar="PLAN.json", type=click.Path(path_type=Path))
@click.option("--format", "fmt", type=click.Choice(export_module.FORMATS), default="csv", show_default=True)
@click.option("--period", type=float, help="Controller period in seconds (default: the plan's).")
@click.option("--out", "out_file", type=click.Path(path_type=Path), help="Output file (default: standard output).")
def export_command(plan_file: Path, fmt: str, period: Optional[float], out_file: Optional[Path]) -> None:
    """Write the controller's joint trajectory: time, s, s-dot, theta_i, phi_i (relative roll)."""
    plan = _read(plan_file)
    if period is not None and not (math.isfinite(period) and period > 0):
        raise BadInput(f"--period: must be a finite number > 0, got {period}")
    try:
        traj = export_module.trajectory(plan, period)
    except ValueError as error:
        raise BadInput(f"{plan_file}: {error}") from None
    text = export_module.trajectory_text(traj, fmt)
    if out_file is None:
        click.echo(text, nl=False)
        return
    if out_file.is_dir():
        raise BadInput(f"--out {out_file}: is a directory")
    if not out_file.resolve().parent.is_dir():
        raise BadInput(f"--out {out_file}: the directory does not exist")
    write_text_atomic(out_file, text)
    click.echo(f"wrote {len(traj.time)} rows at {traj.period:g} s to {out_file}", err=True)


def _register_extensions() -> None:
    from snakeplan.reach.cli_commands import register_commands  # snakeplan coverage / sweep

    register_commands(main)


_register_extensions()

if __name__ == "__main__":
    main()
