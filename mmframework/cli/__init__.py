"""The `mmf` command line: a thin layer over the library. Command modules stay light; heavy imports
happen inside the command functions, so `mmf --help` never loads torch."""

from __future__ import annotations

import os
import sys

# typer vendors its own click (from 0.26.0, the floor in pyproject.toml): catch typer's Abort/Exit and its
# ClickException, not the click package's. typer exports no ClickException of its own.
from typer import Abort, Exit
from typer._click import ClickException

from mmframework.errors import MmfError, quote, shorten
from mmframework.text import argument_problem

# Each module registers its commands on import; they import nothing heavy at module level.
from . import (  # noqa: F401
    basics,
    dataset,
    experiment,
    live,
    logs,
    model,
    plan,
    runtime,
    send,
    serve,
    suggest,
    tree,
)
from .app import OPTIONS, app
from .progress import close_bars

MESSAGE_LIMIT = 4000
BLAS_THREADS = "OPENBLAS_NUM_THREADS"


def keep_cores_for_torch() -> None:
    """One OpenBLAS thread for numpy, unless the environment sets a number of its own.

    OpenBLAS, numpy's BLAS, keeps its worker threads spinning for a while after each product. On a vehicle's two
    cores such a thread takes one from torch's threads, and the manager's decision runs about 1.5 times longer
    (``docs/benchmarks.md``). `mmf` takes no numpy product at run time, but a plugin's world or behaviours may.
    OpenBLAS reads the variable when numpy is first imported, which `mmf` does only inside a command. An empty
    value or 0, which OpenBLAS reads as "every core", counts as unset.
    """
    if os.environ.get(BLAS_THREADS, "").strip() in ("", "0"):
        os.environ[BLAS_THREADS] = "1"


def main(argv: list[str] | None = None) -> int:
    """Run `mmf`; any error becomes one line on stderr and exit code 1 (``--traceback`` shows the trace)."""
    keep_cores_for_torch()
    args = sys.argv[1:] if argv is None else argv
    for number, argument in enumerate(args, start=1):
        # Text enters here: an undecodable byte would fail much later, in a tokenizer or a file write.
        problem = argument_problem(argument)
        if problem is not None:
            print(f"error: argument {number} ({quote(argument, 60)}) {problem}", file=sys.stderr)
            return 1
    try:
        # Outside standalone mode click returns the code of ctx.exit(code) / typer.Exit instead of raising.
        code = app(args=args, prog_name="mmf", standalone_mode=False)
        if isinstance(code, int):
            return code
    except MmfError as exc:
        if OPTIONS.traceback or "--traceback" in args:
            raise
        close_bars()
        # A net under the 200-character quotes (errors.quote): no message floods the terminal.
        print(f"error: {shorten(str(exc), MESSAGE_LIMIT)}", file=sys.stderr)
        return 1
    except Abort:
        print("aborted", file=sys.stderr)
        return 130
    except Exit as exc:
        return int(exc.exit_code)
    except ClickException as exc:
        exc.show()
        return exc.exit_code
    except KeyboardInterrupt:
        close_bars()
        print("interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # any other failure is still one line, not a traceback (a bug to report)
        if OPTIONS.traceback or "--traceback" in args:
            raise
        close_bars()
        print(f"error: {unexpected_message(exc)}", file=sys.stderr)
        return 1
    return 0


def unexpected_message(exc: BaseException) -> str:
    """One line for an exception that is not an MmfError: its kind, its words cut short, and where to look."""
    if isinstance(exc, OSError) and exc.strerror:
        where = f"{exc.filename}: " if exc.filename else ""
        return f"{where}{exc.strerror}"
    words = " ".join(str(exc).split()) or "no message"
    return f"{type(exc).__name__}: {shorten(words)} (an unexpected failure: rerun with --traceback to see where)"


if __name__ == "__main__":
    raise SystemExit(main())
