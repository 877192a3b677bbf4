"""Writes a matplotlib figure as PNG under a temporary name beside the
target and renames it into place, so an interrupted plot never leaves a
truncated file; the data and the rename are synced to disk, as the apps'
own files are (core/src/atomic_file.cpp). Shared by the apps' plot scripts."""

import errno
import os


def _sync(path, flags=os.O_RDONLY):
    fd = os.open(path, flags)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def save_figure(fig, out, dpi=120):
    out_dir = os.path.dirname(os.path.abspath(out))
    tmp = os.path.join(out_dir, "." + os.path.basename(out) + f".partial.{os.getpid()}.png")
    try:
        fig.savefig(tmp, dpi=dpi)
        _sync(tmp)
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    try:
        _sync(out_dir, os.O_RDONLY | os.O_DIRECTORY)
    except OSError as e:  # a file system without folder sync is no failure
        if e.errno != errno.EINVAL:
            raise
