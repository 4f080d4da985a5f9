"""Advisory file locks: a second process on the same state gets "in use by PID N", not a corrupted folder.

``fcntl.flock`` locks belong to the open file: the kernel drops them when the holder exits or is killed,
so a lock file left behind by a crash never blocks the next run.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
from collections.abc import Iterator
from pathlib import Path

from mmframework.errors import MmfError


class InUseError(MmfError):
    """Another live process holds the lock."""


class FileLock:
    """An exclusive, non-blocking lock on ``path`` (created if missing); holds the holder's PID."""

    def __init__(self, path: Path, what: str) -> None:
        self.path = path
        self.what = what
        self._fd: int | None = None

    def acquire(self) -> FileLock:
        """Take the lock or raise ``InUseError`` naming the holder's PID.

        Raises:
            InUseError: another process holds it.
            MmfError: the lock file cannot be created.
        """
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise MmfError(f"{self.path}: cannot create the lock file for {self.what} ({exc.strerror})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = _read_pid(fd)
            os.close(fd)
            who = f"PID {holder}" if holder else "another process"
            msg = f"{self.what} is in use by {who} (lock {self.path}); wait for it to finish or stop it"
            raise InUseError(msg) from None
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        self._fd = fd
        return self

    def release(self) -> None:
        """Drop the lock (the file stays: removing it would race with a process about to lock it)."""
        if self._fd is not None:
            with contextlib.suppress(OSError):
                os.ftruncate(self._fd, 0)
            os.close(self._fd)  # closing the last descriptor releases the flock
            self._fd = None

    def __enter__(self) -> FileLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


@contextlib.contextmanager
def hold_lock(path: Path, what: str) -> Iterator[FileLock]:
    """Hold ``FileLock(path, what)`` for the block."""
    with FileLock(path, what) as lock:
        yield lock


def _read_pid(fd: int) -> int | None:
    try:
        text = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
    except OSError:
        return None
    return int(text) if text.isdigit() else None
