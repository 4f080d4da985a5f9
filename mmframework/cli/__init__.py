"""The `mmf` command line: a thin layer over the library. Command modules stay light; heavy imports
happen inside the command functions, so `mmf --help` never loads torch."""

from __future__ import annotations

import sys

# typer vendors its own click: catch typer's Abort/Exit and its ClickException, not the click package's.
from typer import Abort, Exit
from typer._click import ClickException

from mmframework.errors import MmfError

# Each module registers its commands on import; they import nothing heavy at module level.
from . import basics, dataset, experiment, logs, model, runtime, serve, suggest, tree  # noqa: F401
from .app import OPTIONS, app


def main(argv: list[str] | None = None) -> int:
    """Run `mmf`; MmfError becomes one line on stderr and exit code 1 (``--traceback`` shows the trace)."""
    args = sys.argv[1:] if argv is None else argv
    try:
        # Outside standalone mode click returns the code of ctx.exit(code) / typer.Exit instead of raising.
        code = app(args=args, prog_name="mmf", standalone_mode=False)
        if isinstance(code, int):
            return code
    except MmfError as exc:
        if OPTIONS.traceback or "--traceback" in args:
            raise
        print(f"error: {exc}", file=sys.stderr)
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
        print("interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
