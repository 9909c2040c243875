#!/usr/bin/python3
"""Every script in scripts/, scripts/examples/ (and its slurm/) and tests/scripts/ is executable, starts
with the project's shebang (#!/usr/bin/python3 or #!/usr/bin/env bash) and answers
--help with its usage (exit 0, nothing built or run), from any working directory.
scripts/eroslib.py, scripts/viewerlib.py and tests/scripts/checklib.py are modules (no shebang, not executable);
scripts/lib.sh is sourced.

    /usr/bin/python3 tests/scripts/scripts_check.py

Prints "scripts_check: ok", or exits non-zero naming each script that fails.
"""
import argparse
import os
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..")
FOLDERS = ["scripts", os.path.join("scripts", "examples"), os.path.join("scripts", "examples", "slurm"),
           os.path.join("tests", "scripts")]
SHEBANG = {".py": "#!/usr/bin/python3", ".sh": "#!/usr/bin/env bash", ".sbatch": "#!/usr/bin/env bash"}
MODULES = {os.path.join("scripts", "eroslib.py"), os.path.join("scripts", "viewerlib.py"),
           os.path.join("tests", "scripts", "checklib.py")}
SOURCED = {os.path.join("scripts", "lib.sh")}


def main():
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    problems, count = [], 0
    for folder in FOLDERS:
        for name in sorted(os.listdir(os.path.join(ROOT, folder))):
            relative = os.path.join(folder, name)
            path = os.path.join(ROOT, relative)
            extension = os.path.splitext(name)[1]
            if extension not in SHEBANG or not os.path.isfile(path):
                continue
            with open(path) as f:
                first = f.readline().rstrip("\n")
            if relative in MODULES:
                if first.startswith("#!") or os.access(path, os.X_OK):
                    problems.append(f"{relative}: a module, not a script (no shebang, not executable)")
                continue
            count += 1
            if first != SHEBANG[extension]:
                problems.append(f"{relative}: first line {first!r}, expected {SHEBANG[extension]!r}")
            if not os.access(path, os.X_OK):
                problems.append(f"{relative}: not executable")
            if relative in SOURCED or not os.access(path, os.X_OK):
                continue
            with tempfile.TemporaryDirectory() as elsewhere:  # not the repository: paths must not depend on it
                done = subprocess.run([os.path.realpath(path), "--help"], cwd=elsewhere, capture_output=True,
                                      text=True, timeout=60, stdin=subprocess.DEVNULL)
            if done.returncode != 0 or len(done.stdout.strip().splitlines()) < 2:
                problems.append(f"{relative} --help: exit {done.returncode}, {len(done.stdout)} bytes of usage; "
                                f"stderr: {done.stderr.strip()[-300:]}")
    for p in problems:
        print(f"scripts_check: {p}", file=sys.stderr)
    if problems:
        sys.exit(1)
    print(f"scripts_check: ok ({count} scripts)")


if __name__ == "__main__":
    main()
