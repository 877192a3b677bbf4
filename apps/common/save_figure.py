"""Writes a matplotlib figure as PNG under a temporary name beside the
target and renames it into place, so an interrupted plot never leaves a
truncated file. Shared by the apps' plot scripts."""

import os


def save_figure(fig, out, dpi=120):
    out_dir = os.path.dirname(os.path.abspath(out))
    tmp = os.path.join(out_dir, "." + os.path.basename(out) + f".partial.{os.getpid()}.png")
    try:
        fig.savefig(tmp, dpi=dpi)
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
