"""The ``snakeplan coverage`` and ``snakeplan sweep`` commands (registered in snakeplan.cli).

Exit codes: 0 when every plan ran (unreached targets are results), 1 when some plan ended in
a planner error, 2 on bad input."""
from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Callable, TypeVar

import click
from rich.console import Console
from rich.table import Table

from snakeplan.reach.grid import SURFACE_GROUPS, SURFACES
from snakeplan.reach.waves import WaveOptions
from snakeplan.reach.ranges import parse_range

T = TypeVar("T")
SURFACE_HELP = f"{', '.join(SURFACE_GROUPS)} or surface names ({', '.join(SURFACES[1:5])}), comma-separated"


def _execution_options(command):
    options = [
        click.option("--seed", type=int, default=None, help="Base seed (default: the scenario's); each target's seed derives from it and the target's coordinates."),
        click.option("--workers", type=click.IntRange(min=1), default=None, help="Local worker processes (default: all cores); each plans with one thread."),
        click.option("--scheduler", metavar="ADDRESS", default=None, help="Run on the Dask distributed cluster at ADDRESS (e.g. tcp://10.0.0.5:8786) instead of local processes."),
        click.option("--swarm-size", type=click.IntRange(min=1), default=None, help="Override the scenario's planner.swarm_size."),
        click.option("--iterations", type=click.IntRange(min=1), default=None, help="Override the scenario's planner.iterations."),
        click.option("--stop", type=click.Choice(["converged", "first-feasible"]), default=None, help="first-feasible (default): a target is reached by its first feasible path (densely re-checked); converged: refine each reached target's path."),
        click.option("--warm/--cold", default=True, show_default=True, help="warm: plan in waves growing from reached cells, each target seeded with its solved neighbours' paths (and, in a sweep, with the nearest design's); cold: every target from scratch."),
        click.option("--cold-retry", is_flag=True, help="With --warm: plan every target a seeded or capped run missed once more exactly as --cold plans it (a final wave), so the result reaches every target a cold one reaches; the misses then cost their full budget once more."),
        click.option("--certify/--no-certify", default=True, show_default=True, help="Skip targets a cheap certificate proves unreachable (beyond the feed; no chain bending at most theta_max per joint ends there, or none below the ceiling; the tip outside the interior or in an obstacle envelope); they are reported as certified."),
        click.option("--verify/--no-verify", default=True, show_default=True, help="Count a plan as reaching its target only if `snakeplan verify`'s independent re-check of the path (every pose against the limits, obstacles, workspace, entrance and feed; not the timed commands) also passes it (about 0.012 s per reached target)."),
        click.option("--quiet", "-q", is_flag=True, help="No progress bar (as for plan and report)."),
        click.option("--progress/--no-progress", default=True, hidden=True, help="Old spelling: --no-progress is --quiet."),
        click.option("--out", type=click.Path(file_okay=False, path_type=Path), required=True, help="Output directory; rerunning into it resumes from the results already there."),
    ]
    for option in reversed(options):
        command = option(command)
    return command


def _run(execution: dict[str, Any], call: Callable[..., T]) -> T:
    """``call(**options)`` with the ``_execution_options`` as coverage() and sweep() take them;
    bad input exits 2, an interruption 130 (the plans finished so far stay in --out)."""
    e = execution
    try:
        return call(seed=e["seed"], swarm_size=e["swarm_size"], iterations=e["iterations"], stop=e["stop"],
                    verify=e["verify"], workers=e["workers"], scheduler=e["scheduler"], out=e["out"],
                    progress=e["progress"] and not e["quiet"],
                    wave_options=WaveOptions(warm=e["warm"], certify=e["certify"], retry_cold=e["cold_retry"]))
    except ValueError as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(2)
    except KeyboardInterrupt:
        click.echo(f"interrupted: the plans finished so far are kept in {e['out']}; run the same command again to "
                   "resume", err=True)
        sys.exit(130)


@click.command("coverage", short_help="Share of the tank's surfaces the arm reaches (a grid).")
@click.argument("scenario")
@click.option("--grid", "spacing", type=float, default=5.0, show_default=True, help="Grid spacing (scenario units): one target per cell of this side.")
@click.option("--surface", default="floor", show_default=True, help=SURFACE_HELP)
@click.option("--standoff", type=float, default=0.0, show_default=True, help="Targets this far inside the surfaces.")
@click.option("--approach", type=click.Choice(["free", "normal"]), default="free", show_default=True,
              help="normal: the tip arrives along each surface's normal, travelling into it, within 5 deg.")
@click.option("--links", "num_links", type=click.IntRange(min=1), default=None, help="Override manipulator.num_links.")
@click.option("--length", "link_length", type=float, default=None, help="Override manipulator.link_length.")
@click.option("--theta-max", "theta_max_deg", type=float, default=None, help="Override manipulator.theta_max_deg.")
@_execution_options
def coverage_command(scenario, spacing, surface, standoff, approach, num_links, link_length, theta_max_deg,
                     **execution):
    """Plan to every grid target on the tank's surfaces (SCENARIO: a built-in name or a TOML
    file); write coverage.json, coverage.csv and coverage_map.png into --out."""
    from snakeplan.reach.api import coverage, prepare_scenario

    def run(**options):
        base = prepare_scenario(scenario)
        given = {"num_links": num_links or None, "link_length": link_length, "theta_max_deg": theta_max_deg}
        design = base.with_overrides(**{k: v for k, v in given.items() if v is not None}).manipulator
        return base, design, coverage(base, spacing=spacing, surface=surface, standoff=standoff, design=design,
                                      approach=approach, **options)

    base, design, result = _run(execution, run)
    out = execution["out"]
    table = Table(title=f"coverage of {base.name} ({design.num_links} x {design.link_length:g}, "
                        f"theta_max {design.theta_max_deg:g} deg, grid {spacing:g})")
    for column in ("surface", "cells", "targets", "reached", "certified", "not found", "share of targets",
                   "share of surface", "errors"):
        table.add_column(column, justify="left" if column == "surface" else "right")
    for name, row in result.summary.items():
        table.add_row(name, str(row["cells"]), str(row["targets"]), str(row["reached"]), str(row["certified"]),
                      str(row["not_found"]), f"{100 * row['share_of_targets']:.1f} %",
                      f"{100 * row['share_of_surface']:.1f} %", str(row["errors"]))
    console = Console(highlight=False, soft_wrap=True, markup=False)
    console.print(table)
    console.print(f"wrote {out / 'coverage.json'}, {out / 'coverage.csv'}, {out / 'coverage_map.png'}")
    if result.summary["total"]["errors"]:
        click.echo(f"{result.summary['total']['errors']} plans ended in an error (see the reason column of "
                   "coverage.csv)", err=True)
        sys.exit(1)


@click.command("sweep", short_help="Reach of every design; the smallest reaching all.")
@click.argument("scenario")
@click.option("--links", default="12:16", show_default=True, help="Module counts: start:stop[:step] (inclusive), values or a comma-separated mix.")
@click.option("--length", "lengths", default="5:9:1", show_default=True, help="Link lengths: start:stop[:step] (inclusive).")
@click.option("--theta-max", "thetas", default="30:60:5", show_default=True, help="Bend limits in degrees: start:stop[:step] (inclusive).")
@click.option("--grid", "spacing", type=float, default=None, help="Plan to a coverage grid of this spacing instead of the scenario's targets.")
@click.option("--surface", default="floor", show_default=True, help=f"With --grid: {SURFACE_HELP}")
@click.option("--standoff", type=float, default=0.0, show_default=True, help="With --grid: targets this far inside the surfaces.")
@_execution_options
def sweep_command(scenario, links, lengths, thetas, spacing, surface, standoff, **execution):
    """For every design (links x link length x theta_max), the share of SCENARIO's targets (or
    of a --grid) reached, and the smallest design reaching all; writes sweep.json, sweep.csv,
    sweep_plans.csv and sweep_map.png into --out."""
    from snakeplan.reach.design_sweep import sweep

    result = _run(execution, lambda **options: sweep(
        scenario, links=parse_range(links, int, "--links"), link_lengths=parse_range(lengths, float, "--length"),
        theta_max_deg=parse_range(thetas, float, "--theta-max"), spacing=spacing, surface=surface, standoff=standoff,
        **options))
    out = execution["out"]
    count = len(result.targets)
    table = Table(title=f"sweep of {result.metadata['scenario']['name']}: {count} target{'s' if count != 1 else ''} "
                        "per design")
    for column in ("links", "link length", "arm", "theta_max", "reached", "share", "median max theta"):
        table.add_column(column, justify="right")
    for row in result.designs:
        table.add_row(str(row["num_links"]), f"{row['link_length']:g}", f"{row['arm_length']:g}",
                      f"{row['theta_max_deg']:g}", f"{row['reached']}/{row['targets']}", f"{100 * row['share']:.0f} %",
                      "-" if row["median_max_theta_deg"] != row["median_max_theta_deg"] else f"{row['median_max_theta_deg']:.1f}")
    console = Console(highlight=False, soft_wrap=True, markup=False)
    console.print(table)
    best = result.smallest
    console.print("smallest design reaching every target: " + (
        f"{best.num_links} modules x {best.link_length:g} (arm {best.arm_length:g}), theta_max {best.theta_max_deg:g} deg"
        if best else "none of these designs reaches every target"))
    console.print(f"wrote {out / 'sweep.json'}, {out / 'sweep.csv'}, {out / 'sweep_plans.csv'}, {out / 'sweep_map.png'}")
    errors = int(result.designs["errors"].sum())
    if errors:
        click.echo(f"{errors} plans ended in an error (see the reason column of sweep_plans.csv)", err=True)
        sys.exit(1)


def register_commands(group: click.Group) -> None:
    """Adds ``coverage`` and ``sweep`` to the ``snakeplan`` command group."""
    group.add_command(coverage_command)
    group.add_command(sweep_command)
