#!/usr/bin/env bash
# Shared by the shell scripts: install what the build needs, configure, build; --help.
# Sourced, not run.

EROS_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# What building and running need (with libjs-three for the 3D replay and the dashboard,
# python3-pil for animate.py's GIFs, python3-cmaes for balance_search.py).
EROS_PACKAGES=(cmake g++ make pkg-config libbullet-dev libeigen3-dev libcxxopts-dev nlohmann-json3-dev
               catch2 liburdfdom-dev libtinyxml-dev python3-matplotlib openmpi-bin libopenmpi-dev
               slurm-wlm munge libjs-three python3-pil python3-cmaes)
# What the tests need on top: headless Chromium and its driver for browser_check, ffmpeg
# for animate.py's MP4s, DEAP and Optuna for the examples that run eros inside them, venv,
# pip and setuptools to install the Python package into a fresh venv (venv_check).
EROS_TEST_PACKAGES=(chromium chromium-driver ffmpeg python3-deap python3-optuna python3-venv python3-pip
                    python3-setuptools)

# Installs the Debian packages that are missing (apt-get; sudo when not root): the
# arguments, or EROS_PACKAGES without any.
eros_install_packages() {
  local wanted=("$@") missing=()
  [ ${#wanted[@]} -gt 0 ] || wanted=("${EROS_PACKAGES[@]}")
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "eros: installing ${missing[*]}" >&2
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

# eros_usage SCRIPT [ARGS...]: with -h or --help first in ARGS, prints SCRIPT's opening
# comment (its usage) and exits 0.
eros_usage() {
  local script="$1"
  shift
  case "${1:-}" in
    -h | --help)
      sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$script" | sed '/^#!/d'
      exit 0
      ;;
  esac
}

# eros_build DIR [cmake options...]: configures (once) and builds into DIR.
eros_build() {
  local dir="$1"
  shift
  cmake -S "$EROS_ROOT" -B "$dir" "$@" >/dev/null
  cmake --build "$dir" -j "$(nproc)"
}
