"""Shared by the self-checks of the reference codes (check_taylor_reference.py,
check_noh_reference.py): run a reference binary and read its result lines,
collect pass/fail lines, and compare the constants it prints with a deck's."""

import subprocess
import sys
import tomllib


def run(binary, args, keys, timeout, constants=None):
    """Run the binary and return its `KEY VALUE` lines for `keys` as a dict of
    floats; its `constant TABLE.KEY VALUE` lines go into `constants` when
    given. A failed run, or one missing a key, ends the check."""
    cmd = [binary] + args
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except (OSError, subprocess.TimeoutExpired) as err:
        sys.exit("FAIL: could not run %s: %s" % (" ".join(cmd), err))
    if proc.returncode != 0:
        sys.exit("FAIL: %s exited with %d\n%s" % (" ".join(cmd), proc.returncode, proc.stderr))
    values = {}
    for line in proc.stdout.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[0] in keys:
            values[parts[0]] = float(parts[1])
        elif len(parts) == 3 and parts[0] == "constant" and constants is not None:
            constants[parts[1]] = float(parts[2])
    missing = [k for k in keys if k not in values]
    if missing:
        sys.exit("FAIL: %s printed no %s" % (" ".join(cmd), ", ".join(missing)))
    return values


class Checks:
    """Prints each check's line and remembers the failures."""

    def __init__(self):
        self.failures = []

    def __call__(self, case, ok, message):
        print("  %s: %s" % ("ok  " if ok else "FAIL", message))
        if not ok:
            self.failures.append("%s: %s" % (case, message))

    def constants(self, case, printed, deck_path):
        """Every constant the binary printed equals the deck's value."""
        with open(deck_path, "rb") as f:
            deck = tomllib.load(f)
        self(case, len(printed) > 0, "the binary printed %d constants" % len(printed))
        for key, value in sorted(printed.items()):
            table, name = key.split(".")
            in_deck = deck.get(table, {}).get(name)
            same = in_deck is not None and abs(value - in_deck) <= 1e-12 * abs(in_deck)
            self(case, same, "%s: reference %.12g, deck %s" % (key, value, in_deck))

    def exit_code(self):
        if self.failures:
            print("FAILED %d check(s):\n  %s" % (len(self.failures), "\n  ".join(self.failures)))
            return 1
        print("all checks passed")
        return 0
