#!/usr/bin/env bash
# Installs, on Debian 12 as root, every package the build, the tests and the benchmark need.
# Does nothing (and needs no network) when they are all present already.
set -eu
PKGS="build-essential cmake pkg-config openmpi-bin libopenmpi-dev libpng-dev libglm-dev libsimgrid-dev gnuplot-nox python3"
missing=""
for p in $PKGS; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
if [ -z "$missing" ]; then
  exit 0
fi
if [ "$(id -u)" != 0 ]; then
  echo "install-deps: missing packages:$missing; run this script as root (or: sudo apt-get install$missing)" >&2
  exit 1
fi
echo "install-deps: installing$missing"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends $missing
