#!/usr/bin/env bash
# Installs what hullpoint needs and only what is missing: Debian packages, and
# a Kokkos built from Debian's trilinos source package into a cache outside the
# clone. Idempotent: a second run checks, says so, and builds nothing.
#
#   bash cmake/provision.sh [--backend openmp|cuda] [--no-packages] [--print-prefix]
#
# Bring your own Kokkos instead: export Kokkos_ROOT=/path/to/kokkos/install
# (or Kokkos_DIR=/path/to/lib/cmake/Kokkos); then nothing is built here.
set -euo pipefail

backend=openmp
install_packages=1
print_prefix=0
while [ $# -gt 0 ]; do
  case "$1" in
    --backend) backend="${2:-}"; shift 2 ;;
    --backend=*) backend="${1#*=}"; shift ;;
    --no-packages) install_packages=0; shift ;;
    --print-prefix) print_prefix=1; shift ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "provision: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$backend" in
  openmp|cuda) ;;
  *) echo "provision: --backend must be 'openmp' or 'cuda', not '$backend'" >&2; exit 2 ;;
esac

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
kokkos_version=3.4.01
cache_root="${HULLPOINT_CACHE:-${HOME:-/root}/.cache/hullpoint}"
prefix="$cache_root/kokkos-$kokkos_version-$backend"

say() { [ "$print_prefix" = 1 ] && echo "provision: $*" >&2 || echo "provision: $*"; }
own_kokkos_hint="To use your own Kokkos (3.4 to 5.x) instead, install it and run:
  export Kokkos_ROOT=/path/to/kokkos/install   # then: cmake --preset openmp -DKokkos_ROOT=\$Kokkos_ROOT"
die() { echo "provision: error: $*" >&2; echo "$own_kokkos_hint" >&2; exit 1; }

is_root() { [ "$(id -u)" = 0 ]; }

# ---------------------------------------------------------------- packages
debian_packages=(
  cmake g++ make git ca-certificates dpkg-dev
  libeigen3-dev libhdf5-dev catch2 libbenchmark-dev libqhull-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  python3-matplotlib python3-h5py python3-numpy
  strace  # the crash-safety test kills runs inside chosen writes
  ccache  # the presets compile through it (HULLPOINT_CCACHE)
)

apt_updated=0
apt_update_once() {
  [ "$apt_updated" = 1 ] && return 0
  say "apt-get update"
  apt-get update -qq || die "apt-get update failed (no network to the package registry?)"
  apt_updated=1
}

install_missing_packages() {
  command -v dpkg-query >/dev/null 2>&1 || die "dpkg-query not found: this script needs a Debian (bookworm) system with apt"
  local missing=()
  for p in "${debian_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    say "Debian packages: all ${#debian_packages[@]} present"
    return 0
  fi
  command -v apt-get >/dev/null 2>&1 || die "apt-get not found; missing packages: ${missing[*]}"
  is_root || die "missing Debian packages (${missing[*]}) and not root: run as root, or install them first"
  apt_update_once
  say "installing Debian packages: ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    || die "apt-get install failed for: ${missing[*]}"
}

# ---------------------------------------------------------------- kokkos
user_kokkos() {
  local root="${Kokkos_ROOT:-}" dir="${Kokkos_DIR:-}"
  [ -n "$root$dir" ] || return 1
  if [ -n "$dir" ] && [ ! -f "$dir/KokkosConfig.cmake" ]; then
    echo "provision: error: Kokkos_DIR=$dir has no KokkosConfig.cmake" >&2; exit 1
  fi
  if [ -n "$root" ] && ! ls "$root"/lib*/cmake/Kokkos/KokkosConfig.cmake >/dev/null 2>&1; then
    echo "provision: error: Kokkos_ROOT=$root has no lib*/cmake/Kokkos/KokkosConfig.cmake" >&2; exit 1
  fi
  say "using your Kokkos (${root:-$dir}); building nothing"
  [ "$print_prefix" = 1 ] && echo "${root:-$dir}"
  return 0
}

kokkos_stamp="$prefix/.hullpoint-provisioned"
kokkos_present() { [ -f "$kokkos_stamp" ] && ls "$prefix"/lib*/cmake/Kokkos/KokkosConfig.cmake >/dev/null 2>&1; }

# The deb-src entries mirror the machine's own deb entries, so no registry host
# is ever written into this repository.
enable_deb_src() {
  if apt-get source --print-uris -qq trilinos >/dev/null 2>&1; then return 0; fi
  is_root || die "Kokkos must be built from Debian's trilinos source package, which needs root to enable deb-src entries"
  local out=/etc/apt/sources.list.d/hullpoint-deb-src.sources
  : > "$out.tmp"
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && [ "$f" != "$out" ] || continue
    awk 'BEGIN{RS=""; ORS="\n\n"} /(^|\n)Types:[^\n]*deb/ { sub(/Types:[^\n]*/, "Types: deb-src"); print }' "$f" >> "$out.tmp"
  done
  if [ -f /etc/apt/sources.list ]; then
    awk '$1=="deb" { $1="deb-src"; print }' /etc/apt/sources.list > /etc/apt/sources.list.d/hullpoint-deb-src.list
  fi
  mv "$out.tmp" "$out"
  apt_updated=0
  apt_update_once
  apt-get source --print-uris -qq trilinos >/dev/null 2>&1 \
    || die "no source package 'trilinos' after enabling deb-src entries derived from /etc/apt"
}

check_disk() {  # check_disk DIR MiB
  local avail
  avail=$(df -Pm "$1" | awk 'NR==2 {print $4}')
  [ "${avail:-0}" -ge "$2" ] || die "disk full: $1 has ${avail:-0} MiB free, need $2 MiB to build Kokkos"
}

kokkos_cmake_args() {
  local common=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_STANDARD=17 -DCMAKE_CXX_EXTENSIONS=OFF
                -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DKokkos_ENABLE_SERIAL=ON
                -DKokkos_ENABLE_TESTS=OFF -DKokkos_ENABLE_EXAMPLES=OFF)
  case "$backend" in
    openmp) echo "${common[@]}" -DKokkos_ENABLE_OPENMP=ON ;;
    cuda)   echo "${common[@]}" $(bash "$here/kokkos-cuda.sh" cmake-args "$src") ;;
  esac
}

build_kokkos() {
  command -v cmake >/dev/null 2>&1 || die "cmake not found"
  mkdir -p "$cache_root" || die "cannot create the cache folder $cache_root"
  check_disk "$cache_root" 1500
  command -v apt-get >/dev/null 2>&1 || die "apt-get not found: cannot fetch Debian's trilinos source"
  enable_deb_src
  work=$(mktemp -d "$cache_root/.kokkos-work.XXXXXX")  # global: the EXIT trap reads it
  trap 'rm -rf "${work:-}"' EXIT
  say "downloading Debian's trilinos source package (Kokkos $kokkos_version is packages/kokkos)"
  (cd "$work" && apt-get source --download-only -qq trilinos >/dev/null 2>&1) \
    || die "download of the trilinos source package failed"
  local tarball
  tarball=$(ls "$work"/trilinos_*.orig.tar.* 2>/dev/null | head -n1)
  [ -n "$tarball" ] || die "the trilinos source package has no orig tarball"
  say "unpacking packages/kokkos only"
  tar -xf "$tarball" -C "$work" --wildcards '*/packages/kokkos/*' \
    || die "unpacking packages/kokkos failed (disk full?)"
  rm -f "$tarball"
  local src
  src=$(ls -d "$work"/*/packages/kokkos | head -n1)
  grep -q "set(Kokkos_VERSION_MINOR 4)" "$src/CMakeLists.txt" \
    || die "the trilinos source does not hold Kokkos $kokkos_version"
  if [ "$backend" = cuda ]; then bash "$here/kokkos-cuda.sh" patch "$src" || die "patching Kokkos for CUDA failed"; fi
  say "building Kokkos $kokkos_version ($backend) into $prefix"
  rm -rf "$prefix.partial"
  # shellcheck disable=SC2046
  cmake -S "$src" -B "$work/build" -DCMAKE_INSTALL_PREFIX="$prefix.partial" $(kokkos_cmake_args) \
    > "$work/configure.log" 2>&1 || { tail -n 30 "$work/configure.log" >&2; die "configuring Kokkos failed"; }
  cmake --build "$work/build" -j "$(nproc)" > "$work/build.log" 2>&1 \
    || { tail -n 30 "$work/build.log" >&2; check_disk "$cache_root" 100; die "building Kokkos failed"; }
  cmake --install "$work/build" > "$work/install.log" 2>&1 || die "installing Kokkos failed (disk full?)"
  echo "kokkos $kokkos_version backend=$backend args=$(kokkos_cmake_args)" > "$prefix.partial/.hullpoint-provisioned"
  rm -rf "$prefix"
  mv "$prefix.partial" "$prefix"
  say "Kokkos ready: $prefix"
}

# ---------------------------------------------------------------- main
if [ "$install_packages" = 1 ]; then install_missing_packages; fi
if user_kokkos; then exit 0; fi
if kokkos_present; then
  say "Kokkos $kokkos_version ($backend) present: $prefix"
else
  build_kokkos
fi
[ "$print_prefix" = 1 ] && echo "$prefix"
exit 0
