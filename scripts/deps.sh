#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian packages the build needs, only those that are missing.
# Usage: scripts/deps.sh [extra-package ...]
# Two group names stand for several packages: `python` (the Python
# package python/sqwell and its pytest suite) and `python-figures` (its
# example python/examples/paper_figures.py, which needs matplotlib).
set -eu
group() {
  case $1 in
  python) echo python3-cffi python3-numpy python3-pytest ;;
  python-figures) echo python3-cffi python3-numpy python3-matplotlib ;;
  *) echo "$1" ;;
  esac
}
need=""
# shellcheck disable=SC2046
for pkg in libgsl-dev pkg-config make gcc libc6-dev $(for a in "$@"; do group "$a"; done); do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    need="$need $pkg"
  fi
done
[ -z "$need" ] && exit 0
echo "deps: installing$need" >&2
if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $need >/dev/null
