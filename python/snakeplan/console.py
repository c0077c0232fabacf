"""The ``snakeplan`` console entry point (also ``python -m snakeplan``): runs the click group
and turns every way a run can end into a documented exit code and one clean line on stderr.

  0 success; 1 infeasible plan or a failed check; 2 bad input (the option or field named);
  3 the output could not be written (disk full, read-only, permission: the path and the cause);
  130 interrupted (Ctrl-C, SIGINT); 128 + N for another signal N (SIGTERM 143, SIGHUP 129).

SIGTERM and SIGHUP raise ``Terminated`` in the main thread, so the same cleanup that runs on an
error (staging folders removed, nothing partial left in or beside --out) runs on a signal.
"""

import sys  # only what the interpreter has already loaded: see main()

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_WRITE_FAILED, EXIT_INTERRUPTED = 0, 1, 2, 3, 130
CAUGHT_SIGNALS = ("SIGTERM", "SIGHUP")


class Terminated(BaseException):
    """A termination signal, raised where the main thread is, so cleanup runs."""

    def __init__(self, signum: int) -> None:
        import signal

        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def _raise_terminated(signum, frame) -> None:
    raise Terminated(signum)


def fault_message(error: OSError) -> str:
    """One line for a disk or permission fault: the path, the cause and the errno name."""
    import errno

    name = errno.errorcode.get(error.errno or 0, "")
    where = error.filename or "the output"
    return f"cannot write {where}: {error.strerror or error}" + (f" ({name})" if name else "")


def run(argv: list[str] | None = None) -> int:
    """Runs the command line; returns the exit code (``main`` exits with it)."""
    import signal
    import warnings

    previous = {}
    for name in CAUGHT_SIGNALS:
        number = getattr(signal, name, None)
        if number is not None:
            previous[number] = signal.signal(number, _raise_terminated)
    try:
        import click

        from snakeplan.cli import main as group

        try:
            with warnings.catch_warnings():  # numeric warnings are for developers: results carry the reasons
                warnings.simplefilter("ignore", RuntimeWarning)
                group.main(args=list(argv) if argv is not None else None, prog_name="snakeplan",
                           standalone_mode=False)
            return EXIT_OK
        except click.exceptions.Exit as done:
            return done.exit_code
        except click.exceptions.Abort:
            print("interrupted", file=sys.stderr)
            return EXIT_INTERRUPTED
        except click.ClickException as error:
            error.show()
            return error.exit_code
    except SystemExit as done:
        return done.code if isinstance(done.code, int) else (0 if done.code is None else EXIT_FAILED)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Terminated as stop:
        print(f"stopped by {stop}", file=sys.stderr)
        return 128 + stop.signum
    except MemoryError:
        print("error: out of memory (choose a smaller request)", file=sys.stderr)
        return EXIT_WRITE_FAILED
    except OSError as error:
        print(f"error: {fault_message(error)}", file=sys.stderr)
        return EXIT_WRITE_FAILED
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


def exit_code() -> int:
    """Runs the command line and returns its exit code, a Ctrl-C at any moment included. Everything
    is imported inside ``run`` (this module loads nothing the interpreter has not, and
    ``snakeplan/__init__`` loads nothing), so a Ctrl-C during start-up lands inside the handlers
    below: 130, no traceback."""
    try:
        code = run()
    except KeyboardInterrupt:  # a Ctrl-C outside run's handlers (start-up): still 130, one line
        print("interrupted", file=sys.stderr)
        code = EXIT_INTERRUPTED
    except Terminated as stop:
        code = 128 + stop.signum
    try:
        import signal

        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C while exiting changes nothing
    except KeyboardInterrupt:
        code = EXIT_INTERRUPTED
    return code


def leave(code: int) -> None:
    """Exits with ``code``. An interrupt leaves through ``os._exit`` once stdio is flushed: under
    ``python -m``, CPython exits by re-raising SIGINT (status -2, not 130) whenever a
    KeyboardInterrupt once escaped a string run by ``exec`` (dataclasses and namedtuples make
    those), even though it was caught; cleanup has already run by then."""
    if code != EXIT_INTERRUPTED:
        sys.exit(code)
    import os

    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    os._exit(code)


def main() -> None:
    """The ``snakeplan`` console script (``python -m snakeplan`` runs the same)."""
    leave(exit_code())
