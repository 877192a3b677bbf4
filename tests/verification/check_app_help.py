"""The apps' help: --help prints the usage and the options to stdout and
exits with 0; --kokkos-help lets Kokkos print its options and exits with 0,
with no deck or input needed and no file written.

    /usr/bin/python3 check_app_help.py WORK_DIR PROGRAM..."""

import os
import shutil
import subprocess
import sys


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def run(program, args, cwd):
    return subprocess.run([program, *args], cwd=cwd, capture_output=True, text=True, timeout=120)


def main():
    work, programs = sys.argv[1], sys.argv[2:]
    for program in programs:
        name = os.path.basename(program)
        # What a run would need, naming files that do not exist: --kokkos-help reads none of it.
        inputs = ["--input", "absent.csv", "--output", "pairs.csv"] if name == "hullpoint-neighbors" else \
            ["--deck", "absent.toml"]
        for args, wants in ((["--help"], ("sage: " + name, "--kokkos-help")), (["-h"], ("sage: " + name,)),
                            (["--kokkos-help"], ("--kokkos-",)), (["--kokkos-help", *inputs], ("--kokkos-",))):
            folder = os.path.join(work, name)
            shutil.rmtree(folder, ignore_errors=True)
            os.makedirs(folder)
            r = run(program, args, folder)
            what = f"{name} {' '.join(args)}"
            if r.returncode != 0:
                fail(f"{what}: exit {r.returncode}, stderr {r.stderr!r}")
            for want in wants:
                if want not in r.stdout:
                    fail(f"{what}: stdout lacks {want!r}:\n{r.stdout}")
            if "error" in r.stderr.lower() or "unknown" in r.stderr.lower():
                fail(f"{what}: stderr {r.stderr!r}")
            if os.listdir(folder):
                fail(f"{what} wrote {os.listdir(folder)}")
    print(f"help of {len(programs)} programs checked")


if __name__ == "__main__":
    main()
