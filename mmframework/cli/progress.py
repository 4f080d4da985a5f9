"""Progress bars on stderr for `mmf train` and `mmf evaluate`, drawn by tqdm on a terminal.

tqdm keeps one line on a terminal and shows the elapsed time. When stderr is not a terminal (a log file, CI),
training writes one whole line every ``LOG_INTERVAL_S`` seconds and at each tenth of the run, not one per
step, and an evaluation's bar at most one update a minute. tqdm is imported when a bar first draws, so
`mmf --help` never loads it.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import Any, TextIO

LOG_INTERVAL_S = 60.0
"""Seconds between two lines of progress when stderr is not a terminal."""

# No rate: tqdm's would average the cheap and the full steps together; the ETA is priced per phase (EtaEstimator).
_TRAIN_FORMAT = "{percentage:3.0f}%|{bar:30}| step {n_fmt}/{total_fmt} [{elapsed}{postfix}]"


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
    """The training bar (a ``ProgressCallback``): steps of the whole run, loss and the backend's ETA.

    The total is every step of the run (both phases, every epoch); the ETA is the backend's, which prices
    each phase at its own rate (``planner.schedule.EtaEstimator``). On a terminal, a tqdm bar; anywhere else,
    a line every ``interval`` seconds of ``clock`` and one at each tenth of the run (10%, 20%, ... 100%).

    Args:
        stream: where to write; default stderr (read when the bar starts).
        clock: monotonic seconds, for the lines of a non-terminal (tests give a fake clock).
        interval: seconds between two lines on a non-terminal.
    """

    def __init__(
        self,
        *,
        stream: TextIO | None = None,
        clock: Callable[[], float] = time.monotonic,
        interval: float = LOG_INTERVAL_S,
    ) -> None:
        self.stream = stream
        self.clock = clock
        self.interval = interval
        self._bar: Any = None
        self._lines = False
        self._last_line: float | None = None
        self._shown: tuple[int, int, float, float] | None = None
        self._latest: tuple[int, int, float, float] | None = None
        self._tenth = 0
        self.started = clock()

    def _out(self) -> TextIO:
        return self.stream if self.stream is not None else sys.stderr

    def __call__(self, step: int, total: int, loss: float, eta: float) -> None:
        self._latest = (step, total, loss, eta)
        if self._bar is None and not self._lines:
            if self._out().isatty():
                self._bar = _bar(total, unit="step", bar_format=_TRAIN_FORMAT)
            else:
                self._lines = True
        if self._bar is not None:
            self._bar.set_postfix_str(f"loss {loss:.4f}, ETA {duration(eta)}", refresh=False)
            self._bar.update(step - self._bar.n)
            return
        now = self.clock()
        tenth = 10 * step // total if total else 10
        if self._last_line is None or now - self._last_line >= self.interval or tenth > self._tenth:
            self._line(now)
        self._tenth = tenth

    def _line(self, now: float) -> None:
        if self._latest is None or self._latest == self._shown:
            return
        step, total, loss, eta = self._latest
        share = 100 * step / total if total else 100.0
        out = self._out()
        out.write(
            f"  step {step}/{total} ({share:.0f}%), loss {loss:.4f}, elapsed {duration(now - self.started)}, "
            f"ETA {duration(eta)}\n"
        )
        out.flush()
        self._last_line, self._shown = now, self._latest

    def close(self) -> None:
        """End the bar; a later run's bar is timed from here."""
        now = self.clock()
        if self._bar is not None or self._lines:
            if self._bar is not None:
                self._bar.close()
            else:
                self._line(now)  # the last step, if the interval held it back
            out = self._out()
            out.write(f"  done in {duration(now - self.started)}\n")
            out.flush()
        self._bar, self._lines, self._last_line, self._shown, self._latest = None, False, None, None, None
        self._tenth = 0
        self.started = now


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
