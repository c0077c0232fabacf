"""Lines of the Python package, per subpackage (or per module): all lines, as ``wc -l`` counts
them, and code lines (no blank lines, comments or docstrings; tokenize + ast).

    python scripts/count_code_lines.py                  # the working tree's tracked files
    python scripts/count_code_lines.py --rev main~40    # at a commit (read with git show)
    python scripts/count_code_lines.py --modules        # one row per module

A docstring is the first statement of a module, class or function when it is a string; every
line of it is left out. A line counts as code when a token other than a comment, a newline or
an indent starts or runs over it (a multi-line string that is not a docstring counts whole).
"""
from __future__ import annotations

import argparse
import ast
import io
import subprocess
import sys
import tokenize
from collections import defaultdict

PACKAGE = "python/snakeplan"
NOT_CODE = {tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE, tokenize.INDENT, tokenize.DEDENT,
            tokenize.ENCODING, tokenize.ENDMARKER}


def docstring_lines(tree: ast.AST) -> set[int]:
    lines: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)) and node.body:
            first = node.body[0]
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) and isinstance(first.value.value, str):
                lines.update(range(first.lineno, first.end_lineno + 1))
    return lines


def code_lines(source: str) -> int:
    """The lines holding code: not blank, not only a comment, not in a docstring."""
    skip = docstring_lines(ast.parse(source))
    lines: set[int] = set()
    for token in tokenize.generate_tokens(io.StringIO(source).readline):
        if token.type not in NOT_CODE:
            lines.update(range(token.start[0], token.end[0] + 1))
    return len(lines - skip)


def git(*args: str) -> str:
    return subprocess.run(["git", *args], check=True, capture_output=True, text=True).stdout


def package_files(rev: str | None) -> dict[str, str]:
    """path -> text of the package's tracked .py files (at ``rev``, or in the working tree)."""
    if rev is None:
        paths = git("ls-files", f"{PACKAGE}/*.py").split()
        return {path: open(path, encoding="utf-8").read() for path in paths}
    paths = [p for p in git("ls-tree", "-r", "--name-only", rev, f"{PACKAGE}/").split() if p.endswith(".py")]
    return {path: git("show", f"{rev}:{path}") for path in paths}


def group_of(path: str, modules: bool) -> str:
    inner = path[len(PACKAGE) + 1:]
    if modules:
        return inner
    return inner.split("/")[0] + "/" if "/" in inner else "(top-level modules)"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rev", help="count at this git revision instead of the working tree")
    parser.add_argument("--modules", action="store_true", help="one row per module")
    args = parser.parse_args(argv)
    totals: dict[str, list[int]] = defaultdict(lambda: [0, 0, 0])
    for path, text in sorted(package_files(args.rev).items()):
        row = totals[group_of(path, args.modules)]
        row[0] += 1
        row[1] += len(text.splitlines())
        row[2] += code_lines(text)
    width = max([len(name) for name in totals] + [5])
    print(f"{'group':<{width}}  files  lines   code")
    for name, (files, lines, code) in sorted(totals.items()):
        print(f"{name:<{width}}  {files:>5}  {lines:>5}  {code:>5}")
    files, lines, code = (sum(row[k] for row in totals.values()) for k in range(3))
    print(f"{'total':<{width}}  {files:>5}  {lines:>5}  {code:>5}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
