"""Where outputs go: paths checked before any work is done, files written atomically (a
temporary beside the output, renamed onto it when the write succeeds), the temporaries a killed
writer left removed."""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from pathlib import Path

from jns.errors import JnsError

# what an existing output may not be: the atomic rename would replace it by a regular file
SPECIAL_FILES = (
    (stat.S_ISDIR, "a folder"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISFIFO, "a FIFO"),
    (stat.S_ISSOCK, "a socket"),
)


# errors of a write that fails for want of room or of a usable file system: the output's fault,
# reported in one line (a bug's OSError keeps its traceback)
WRITE_ERRNOS = (errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO, errno.EROFS, errno.ENAMETOOLONG)


def check_output_path(path: str | os.PathLike) -> Path:
    """The output path, refused early (before any work is done) if its folder is missing or
    cannot take a new file, if it exists and is not a regular file (a folder, device, FIFO or
    socket, or a link to one: the rename would replace it), or if its name (or its temporary's,
    14 characters longer) is too long for the file system."""
    path = Path(path)
    try:
        if not stat.S_ISDIR(os.stat(path.parent).st_mode):
            raise JnsError(f"output folder does not exist: {path.parent}")
    except FileNotFoundError:
        raise JnsError(f"output folder does not exist: {path.parent}") from None
    except OSError as err:
        raise JnsError(_unwritable(path, err)) from None
    try:
        mode = os.stat(path).st_mode  # through a link: a link to a device is a device
    except FileNotFoundError:
        mode = None
    except OSError as err:
        raise JnsError(_unwritable(path, err)) from None
    for is_kind, kind in SPECIAL_FILES:
        if mode is not None and is_kind(mode):
            raise JnsError(f"output {path} is {kind}, not a regular file: refused")
    try:  # a real probe: permissions, read-only mounts and pseudo file systems alike
        fd, probe = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".probe", dir=path.parent)
    except OSError as err:
        if err.errno == errno.ENAMETOOLONG:
            raise JnsError(_unwritable(path, err)) from None
        raise JnsError(f"cannot write in the output folder {path.parent}: {err.strerror}") from None
    os.close(fd)
    os.unlink(probe)
    return path


def _unwritable(path: Path, err: OSError) -> str:
    """The one-line reason an output cannot be written, from the OSError of a write or check."""
    if err.errno == errno.ENAMETOOLONG:
        name = os.fsencode(path.name)
        shown = str(path) if len(str(path)) <= 80 else f"{str(path)[:60]}...{str(path)[-12:]}"
        return (
            f"output name too long for the file system: {shown} ({len(name)} bytes in its name, "
            f"{len(os.fsencode(path))} in its path; its temporary needs 14 more)"
        )
    with contextlib.suppress(OSError):
        if err.errno in (errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO):
            free = os.statvfs(path.parent)
            return (
                f"cannot write {path}: {err.strerror or err} "
                f"({free.f_bavail * free.f_frsize / 2**20:.3g} MiB free there)"
            )
    return f"cannot write {path}: {err.strerror or err}"


def check_output_paths(outputs, inputs=()) -> list[Path]:
    """:func:`check_output_path` for each output, refusing an output that is one of ``inputs``
    or another output (the same file under any name)."""
    checked = [check_output_path(out) for out in outputs]
    seen = {}
    for kind, path in [("input", Path(p)) for p in inputs] + [("output", p) for p in checked]:
        key = _identity(path)
        if key in seen:
            raise JnsError(f"output {path} is the same file as the {seen[key][0]} {seen[key][1]}")
        seen[key] = (kind, path)
    return checked


def _identity(path: Path):
    """What makes two paths the same file: device and inode when it exists, else the resolved path."""
    try:
        stat = path.stat()
        return stat.st_dev, stat.st_ino
    except OSError:
        return str(path.resolve())


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike):
    """Yield a temporary path beside ``path``; rename it onto ``path`` only if the block succeeds."""
    path = check_output_path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would otherwise survive the rename
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    except BaseException as err:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if isinstance(err, OSError) and err.errno in WRITE_ERRNOS:
            raise JnsError(_unwritable(path, err)) from None
        if isinstance(err, JnsError) and str(tmp) in str(err):  # a write into the temporary (atomic_outputs)
            raise JnsError(str(err).replace(str(tmp), str(path))) from None
        raise


@contextlib.contextmanager
def atomic_outputs(paths):
    """:func:`atomic_output` for several files at once: every one is renamed into place only
    if the whole block succeeds, none otherwise."""
    with contextlib.ExitStack() as stack:
        yield [stack.enter_context(atomic_output(path)) for path in paths]


def remove_stale_temporaries(paths) -> None:
    """Delete what an earlier writer of ``paths`` killed by SIGKILL (which runs no clean-up) left
    beside them: :func:`atomic_output`'s hidden ``.{name}.*.tmp``; a rerun would keep them."""
    import glob

    for path in map(Path, paths):
        for stale in path.parent.glob(f".{glob.escape(path.name)}.*.tmp"):
            with contextlib.suppress(FileNotFoundError):
                stale.unlink()
