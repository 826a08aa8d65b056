#!/bin/sh
# icet_fetch.sh: IceT 2.2 (ParaView's compositor) beside this project, to be measured on this
# machine by bench/icet_bench.c and bench/compose_icet.py --icet (docs/COMPOSITION.md, "Against
# IceT").
#
#   sh bench/icet_fetch.sh [DIR]          (DIR: default out/icet-peer under the project root)
#
# 1. Unless DIR already holds IceT's headers and libraries: `apt-get download paraview
#    paraview-dev` (Debian 12's, IceT 2.2.0 inside; `apt-get update` first only when the download
#    fails) into a temporary folder, `dpkg-deb -x` both there, and copy only IceT's public headers
#    (IceT.h, IceTConfig.h, IceTMPI.h) into DIR/include and the libvtkIceTCore / libvtkIceTMPI
#    shared libraries, with their symlinks, into DIR/lib. Nothing is installed: the two libraries
#    need only libc, libm and Open MPI, which the project already uses.
# 2. Unless DIR/icet_bench is newer than bench/icet_bench.c and the libraries: compiles it with
#    mpicc against DIR/include and DIR/lib, with the rpath $ORIGIN/lib (DIR can move as a whole).
#
# Prints what it did; exits non-zero with a message when apt-get cannot fetch the packages or a
# step fails. Running it again does nothing.
set -eu

here=$(CDPATH= cd -- "$(dirname -- "$0")" && pwd)
root=$(dirname -- "$here")
dir=${1:-"$root/out/icet-peer"}
src="$here/icet_bench.c"

say() { printf 'icet_fetch: %s\n' "$*"; }
die() { printf 'icet_fetch: error: %s\n' "$*" >&2; exit 1; }

# true when DIR holds the three headers and both libraries (each libX.so resolving to a file)
have_lib() {
  for f in "$1"/lib/libvtkIceT"$2"*.so; do
    [ -e "$f" ] && return 0
  done
  return 1
}
have_icet() {
  for h in IceT.h IceTConfig.h IceTMPI.h; do
    [ -f "$1/include/$h" ] || return 1
  done
  have_lib "$1" Core && have_lib "$1" MPI
}

mkdir -p "$dir" || die "cannot create $dir"
dir=$(CDPATH= cd -- "$dir" && pwd)

if have_icet "$dir"; then
  say "IceT headers and libraries already in $dir (nothing fetched)"
else
  command -v apt-get >/dev/null 2>&1 || die "apt-get not found: IceT is fetched from Debian 12's paraview packages"
  command -v dpkg-deb >/dev/null 2>&1 || die "dpkg-deb not found"
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/icet_fetch.XXXXXX")
  trap 'rm -rf "$tmp"' EXIT INT TERM
  mkdir "$tmp/deb" "$tmp/x"
  say "downloading paraview and paraview-dev (apt-get download, not installed) into $tmp/deb"
  # the _apt user cannot write into a root-owned mktemp folder: as root apt-get then warns that
  # the download is unsandboxed, which is harmless here
  if ! (cd "$tmp/deb" && apt-get download paraview paraview-dev); then
    say "download failed; running apt-get update and trying again"
    apt-get update || die "apt-get update failed (no network or no Debian sources?)"
    (cd "$tmp/deb" && apt-get download paraview paraview-dev) ||
      die "apt-get download paraview paraview-dev failed: cannot fetch IceT (Debian 12's paraview packages are needed)"
  fi
  for deb in "$tmp"/deb/*.deb; do
    [ -f "$deb" ] || die "apt-get download left no .deb in $tmp/deb"
    say "unpacking $(basename "$deb")"
    dpkg-deb -x "$deb" "$tmp/x" || die "dpkg-deb -x $deb failed"
  done
  inc=$(find "$tmp/x" -type f -name IceT.h -path '*/vtkicet/*' | head -n 1)
  [ -n "$inc" ] || die "no IceT.h in the paraview-dev package"
  inc=$(dirname "$inc")
  libs=$(find "$tmp/x" -name 'libvtkIceTCore*.so' | head -n 1)
  [ -n "$libs" ] || die "no libvtkIceTCore*.so in the paraview packages"
  libs=$(dirname "$libs")
  mkdir -p "$dir/include" "$dir/lib"
  for h in IceT.h IceTConfig.h IceTMPI.h; do
    [ -f "$inc/$h" ] || die "$h missing from $inc"
    cp "$inc/$h" "$dir/include/"
  done
  # the libraries and their symlinks (libX.so -> libX.so.1 -> libX.so.5.11), links kept as links
  for f in "$libs"/libvtkIceTCore*.so* "$libs"/libvtkIceTMPI*.so*; do
    [ -e "$f" ] || [ -L "$f" ] || die "missing $f"
    cp -P "$f" "$dir/lib/"
  done
  have_icet "$dir" || die "copied files do not make a usable IceT in $dir"
  version=$(sed -n 's/^#define ICET_VERSION *"\(.*\)"/\1/p' "$dir/include/IceTConfig.h")
  say "IceT ${version:-?} headers into $dir/include: $(cd "$dir/include" && echo *)"
  say "IceT libraries into $dir/lib: $(cd "$dir/lib" && echo *)"
  rm -rf "$tmp"
  trap - EXIT INT TERM
fi

# the benchmark, rebuilt when missing or older than its source or the libraries
bin="$dir/icet_bench"
core=$(ls "$dir"/lib/libvtkIceTCore*.so | head -n 1)
mpi=$(ls "$dir"/lib/libvtkIceTMPI*.so | head -n 1)
if [ -x "$bin" ] && [ -z "$(find "$src" "$core" "$mpi" -newer "$bin" 2>/dev/null)" ]; then
  say "$bin is up to date (not rebuilt)"
else
  [ -f "$src" ] || die "no $src"
  command -v mpicc >/dev/null 2>&1 || die "mpicc not found (Debian: libopenmpi-dev)"
  # linked by the .so paths: the binary needs the sonames (libvtkIceT*-pv5.11.so.1), found
  # through the rpath $ORIGIN/lib
  set -- mpicc -std=c11 -O2 -Wall -Wextra -D_POSIX_C_SOURCE=200809L -I"$dir/include" -o "$bin.tmp" "$src" \
    "$mpi" "$core" -Wl,-rpath,'$ORIGIN/lib' -lm
  say "building: $*"
  "$@" || die "compiling $src failed"
  mv "$bin.tmp" "$bin"
  say "built $bin"
fi
