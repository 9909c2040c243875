"""Finding the eros binary: --eros, else $EROS, else the checkout's build/eros (when the
package runs from a checkout), else `eros` on PATH; a clear message when there is none."""
import os
import shutil
import sys

from eros.checkout import CHECKOUT

BUILD_EROS = os.path.join(CHECKOUT, "build", "eros") if CHECKOUT else None


def _executable(path):
    return os.path.isfile(path) and os.access(path, os.X_OK)


def default_eros():
    """The eros binary: $EROS when set, else the checkout's build/eros, else `eros` on PATH.
    When none is there: the checkout's build/eros (to be built), else "eros"."""
    if os.environ.get("EROS"):
        return os.environ["EROS"]
    if BUILD_EROS and _executable(BUILD_EROS):
        return BUILD_EROS
    return shutil.which("eros") or BUILD_EROS or "eros"


def add_eros_argument(parser):
    """The --eros option every script takes (default: default_eros())."""
    parser.add_argument("--eros", default=default_eros(), metavar="PATH",
                        help="the eros binary (default: $EROS, else <repo>/build/eros, else eros on PATH: "
                             "%(default)s)")


def require_eros(path, prog=None):
    """Exits with a message when PATH is not an executable file."""
    if not _executable(path):
        prefix = f"{prog}: " if prog else ""
        sys.exit(f"{prefix}{path}: no eros binary (build it first: scripts/run.sh or cmake --build build; "
                 "or give --eros PATH, or set EROS, or put eros on PATH)")
