"""Finding a scenario: a Scenario itself, a built-in name (the paper's three cases) or a file."""
from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Union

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
    if path.is_dir():
        raise ScenarioError(text, [("", "is a directory, not a scenario file")])
    try:
        raw = path.read_bytes()
    except OSError as error:
        raise ScenarioError(text, [("", f"cannot be read: {error.strerror}")]) from None
    try:
        content = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ScenarioError(text, [("", f"is not UTF-8 text (byte {error.start})")]) from None
    return parse_scenario(content, text, base_dir=path.resolve().parent)
