"""Where a plan comes from: the snakeplan version, the date, the scenario source and the command
line. Stored in plan.json as the ``run`` section and shown at the top of report.html."""
from __future__ import annotations

import datetime
import shlex
import sys
from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence


def snakeplan_version() -> str:
    try:
        from importlib.metadata import PackageNotFoundError, version

        return version("snakeplan")
    except (ImportError, PackageNotFoundError):
        pass
    try:
        from snakeplan._core import __version__

        return str(__version__)
    except ImportError:  # pragma: no cover - the extension is always built with the package
        return "unknown"


@dataclass(frozen=True)
class RunInfo:
    version: str = "unknown"
    created: str = ""  # ISO 8601, UTC
    scenario_source: str = ""  # built-in name or file path
    command: str = ""

    def run_section(self) -> dict[str, str]:
        """The ``run`` section of plan.json (version and source have their own fields)."""
        return {"created": self.created, "command": self.command}

    @staticmethod
    def from_plan(plan: Mapping[str, Any]) -> "RunInfo":
        """From plan.json: ``snakeplan_version``, ``scenario.source`` and the ``run`` section
        (``created``, ``command``); what is missing stays empty."""
        run = plan.get("run") if isinstance(plan.get("run"), Mapping) else {}
        scenario = plan.get("scenario") if isinstance(plan.get("scenario"), Mapping) else {}
        return RunInfo(version=str(plan.get("snakeplan_version") or "unknown"), created=str(run.get("created") or ""),
                       scenario_source=str(scenario.get("source") or ""), command=str(run.get("command") or ""))


def now_utc() -> str:
    return datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat()


def current_run(scenario_source: str, argv: Optional[Sequence[str]] = None) -> RunInfo:
    """This process: the version, now, the scenario source and the command as typed."""
    args = list(sys.argv if argv is None else argv)
    if args:
        args[0] = "snakeplan"
    return RunInfo(snakeplan_version(), now_utc(), scenario_source, shlex.join(args))
