"""Progress bars on stderr for `mmf train` and `mmf evaluate`, drawn by tqdm.

tqdm keeps one line on a terminal and shows the rate and the elapsed time. When stderr is not a terminal
(a log file, CI), a bar writes at most one line a minute instead of one per step. tqdm is imported when a
bar first draws, so `mmf --help` never loads it.
"""

from __future__ import annotations

import sys
import time
from typing import Any

LOG_INTERVAL_S = 60.0
"""Seconds between two updates of a bar when stderr is not a terminal."""

_TRAIN_FORMAT = "{percentage:3.0f}%|{bar:30}| step {n_fmt}/{total_fmt} [{elapsed}, {rate_fmt}{postfix}]"


def duration(seconds: float) -> str:
    """``1h02m03s`` or ``4m05s``."""
    seconds = max(0, int(seconds + 0.5))
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours}h{minutes:02d}m{secs:02d}s" if hours else f"{minutes}m{secs:02d}s"


def _bar(total: int, **options: Any) -> Any:
    from tqdm import tqdm

    tty = sys.stderr.isatty()
    return tqdm(
        total=total,
        file=sys.stderr,
        mininterval=0.2 if tty else LOG_INTERVAL_S,
        maxinterval=LOG_INTERVAL_S,
        dynamic_ncols=tty,
        ascii=not tty,
        **options,
    )


class TrainingProgress:
    """The training bar (a ``ProgressCallback``): steps, loss and the backend's ETA, which knows that
    frozen-encoder epochs are faster than LoRA ones."""

    def __init__(self) -> None:
        self._bar: Any = None
        self.started = time.perf_counter()

    def __call__(self, step: int, total: int, loss: float, eta: float) -> None:
        if self._bar is None:
            self._bar = _bar(total, unit="step", bar_format=_TRAIN_FORMAT)
        self._bar.set_postfix_str(f"loss {loss:.4f}, ETA {duration(eta)}", refresh=False)
        self._bar.update(step - self._bar.n)

    def close(self) -> None:
        """End the bar; the next run's bar (a refit's second run) is timed from here."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None
            sys.stderr.write(f"  done in {duration(time.perf_counter() - self.started)}\n")
            sys.stderr.flush()
        self.started = time.perf_counter()


class StageProgress:
    """One bar per stage of an evaluation (``progress(stage, done, total)``), closed when the stage is done."""

    def __init__(self) -> None:
        self._bar: Any = None
        self._stage = ""

    def __call__(self, stage: str, done: int, total: int) -> None:
        if self._bar is None or stage != self._stage:
            self.close()
            self._bar = _bar(total, desc=stage, unit="item")
            self._stage = stage
        self._bar.update(done - self._bar.n)
        if done >= total:
            self.close()

    def close(self) -> None:
        """End the current stage's bar, if any."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def close_bars() -> None:
    """End every open bar, so that an error printed next starts on a line of its own (main's error path)."""
    tqdm_module = sys.modules.get("tqdm")
    if tqdm_module is None:  # no bar was ever drawn: tqdm is not even imported
        return
    for bar in list(getattr(tqdm_module.tqdm, "_instances", ())):
        bar.close()
