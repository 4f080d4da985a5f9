"""Files done safely: atomic writes, folders a command owns, checked inputs and outputs, and file locks.

A reader or a crash never sees half a file; a command never empties a folder it did not write; a FIFO or
/dev/zero never hangs a read; a second process on the same state is told who holds it.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import os
import shutil
import stat
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mmframework.errors import MmfError, shorten
from mmframework.text import strings_problem


def write_text_atomic(path: Path, text: str) -> None:
    """Write ``text`` through a temporary file in the same folder, then rename."""
    write_bytes_atomic(path, text.encode("utf-8"))


def write_bytes_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` through a temporary file in the same folder, then rename; the file gets the usual mode.

    Raises:
        MmfError: the file cannot be written there (one line naming the path and the reason).
    """
    if path.is_dir():
        raise MmfError(f"{path}: is a folder: name a file to write")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as exc:
        ancestor = next((p for p in path.parents if p.exists()), None)
        if ancestor is not None and not ancestor.is_dir():
            raise MmfError(f"{path}: cannot be written: {ancestor} is a file, not a folder") from None
        raise MmfError(f"{path}: cannot write a file in {path.parent} ({_reason(exc, path=False)})") from None
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            # mkstemp makes the file private (0600); what we write is as readable as any file the user makes.
            os.fchmod(handle.fileno(), 0o666 & ~current_umask())
        os.replace(tmp, path)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise MmfError(f"{path}: cannot be written ({_reason(exc, path=False)})") from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_json_atomic(path: Path, data: Any) -> None:
    """Write ``data`` as indented, key-sorted JSON, atomically."""
    write_text_atomic(path, json.dumps(data, indent=2, sort_keys=True) + "\n")


@contextlib.contextmanager
def replace_folder_atomic(directory: Path) -> Iterator[Path]:
    """A fresh sibling temp folder to write into; it replaces ``directory`` when the block ends.

    A block that fails (KeyboardInterrupt included) removes the temp folder and leaves ``directory`` as it was.
    """
    directory.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{directory.name}.tmp-", dir=directory.parent))
    try:
        yield tmp
        if directory.exists():
            old = directory.with_name(f".{directory.name}.old-{os.getpid()}")
            os.replace(directory, old)
            os.replace(tmp, directory)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, directory)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def write_folder_atomic(directory: Path, write: Callable[[Path], None]) -> None:
    """Run ``write`` into a sibling temp folder, then put it in place of ``directory``."""
    with replace_folder_atomic(directory) as tmp:
        write(tmp)


# ---------------------------------------------------------------- folders a command owns

OWNER_MANIFEST = ".mmf-manifest.json"
"""The file a command writes into each folder it creates: who wrote it, which files are its own and the SHA-256
of each, so that a file changed since is told from the command's own."""

EDITS_HINT = "copy your edits elsewhere first, or choose another folder"
"""What a command without an option to overwrite edited files tells the user to do about them."""


def owned_folder_problem(
    directory: Path, owner: str, *, overwrite_edits: bool = False, edits_hint: str = EDITS_HINT
) -> str | None:
    """Why ``owner`` may not replace ``directory``, or None when it may (missing, empty, or its own output).

    A folder is its own when it holds ``OWNER_MANIFEST`` naming ``owner``, nothing but the files listed there,
    and each of them as it was written (its SHA-256). A file changed since counts as the user's: refused,
    with ``edits_hint``, unless ``overwrite_edits``.
    """
    if not str(directory) or directory.name in ("", ".", ".."):
        return "is the current folder, one above it or the root: name a new folder"
    try:
        resolved = directory.resolve()
        here = Path.cwd().resolve()
    except (OSError, RuntimeError) as exc:
        return f"cannot be resolved ({_reason(exc)})"
    if resolved == here or resolved in here.parents or resolved.parent == resolved:
        return "is the current folder, one above it or the root: name a new folder"
    if not directory.exists():
        if directory.is_symlink():
            return "is a dangling symlink"
        ancestor = next((p for p in directory.parents if p.exists()), None)
        if ancestor is not None and not ancestor.is_dir():
            return f"cannot be created: {ancestor} is a file, not a folder"
        return None
    if not directory.is_dir():
        return "exists and is not a folder"
    try:
        if not any(directory.iterdir()):
            return None
        # Refused before walking it when not the owner's: the folder may be a whole home folder.
        manifest = _read_manifest(directory, owner)
        if isinstance(manifest, str):
            return manifest
        present = _tree(directory)
    except OSError as exc:
        return f"cannot be listed ({_reason(exc)})"
    listed = list(manifest.hashes)
    allowed = set(listed) | {OWNER_MANIFEST}
    for name in listed:
        allowed.update(str(p) for p in Path(name).parents if str(p) != ".")
    foreign = sorted(present - allowed)
    if foreign:
        return f"holds files `mmf {owner}` did not write ({_some(foreign)}): move them or choose another folder"
    if overwrite_edits:
        return None
    edited = [name for name, sha in manifest.hashes.items() if name in present and _digest(directory / name) != sha]
    if not edited:
        return None
    if not manifest.hashed:
        return (
            f"has a {OWNER_MANIFEST} from an older mmf, without the hashes that tell an edited file from "
            f"`mmf {owner}`'s own ({_some(edited)}): {edits_hint}"
        )
    return f"holds files changed since `mmf {owner}` wrote them ({_some(edited)}): {edits_hint}"


def write_owned_folder(
    directory: Path,
    owner: str,
    write: Callable[[Path], None],
    *,
    error: type[MmfError] | None = None,
    overwrite_edits: bool = False,
    edits_hint: str = EDITS_HINT,
) -> None:
    """Run ``write`` into a fresh sibling folder, then put it in place of ``directory`` in one rename.

    Only a missing or empty folder, or one this owner wrote before and nobody changed since (see
    ``owned_folder_problem``), is replaced; anything else is refused before a file is written. A failing
    ``write`` leaves ``directory`` as it was. The manifest records every file written and its SHA-256.

    Raises:
        MmfError: (or ``error``) the folder is not this owner's, or cannot be written.
    """
    fail = error or MmfError
    problem = owned_folder_problem(directory, owner, overwrite_edits=overwrite_edits, edits_hint=edits_hint)
    if problem is not None:
        raise fail(f"{directory}: {problem}")
    try:
        directory.parent.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(dir=directory.parent, prefix=f".{directory.name}.", suffix=".tmp"))
        staging.chmod(0o777 & ~current_umask())  # mkdtemp makes it private (0700); outputs get the usual mode
    except OSError as exc:
        raise fail(f"{directory}: cannot create a folder in {directory.parent} ({_reason(exc, path=False)})") from None
    try:
        write(staging)
        files = sorted(str(p.relative_to(staging)) for p in staging.rglob("*") if not p.is_dir())
        hashes = {name: _digest(staging / name) for name in files}
        manifest = {"written_by": f"mmf {owner}", "owner": owner, "files": files, "sha256": hashes}
        (staging / OWNER_MANIFEST).write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
        _swap_in(staging, directory)
    except OSError as exc:
        raise fail(f"{directory}: cannot write the folder ({_reason(exc)})") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def current_umask() -> int:
    """The process umask (reading it means setting it; it is set straight back)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _swap_in(new: Path, directory: Path) -> None:
    if not directory.exists() or not any(directory.iterdir()):
        os.replace(new, directory)  # rename(2) replaces a missing or empty folder in one step
        return
    # A non-empty folder cannot be renamed over: park the old one inside a hidden sibling, then drop it.
    parking = Path(tempfile.mkdtemp(dir=directory.parent, prefix=f".{directory.name}.", suffix=".old"))
    try:
        os.replace(directory, parking / directory.name)
        try:
            os.replace(new, directory)
        except BaseException:
            os.replace(parking / directory.name, directory)
            raise
    finally:
        shutil.rmtree(parking, ignore_errors=True)


def _tree(directory: Path) -> set[str]:
    return {str(p.relative_to(directory)) for p in directory.rglob("*")}


@dataclass(frozen=True)
class _Manifest:
    hashes: dict[str, str | None]  # listed file -> its SHA-256 when written (None: an older manifest without)
    hashed: bool


def _read_manifest(directory: Path, owner: str) -> _Manifest | str:
    """The owner's manifest in ``directory``, or why the folder is not the owner's (missing, unreadable, another's)."""
    path = directory / OWNER_MANIFEST
    refuse = f"is not empty and was not written by `mmf {owner}`"
    if not path.exists() and not path.is_symlink():
        return f"{refuse} (no {OWNER_MANIFEST}): choose a new or empty folder"
    problem = input_problem(path, OWNER_MANIFEST, limit=16 * 1024 * 1024)
    if problem is not None:
        return f"{refuse}: {problem}"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError) as exc:
        what = exc.msg if isinstance(exc, json.JSONDecodeError) else type(exc).__name__
        return f"has a {OWNER_MANIFEST} that cannot be read ({what}): restore it, or choose a new or empty folder"
    files = data.get("files") if isinstance(data, dict) else None
    if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
        return f"has a {OWNER_MANIFEST} without its list of files: restore it, or choose a new or empty folder"
    if data.get("owner") != owner:
        other = data.get("owner")
        by = f"`mmf {other}`" if isinstance(other, str) else "another command"
        return f"was written by {by}, not `mmf {owner}` ({OWNER_MANIFEST}): choose a new or empty folder"
    hashes = data.get("sha256")
    if not isinstance(hashes, dict):
        return _Manifest(dict.fromkeys(files), hashed=False)
    return _Manifest({f: h if isinstance(h := hashes.get(f), str) else None for f in files}, hashed=True)


def _digest(path: Path) -> str | None:
    """The SHA-256 of the regular file ``path`` (a symlink is not followed: None, as for anything else)."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError:
        return None
    if not stat.S_ISREG(os.fstat(fd).st_mode):  # a folder opens too; fdopen would refuse it
        os.close(fd)
        return None
    try:
        with os.fdopen(fd, "rb") as handle:
            return hashlib.file_digest(handle, "sha256").hexdigest()
    except OSError:
        return None


def _some(names: list[str]) -> str:
    return ", ".join(names[:5]) + (f" and {len(names) - 5} more" if len(names) > 5 else "")


def _reason(exc: BaseException, *, path: bool = True) -> str:
    if isinstance(exc, OSError) and exc.strerror:
        return exc.strerror + (f": {exc.filename}" if exc.filename and path else "")
    return str(exc) or type(exc).__name__


# ---------------------------------------------------------------- input files the CLI reads

MAX_INPUT_BYTES = 64 * 1024 * 1024
"""The largest test file, memory file, session script, state file or report the CLI reads (64 MiB)."""


def input_problem(path: Path, what: str, *, folder_ok: bool = False, limit: int = MAX_INPUT_BYTES) -> str | None:
    """Why ``path`` cannot be read as ``what``, or None. Looks without opening: a FIFO or device never blocks.

    Refuses a missing path, a symlink loop, a folder (unless ``folder_ok``), anything that is not a regular
    file (FIFOs, devices, sockets) and a file over ``limit`` bytes.
    """
    try:
        info = path.stat()
    except FileNotFoundError:
        return f"{what} not found" if not path.is_symlink() else f"{what} is a symlink to nothing (dangling)"
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            return f"{what} is a symlink loop"
        return f"cannot read the {what} ({_reason(exc, path=False)})"
    kind = stat.S_IFMT(info.st_mode)
    if kind == stat.S_IFDIR:
        return None if folder_ok else f"{what} is a folder, not a file"
    if kind != stat.S_IFREG:
        return f"{what} is {_KINDS.get(kind, 'not a regular file')}, not a regular file"
    if info.st_size > limit:
        return f"{what} is {info.st_size:,} bytes, more than the {limit:,} allowed"
    return None


def check_input(path: Path, what: str, *, folder_ok: bool = False, error: type[MmfError] | None = None) -> Path:
    """``path`` when ``input_problem`` finds nothing wrong, else the problem as one error line.

    Raises:
        MmfError: (or ``error``) the path cannot be read as ``what``.
    """
    problem = input_problem(path, what, folder_ok=folder_ok)
    if problem is not None:
        raise (error or MmfError)(f"{path}: {problem}")
    return path


def read_input_text(path: Path, what: str, *, limit: int = MAX_INPUT_BYTES, error: type[MmfError] | None = None) -> str:
    """The UTF-8 text of the regular file ``path`` (at most ``limit`` bytes), named ``what`` in errors.

    Raises:
        MmfError: (or ``error``) not a readable regular file, too large, or not UTF-8 (the line is named).
    """
    fail = error or MmfError
    problem = input_problem(path, what, limit=limit)
    if problem is not None:
        raise fail(f"{path}: {problem}")
    try:
        # O_NONBLOCK: should the path turn into a FIFO after the check, opening it still does not hang.
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
        with os.fdopen(fd, "rb") as handle:
            if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
                raise fail(f"{path}: {what} is not a regular file")
            data = handle.read(limit + 1)
    except OSError as exc:
        raise fail(f"{path}: cannot read the {what} ({_reason(exc, path=False)})") from None
    if len(data) > limit:
        raise fail(f"{path}: {what} is more than the {limit:,} bytes allowed")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        byte = data[exc.start]
        raise fail(f"{path}:{line}: {what} is not UTF-8 text (byte 0x{byte:02x} at column {column})") from None


MAX_TEST_LINES = 100_000
"""The most lines of a test or development file `mmf evaluate` and `mmf calibrate` take: evaluating that many
stays under 2 GB (docs/benchmarks.md) and already takes hours on a CPU; a larger set is split into files."""


def check_line_count(path: Path, what: str, *, limit: int = MAX_TEST_LINES, error: type[MmfError] | None = None) -> int:
    """The line count of ``path`` (``count_lines``); a file of more than ``limit`` lines is refused, before it is
    parsed or anything else loads.

    Raises:
        MmfError: (or ``error``) not a readable regular file, or more than ``limit`` lines.
    """
    lines = count_lines(path, what, error=error)
    if lines > limit:
        raise (error or MmfError)(
            f"{path}: {what} has {lines:,} lines, more than the {limit:,} cases one run takes: split it into files "
            f"of at most {limit:,} lines"
        )
    return lines


def count_lines(path: Path, what: str, *, limit: int = MAX_INPUT_BYTES, error: type[MmfError] | None = None) -> int:
    """The number of lines of the regular file ``path`` (a last line without a newline counts), read in chunks.

    Cheap next to parsing them (a 46 MB file takes a few tens of milliseconds), so a command can refuse a file
    with too many lines before it reads, plans or loads anything.

    Raises:
        MmfError: (or ``error``) not a readable regular file, or over ``limit`` bytes.
    """
    fail = error or MmfError
    problem = input_problem(path, what, limit=limit)
    if problem is not None:
        raise fail(f"{path}: {problem}")
    lines, last = 0, b"\n"
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
        with os.fdopen(fd, "rb") as handle:
            if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
                raise fail(f"{path}: {what} is not a regular file")
            while chunk := handle.read(1 << 20):
                lines += chunk.count(b"\n")
                last = chunk[-1:]
    except OSError as exc:
        raise fail(f"{path}: cannot read the {what} ({_reason(exc, path=False)})") from None
    return lines + (last != b"\n")


def parse_json(
    text: str, where: str, what: str, *, line: int | None = None, error: type[MmfError] | None = None
) -> Any:
    """``json.loads(text)`` with errors as one line naming ``where`` (a file) and the line (``line`` for JSON lines).

    Every string of the value, keys included, is checked as text enters (``mmframework.text``): a ``"\\ud800"``
    escape or a control character is refused here, not by a tokenizer or a file write much later.

    Raises:
        MmfError: (or ``error``) not JSON, nested too deeply to read, or a string that is not acceptable text.
    """
    fail = error or MmfError
    at = f"{where}:{line}" if line else where
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise fail(f"{where}:{line or exc.lineno}: invalid JSON: {exc.msg} (column {exc.colno})") from None
    except RecursionError:
        raise fail(f"{at}: the {what} is nested too deeply to read") from None
    except ValueError as exc:  # e.g. an integer of more digits than Python converts
        raise fail(f"{at}: invalid JSON: {shorten(str(exc))}") from None
    problem = strings_problem(data)
    if problem is not None:
        raise fail(f"{at}: {problem}")
    return data


_KINDS = {
    stat.S_IFIFO: "a named pipe (FIFO)",
    stat.S_IFCHR: "a character device",
    stat.S_IFBLK: "a block device",
    stat.S_IFSOCK: "a socket",
}


def output_problem(path: Path, what: str) -> str | None:
    """Why a file ``what`` cannot be written at ``path``, or None; checked before slow work so it fails at once."""
    if not str(path) or path.name in ("", ".", ".."):
        return f"is not a file name for the {what}"
    if path.is_dir():
        return f"is a folder: name a file for the {what}"
    ancestor = next((p for p in path.parents if p.exists()), None)
    if ancestor is None:
        return None
    if not ancestor.is_dir():
        return f"cannot be written: {ancestor} is a file, not a folder"
    if not os.access(ancestor, os.W_OK | os.X_OK):
        return f"cannot be written: {ancestor} is not writable"
    if path.exists() and not os.access(path, os.W_OK) and not os.access(path.parent, os.W_OK):
        return "is not writable"
    return None


def check_output(path: Path, what: str) -> Path:
    """``path`` when ``output_problem`` finds nothing wrong.

    Raises:
        MmfError: one line naming the path and the problem.
    """
    problem = output_problem(path, what)
    if problem is not None:
        raise MmfError(f"{path}: {problem}")
    return path


# ---------------------------------------------------------------- file locks
# Advisory locks: a second process on the same state gets "in use by PID N", not a corrupted folder.
# ``fcntl.flock`` locks belong to the open file: the kernel drops them when the holder exits or is killed,
# so a lock file left behind by a crash never blocks the next run.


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
