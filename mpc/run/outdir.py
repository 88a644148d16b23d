"""Output directories that never cost a user a file.

``mpc`` writes into a directory only when it is new, empty, or one that ``mpc`` itself
wrote (it carries the marker file ``.mpc-output``), and it replaces one of its own only
when asked (``force``). Everything is checked before any work starts: a run is staged
in a hidden folder beside its target and renamed into place when complete, so an error
or Ctrl-C leaves nothing partial behind. Default names are time-stamped (never shared
between runs), and ``runs/latest`` points at the newest.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import json
import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path

from mpc.errors import OutputError

MARKER_FILE = ".mpc-output"
# Prefixes of the hidden folders a write uses beside its target (removed when it ends).
STAGING_TAG = "mpc-partial"
RETIRED_TAG = "mpc-old"
LATEST_LINK = "latest"
DEFAULT_RUNS_DIR = Path("runs")
STAMP_FORMAT = "%Y%m%d-%H%M%S"
# A default name already taken gets -2, -3, ... up to this many.
MAX_NAME_SUFFIX = 1000


def is_marked(path: Path) -> bool:
    """Whether ``path`` is a directory that ``mpc`` wrote."""
    return (Path(path) / MARKER_FILE).is_file()


def marker_kind(path: Path) -> str | None:
    """What ``mpc`` wrote at ``path`` (``run``, ``sweep``), or None if it is not ours."""
    try:
        return str(json.loads((Path(path) / MARKER_FILE).read_text())["kind"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def write_marker(folder: Path, kind: str) -> None:
    from mpc import __version__

    info = {"kind": kind, "written_by": f"mpc {__version__}", "created": _now().isoformat()}
    (Path(folder) / MARKER_FILE).write_text(json.dumps(info) + "\n")


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _now() -> dt.datetime:
    return dt.datetime.now().astimezone()


def check_target(target: Path, flag: str = "--out", force: bool = False) -> None:
    """Raise :class:`OutputError` unless ``target`` may be written: it does not exist, is
    an empty directory, or is a directory ``mpc`` wrote and ``force`` is set."""
    target = Path(target)
    if target.is_symlink():
        raise OutputError(f"{target} is a symbolic link; give the directory itself", source=flag)
    if not target.exists():
        _check_parent(target, flag)
        return
    if not target.is_dir():
        raise OutputError(
            f"{target} exists and is not a directory; choose another path", source=flag
        )
    if is_marked(target):
        if not force:
            raise OutputError(
                f"{target} holds earlier mpc output; add --force to replace it, or choose "
                "another path",
                source=flag,
            )
        return
    if any(target.iterdir()):
        raise OutputError(
            f"{target} exists and was not written by mpc (no {MARKER_FILE} in it); mpc never "
            "replaces it: choose a new or empty directory",
            source=flag,
        )


def _check_parent(target: Path, flag: str) -> None:
    for parent in target.absolute().parents:
        if parent.exists():
            if not parent.is_dir():
                raise OutputError(f"{parent} is not a directory", source=flag)
            if not os.access(parent, os.W_OK | os.X_OK):
                raise OutputError(f"cannot write in {parent} (permission denied)", source=flag)
            return


def _mkdirs(folder: Path, flag: str) -> list[Path]:
    """Create ``folder`` and missing parents; the ones created, deepest first."""
    created = []
    for p in [folder, *folder.parents]:
        if p.exists():
            break
        created.append(p)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise OutputError(f"cannot create {folder}: {err.strerror or err}", source=flag) from None
    return created


class StagedDir:
    """A directory written in a hidden staging folder and renamed into place on
    :meth:`commit`; :meth:`discard` (or leaving a ``with`` block by an exception,
    KeyboardInterrupt included) removes everything it created.

    Args:
        target: the directory to write.
        kind: what it holds (``run``), recorded in its marker.
        force: replace an earlier ``mpc`` directory at ``target``.
        flag: how the user named the path (for error messages).
    """

    def __init__(self, target: Path, kind: str, force: bool = False, flag: str = "--out"):
        self.target = Path(target)
        self._kind, self._force, self._flag = kind, force, flag
        check_target(self.target, flag, force)
        self._created = _mkdirs(self.target.parent, flag)
        try:
            self.path = Path(
                tempfile.mkdtemp(
                    prefix=f".{self.target.name}.{STAGING_TAG}-", dir=self.target.parent
                )
            )
        except OSError as err:
            self._remove_created()
            raise OutputError(
                f"cannot write in {self.target.parent}: {err.strerror or err}", source=flag
            ) from None
        os.chmod(self.path, 0o777 & ~_umask())  # mkdtemp makes it private
        write_marker(self.path, kind)
        self._done = False

    def __enter__(self) -> StagedDir:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is not None:
            self.discard()

    def commit(self) -> Path:
        """Move the staged folder to the target (replacing an earlier mpc directory)."""
        if self._done:
            return self.target
        # Checked again: something may have appeared at the target during the run.
        check_target(self.target, self._flag, self._force)
        retired = None
        try:
            if self.target.exists():
                retired = Path(
                    tempfile.mkdtemp(
                        prefix=f".{self.target.name}.{RETIRED_TAG}-", dir=self.target.parent
                    )
                )
                os.replace(self.target, retired)  # an mpc directory or an empty one
            os.replace(self.path, self.target)
        except OSError as err:
            if retired is not None and not self.target.exists():
                os.replace(retired, self.target)
            raise OutputError(
                f"cannot move the output into {self.target}: {err.strerror or err}",
                source=self._flag,
            ) from None
        self._done = True
        if retired is not None:
            shutil.rmtree(retired, ignore_errors=True)
        return self.target

    def discard(self) -> None:
        """Remove the staging folder (and parents this write created)."""
        if self._done:
            return
        self._done = True
        shutil.rmtree(self.path, ignore_errors=True)
        self._remove_created()

    def _remove_created(self) -> None:
        for p in self._created:
            with contextlib.suppress(OSError):
                p.rmdir()  # only if still empty


def default_out_dir(stem: str, runs_dir: Path = DEFAULT_RUNS_DIR) -> Path:
    """``runs/STEM-YYYYmmdd-HHMMSS`` (``-2``, ``-3``, ... if taken): never an earlier one."""
    base = f"{stem}-{_now().strftime(STAMP_FORMAT)}"
    for k in range(1, MAX_NAME_SUFFIX + 1):
        candidate = runs_dir / (base if k == 1 else f"{base}-{k}")
        if not candidate.exists() and not candidate.is_symlink():
            return candidate
    raise OutputError(f"{runs_dir} has no free name for {base}", source="--out")


def point_latest(target: Path, link_name: str = LATEST_LINK) -> Path | None:
    """Point ``link_name`` beside ``target`` at it (atomically); only a link ``mpc`` may
    own is touched: a missing one or a symbolic link. Returns the link, or None."""
    link = target.parent / link_name
    if link.exists() and not link.is_symlink():
        return None  # a user's file or folder of that name: leave it
    tmp = target.parent / f".{link_name}.{STAGING_TAG}-{os.getpid()}"
    try:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        tmp.symlink_to(target.name)
        os.replace(tmp, link)
    except OSError:
        with contextlib.suppress(OSError):
            tmp.unlink()
        return None
    return link


def write_atomically(path: Path, write: Callable[[str], None], suffix: str = "") -> None:
    """Write ``path`` by ``write(tmp)`` into a temporary file beside it, then a rename: a
    reader never sees half a file, and an error leaves the old one (or none)."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes it private
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically."""
    write_atomically(path, lambda tmp: Path(tmp).write_text(text))
