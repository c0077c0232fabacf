"""Finding a scenario: a Scenario itself, a built-in name (the paper's three cases) or a file."""
from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Union

from snakeplan.input_files import InputFileError, read_input_text
from snakeplan.scenario.errors import ScenarioError
from snakeplan.scenario.model import Scenario
from snakeplan.scenario.reader import parse_scenario

BUILTIN_DIR = "builtin_scenarios"


def _builtin_dir():
    return resources.files("snakeplan").joinpath(BUILTIN_DIR)


def builtin_names() -> list[str]:
    return sorted(p.name[:-5] for p in _builtin_dir().iterdir() if p.name.endswith(".toml"))


def builtin_text(name: str) -> str:
    if name not in builtin_names():
        raise ScenarioError(name, [("", f"no built-in scenario '{name}' (built-ins: {', '.join(builtin_names())})")])
    return _builtin_dir().joinpath(f"{name}.toml").read_text(encoding="utf-8")


def load_scenario(source: Union[Scenario, str, Path]) -> Scenario:
    """A Scenario from itself, a built-in name (``paper-5.1``) or a TOML file path."""
    if isinstance(source, Scenario):
        return source
    text = str(source)
    if not isinstance(source, Path) and text in builtin_names():
        return parse_scenario(builtin_text(text), f"{text} (built-in)", base_dir=None)
    path = Path(source)
    if not path.exists():
        raise ScenarioError(text, [("", f"no such file or built-in scenario (built-ins: {', '.join(builtin_names())})")])
    try:
        content = read_input_text(path)  # a regular file only (not a FIFO or /dev/zero), bounded
    except InputFileError as error:
        raise ScenarioError(text, [("", str(error))]) from None
    return parse_scenario(content, text, base_dir=path.resolve().parent)
