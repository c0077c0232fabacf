"""The optimiser's convergence: best objective J (the largest bending angle) and the
constraint violation of the best particle per iteration."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from snakeplan import figure_style as style
from snakeplan.figure_output import new_figure
from snakeplan.plan_view import PlanView


def make_convergence_figure(view: PlanView) -> Figure:
    figure = new_figure(9.0, 5.6, layout="constrained")
    top, bottom = figure.subplots(2, 1, sharex=True)
    best, violation = view.best_objective_deg, view.violation
    if best.size == 0 and violation.size == 0:
        for ax in (top, bottom):
            ax.text(0.5, 0.5, "no optimiser history in this plan", ha="center", va="center",
                    transform=ax.transAxes, fontsize=11, color="0.4")
            ax.set_xticks([])
            ax.set_yticks([])
    if best.size:
        (line,) = top.plot(np.arange(best.size), best, color="tab:blue", lw=1.8, marker=".", ms=4,
                           label="best J = max θ")
        line.set_gid("best-objective")
        top.axhline(view.theta_max_deg, color=style.LIMIT_COLOR, ls="--", lw=1.3,
                    label=f"θmax = {view.theta_max_deg:g}°")
        top.legend(loc="upper right", fontsize=9)
    top.set_ylabel("best J [deg]")
    if violation.size:
        iterations = np.arange(violation.size)
        positive = violation > 0
        if np.any(positive):
            (line,) = bottom.semilogy(iterations[positive], violation[positive], color="tab:purple", lw=1.6,
                                      marker=".", ms=4, label="violation of the best (> 0)")
            line.set_gid("violation")
        else:
            bottom.text(0.5, 0.5, "violation 0 at every iteration", ha="center", va="center",
                        transform=bottom.transAxes, fontsize=11, color="0.4")
        feasible = np.flatnonzero(~positive)
        if feasible.size:
            first = int(feasible[0])
            for ax in (top, bottom):
                ax.axvline(first, color="tab:green", lw=1.2, ls=":")
            bottom.plot([], [], color="tab:green", ls=":", label=f"first feasible: iteration {first}")
        else:
            bottom.plot([], [], " ", label="never feasible")
        bottom.legend(loc="upper right", fontsize=9)
    bottom.set_ylabel("violation (log)" if bottom.get_yscale() == "log" else "violation")
    bottom.set_xlabel("iteration")
    for ax in (top, bottom):
        ax.grid(True, lw=0.4, alpha=0.6, which="both")
    figure.suptitle(f"{view.name}: convergence")
    return figure
