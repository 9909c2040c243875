"""Where the package runs from. In a checkout of the repository (scripts/eros/) the tools
default to the checkout's build/eros and results/; an installed copy has no checkout, and
they default to `eros` on PATH and to results/ in the working directory."""
import os

PACKAGE_DIR = os.path.dirname(os.path.realpath(__file__))


def _checkout_root():
    """The repository around scripts/eros/, or None when the package is installed."""
    root = os.path.dirname(os.path.dirname(PACKAGE_DIR))
    looks_like_checkout = (os.path.basename(os.path.dirname(PACKAGE_DIR)) == "scripts"
                           and os.path.isfile(os.path.join(root, "scripts", "lib.sh")))
    return root if looks_like_checkout else None


CHECKOUT = _checkout_root()
REPO = CHECKOUT or os.curdir  # the folder whose results/ the tools write by default
