"""The names of the files ``snakeplan plan`` and ``snakeplan report`` write into --out (no
imports, so the CLI knows them without loading matplotlib). A test keeps REPORT_FILES equal to
what snakeplan.report.builder writes."""
from __future__ import annotations

PLAN_FILES = ("plan.json", "trajectory.csv")
REPORT_FILES = ("scene.png", "bending_angles.png", "rotation_angles.png", "base_motion.png", "timed_commands.png",
                "convergence.png", "motion.gif", "report.html")
