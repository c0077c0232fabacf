"""Fails when a module inside python/snakeplan imports a name from the package face
(``snakeplan/__init__``) instead of from the module that defines it. ``from snakeplan import
X`` is allowed only for submodules X (and the compiled ``_core``)."""
from __future__ import annotations

import ast
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "python" / "snakeplan"


def main() -> int:
    submodules = {p.stem for p in PACKAGE.glob("*.py")} | {p.name for p in PACKAGE.iterdir() if p.is_dir()} | {"_core"}
    problems = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if path == PACKAGE / "__init__.py":
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module == "snakeplan" and node.level == 0:
                problems += [f"{path.relative_to(PACKAGE.parent)}:{node.lineno}: from snakeplan import {a.name}"
                             for a in node.names if a.name not in submodules]
            elif isinstance(node, ast.Import):
                problems += [f"{path.relative_to(PACKAGE.parent)}:{node.lineno}: import snakeplan"
                             for a in node.names if a.name == "snakeplan"]
    print("\n".join(problems) or "no module imports the package face")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
