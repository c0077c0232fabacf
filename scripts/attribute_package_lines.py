"""Which issue last changed each code line of the Python package (the evidence table of
docs/package_size.md): ``git blame`` gives each line's commit, the first commit on HEAD's
first-parent line that contains it is where it landed, and that landing commit's subject (or,
for the unlabelled ones, the table below) names the issue. Code lines as in count_code_lines.py.

    python scripts/attribute_package_lines.py [--modules]

A line counts for the issue that last touched it: an old line that a later issue edited counts
for that issue, and a line that issue 10 moved into a new home counts for issue 10.
"""
from __future__ import annotations

import argparse
import ast
import io
import re
import subprocess
import sys
import tokenize
from collections import defaultdict

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from count_code_lines import NOT_CODE, PACKAGE, docstring_lines, group_of  # noqa: E402

FILED_AT = "109dcc7"  # the last commit before issue 10's work: 5,580 package lines + the 283-line hand-written stub
# landing commits whose subject names no issue: the issue whose work they are (from their subjects)
UNLABELLED = {
    "450b32f": 10, "7b29e6e": 10, "6b93fc1": 10, "f9c2ee4": 10, "6ca981c": 10, "7536fe0": 10, "3a5317c": 10,
    "4ea6f2e": 10, "f79a296": 10, "70aa5e6": 10, "90a8117": 10, "c486c20": 10, "d21936b": 10, "121eb40": 10,
    "0c02db5": 10, "61659a3": 10, "66172f6": 10, "f6c53f7": 10,
    "ad10183": 16,
    "d2b003e": 13, "bba5f94": 13, "2093930": 13, "6b6cfa0": 13, "b9d37e8": 13,
    "f2ea47d": 11, "94225c5": 11, "c595506": 11, "48b918a": 11, "fece4ec": 11, "136a212": 11, "74dd371": 11,
    "a8154f2": 15,
    "680278c": 12,
    "974ec7d": 14, "38a1465": 14, "dd6af0c": 14, "d64a0d8": 14, "8048724": 14, "9b5ddfd": 14, "a6fdff5": 14,
    "5e3a877": 14, "6660a44": 14, "c9c7583": 14,
    "2ee75a6": 12, "3597257": 12, "7fb78ac": 11, "782801a": 14,
}
BRANCHES = {"i10": 10, "i11": 11, "i12": 12, "i13": 13, "i14": 14, "i15": 15, "i16": 16}


def git(*args: str) -> str:
    return subprocess.run(["git", *args], check=True, capture_output=True, text=True).stdout


def landing_issues() -> dict[str, str]:
    """commit -> the label of the first-parent commit it landed with."""
    labels: dict[str, str] = {}
    for commit in git("rev-list", FILED_AT).split():
        labels[commit] = "<=5.9k"
    previous = git("rev-parse", FILED_AT).strip()
    for landing in git("rev-list", "--first-parent", "--reverse", f"{FILED_AT}..HEAD").split():
        subject = git("log", "-1", "--format=%s", landing)
        match = re.search(r"[Ii]ssues? (\d+)", subject) or re.search(r"Merge (i\d\d)", subject)
        short = landing[:7]
        if short in UNLABELLED:
            label = str(UNLABELLED[short])
        elif match:
            label = str(BRANCHES.get(match.group(1), match.group(1)))
        else:
            label = "?"
        for commit in git("rev-list", landing, f"^{previous}").split():
            labels.setdefault(commit, label)
        previous = landing
    return labels


def code_line_numbers(source: str) -> set[int]:
    skip = docstring_lines(ast.parse(source))
    lines: set[int] = set()
    for token in tokenize.generate_tokens(io.StringIO(source).readline):
        if token.type not in NOT_CODE:
            lines.update(range(token.start[0], token.end[0] + 1))
    return lines - skip


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--modules", action="store_true", help="one row per module")
    args = parser.parse_args(argv)
    labels = landing_issues()
    table: dict[str, dict[str, int]] = defaultdict(lambda: defaultdict(int))
    for path in git("ls-files", f"{PACKAGE}/*.py").split():
        source = git("show", f"HEAD:{path}")
        wanted = code_line_numbers(source)
        line_commit: dict[int, str] = {}
        for header in re.finditer(r"^([0-9a-f]{40}) \d+ (\d+)", git("blame", "--porcelain", "-w", "-M", "-C", "-C", "HEAD", "--", path), re.M):
            line_commit[int(header.group(2))] = header.group(1)
        for line in wanted:
            table[group_of(path, args.modules)][labels.get(line_commit.get(line, ""), "?")] += 1
    columns = ["<=5.9k", "10", "11", "12", "13", "14", "15", "16", "?"]
    width = max(len(name) for name in table)
    print(f"{'group':<{width}}  " + "  ".join(f"{c:>6}" for c in columns) + "   total")
    for name in sorted(table):
        row = table[name]
        print(f"{name:<{width}}  " + "  ".join(f"{row.get(c, 0):>6}" for c in columns) + f"  {sum(row.values()):>6}")
    total = {c: sum(row.get(c, 0) for row in table.values()) for c in columns}
    print(f"{'total':<{width}}  " + "  ".join(f"{total[c]:>6}" for c in columns) + f"  {sum(total.values()):>6}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
