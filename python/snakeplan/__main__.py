"""``python -m snakeplan``: the ``snakeplan`` command."""
try:
    from snakeplan.console import main
except KeyboardInterrupt:  # Ctrl-C while the interpreter loads the entry point: 130, no traceback
    import os
    import sys

    print("interrupted", file=sys.stderr)
    sys.stderr.flush()
    os._exit(130)  # not SystemExit: see snakeplan.console.leave

main()
