"""``python -m snakeplan``: the ``snakeplan`` command."""
try:
    from snakeplan.console import main
except KeyboardInterrupt:  # Ctrl-C while the interpreter loads the entry point: 130, no traceback
    raise SystemExit(130) from None

main()
