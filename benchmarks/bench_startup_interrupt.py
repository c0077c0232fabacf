"""How a Ctrl-C during start-up ends: SIGINT at a uniform random moment in the first 80 ms of
``COMMAND --help``, repeated TRIALS times; prints how many runs ended each way (status, whether
a traceback was printed and its last frame). See docs/performance.md, "Ctrl-C during interpreter
start-up".

    PYTHONPATH=python python benchmarks/bench_startup_interrupt.py TRIALS COMMAND...
    e.g. ... 150 /path/to/venv/bin/snakeplan      or      ... 120 python -m snakeplan
"""
from __future__ import annotations

import collections
import random
import signal
import subprocess
import sys
import time


def ending(returncode: int, stderr: str) -> str:
    if "Traceback" not in stderr:
        return f"no traceback, status {returncode}: {stderr.strip()[:40]!r}"
    frames = [line.strip() for line in stderr.splitlines() if line.strip().startswith("File")]
    fatal = "Fatal Python error" in stderr
    return f"{'FATAL ' if fatal else ''}traceback, status {returncode}, last frame {frames[-1][:90] if frames else '?'}"


def main() -> None:
    trials, command = int(sys.argv[1]), sys.argv[2:]
    rng = random.Random(1)
    endings: collections.Counter[str] = collections.Counter()
    for _ in range(trials):
        process = subprocess.Popen([*command, "--help"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        time.sleep(rng.uniform(0.0, 0.08))
        process.send_signal(signal.SIGINT)
        _, stderr = process.communicate()
        endings["finished before the signal" if process.returncode == 0 else ending(process.returncode, stderr)] += 1
    for name, count in endings.most_common():
        print(f"{count:5d}  {name}")


if __name__ == "__main__":
    main()
