"""The output rules of spinfin's C++ writers (engine/core/atomic_file.hpp), for the pictures:

- a figure goes to a temporary file beside its target, created exclusively under a name nobody
  can predict (NAME.<pid>.<16 hex digits>.tmp), is flushed to disk and renamed over the target,
  so a full disk or a kill leaves the earlier picture intact, never a truncated one;
- an output name that is a symbolic link is refused (exit 2), as is a folder that cannot be
  created or written (exit 2, before anything is drawn);
- a write error (full disk) is one line and exit 1; nothing ends in a traceback (run()).
Temporaries of killed runs (their pid gone) are removed by the next save into the same folder.
"""
import errno
import os
import secrets
import sys


class OutputRefused(Exception):
    """The output may not be written as asked (a link, an unwritable folder): exit 2."""


class OutputWriteError(Exception):
    """Writing failed (full disk, I/O error): exit 1, earlier files intact."""


def check_writable(path):
    """Refuses `path` before any drawing: a link, or a folder that cannot be made or written."""
    if os.path.islink(path):
        raise OutputRefused(f"{path} is a symbolic link; spinfin does not write through links into its "
                            "outputs: remove the link or choose another output")
    folder = os.path.dirname(os.path.abspath(path))
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as e:
        raise OutputRefused(f"cannot create the folder {folder}: {e.strerror}") from None
    # A real probe, not os.access: root passes access() on a read-only file system or /proc.
    try:
        fd, probe = _create_temporary(folder, os.path.basename(path))
    except OSError as e:
        raise OutputRefused(f"the folder {folder} is not writable: {e.strerror}") from None
    os.close(fd)
    _unlink_quietly(probe)


def _create_temporary(folder, name):
    """A new file FOLDER/NAME.<pid>.<16 hex>.tmp, created exclusively (never a planted name)."""
    while True:
        tmp = os.path.join(folder, f"{name}.{os.getpid()}.{secrets.token_hex(8)}.tmp")
        try:
            return os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC, 0o644), tmp
        except FileExistsError:
            continue


def _pid_of(name):
    """The writer's pid in NAME.<pid>.<hex>.tmp or NAME.<pid>.tmp, else None (as the C++ side)."""
    fields = name[:-len(".tmp")].split(".")
    for token in reversed(fields[-2:]):
        if token.isdigit() and 0 < len(token) <= 10 and int(token) > 0:
            return int(token)
    return None


def _alive(pid):
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def remove_stale_temporaries(folder, prefix):
    """Removes FOLDER/PREFIX*.tmp whose writer is gone; errors are ignored (the next run tries)."""
    try:
        names = os.listdir(folder)
    except OSError:
        return
    for name in names:
        if name.startswith(prefix) and name.endswith(".tmp"):
            pid = _pid_of(name)
            if pid is None or not _alive(pid):
                try:
                    os.unlink(os.path.join(folder, name))
                except OSError:
                    pass


def write_atomically(path, write):
    """Calls write(file) on a fresh temporary file beside `path`, then replaces `path` with it."""
    check_writable(path)
    folder, name = os.path.split(os.path.abspath(path))
    remove_stale_temporaries(folder, name + ".")
    try:
        fd, tmp = _create_temporary(folder, name)
    except OSError as e:
        raise OutputWriteError(f"cannot write {path}: {e.strerror}") from None
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        if os.path.islink(path):
            raise OutputRefused(f"{path} became a symbolic link while it was drawn; remove the link")
        os.replace(tmp, path)
    except OSError as e:
        _unlink_quietly(tmp)
        raise OutputWriteError(f"cannot write {path}: {e.strerror or e}") from None
    except BaseException:
        _unlink_quietly(tmp)
        raise


def _unlink_quietly(path):
    try:
        os.unlink(path)
    except OSError:
        pass


def save_figure(fig, path, **savefig_args):
    """fig.savefig(path, ...) under the rules above (the format from the name's suffix)."""
    fmt = os.path.splitext(path)[1].lower().lstrip(".") or "png"
    write_atomically(path, lambda f: fig.savefig(f, format=fmt, **savefig_args))


def run(main, program, folder_error=()):
    """sys.exit(run(main, "spinfin plot")): main's errors as one line and an exit code, never a
    traceback. folder_error: exception classes that are the user's input (exit 2)."""
    try:
        return main()
    except OutputRefused as e:
        print(f"{program}: error: {e}", file=sys.stderr)
        return 2
    except tuple(folder_error) as e:
        print(f"{program}: error: {e}", file=sys.stderr)
        return 2
    except OutputWriteError as e:
        print(f"{program}: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{program}: interrupted", file=sys.stderr)
        return 130
    except OSError as e:
        where = f"{e.filename}: " if getattr(e, "filename", None) else ""
        print(f"{program}: error: {where}{e.strerror or e}", file=sys.stderr)
        return 1 if e.errno in (errno.ENOSPC, errno.EIO, errno.EDQUOT) else 2
    except Exception as e:  # a failure inside matplotlib or the data: one line, with what it was
        print(f"{program}: error: {type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''} "
              "(please report the command)", file=sys.stderr)
        return 1
