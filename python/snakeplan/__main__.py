"""``python -m snakeplan``: the ``snakeplan`` command."""
from snakeplan.console import main

main()
