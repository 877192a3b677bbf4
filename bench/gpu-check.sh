#!/usr/bin/env bash
# Runs a CUDA build's tests and hullpoint-bench on the GPU of this machine and
# prints a summary table as its last lines. Exit status: 0 when every test
# binary passed and the benchmarks ran, 1 otherwise, 2 on a usage error.
#
#   bench/gpu-check.sh [--dry-run] [--build DIR] [--out DIR] [--configure]
#                      [--bench-filter REGEX] [--pack DIR] [--link-source]
#
#   --build DIR         CUDA build folder (default build/cuda), or a folder or .tar.gz made by --pack
#   --out DIR           logs, JUnit XML, bench.json, device.txt (default $OUT, else gpu-check-out)
#   --configure         first configure and build DIR with the cuda preset (needs nvcc,
#                       the CUDA Kokkos of cmake/provision.sh and the build dependencies)
#   --bench-filter RE   --benchmark_filter for hullpoint-bench (default: every benchmark)
#   --pack DIR          copy only what runs (test binaries, hullpoint-bench and the shared
#                       libraries that a bare CUDA machine lacks) into DIR, then stop;
#                       DIR ending in .tar.gz: a tarball of that (~25 MB instead of ~80 MB);
#                       `--build DIR` runs from either
#   --link-source       when the source folder the build was configured in is gone (a copy of
#                       the tree elsewhere), symlink it to this checkout: test_io reads decks there
#   --dry-run           print what would run, run nothing, exit 0
#
# Time limits (seconds, environment): GPU_CHECK_BUDGET=450 for all tests and
# benchmarks together, GPU_CHECK_TEST_TIMEOUT=90 per test binary,
# GPU_CHECK_BENCH_TIMEOUT=240 for hullpoint-bench, GPU_CHECK_BUILD_TIMEOUT=3000 for --configure.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build/cuda"
out="${OUT:-gpu-check-out}"
dry_run=0
configure=0
bench_filter=""
pack=""
link_source=0

usage() { sed -n '2,21p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
need_arg() { if [ $# -lt 2 ] || [ -z "$2" ]; then echo "gpu-check: $1 needs a value" >&2; exit 2; fi; }
while [ $# -gt 0 ]; do
  case "$1" in
    --dry-run) dry_run=1; shift ;;
    --configure) configure=1; shift ;;
    --link-source) link_source=1; shift ;;
    --build) need_arg "$@"; build="$2"; shift 2 ;;
    --build=*) build="${1#*=}"; shift ;;
    --out) need_arg "$@"; out="$2"; shift 2 ;;
    --out=*) out="${1#*=}"; shift ;;
    --bench-filter) need_arg "$@"; bench_filter="$2"; shift 2 ;;
    --bench-filter=*) bench_filter="${1#*=}"; shift ;;
    --pack) need_arg "$@"; pack="$2"; shift 2 ;;
    --pack=*) pack="${1#*=}"; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "gpu-check: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

budget=${GPU_CHECK_BUDGET:-450}
test_timeout=${GPU_CHECK_TEST_TIMEOUT:-90}
bench_timeout=${GPU_CHECK_BENCH_TIMEOUT:-240}
build_timeout=${GPU_CHECK_BUILD_TIMEOUT:-3000}

abspath() { case "$1" in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
build=$(abspath "$build")
out=$(abspath "$out")
case "$build" in
  *.tar.gz)  # a --pack tarball: unpack it beside nothing that comes back in $OUT
    [ -f "$build" ] || { echo "gpu-check: no $build" >&2; exit 1; }
    unpacked=$(mktemp -d "${TMPDIR:-/tmp}/gpu-check-pack.XXXXXX")
    trap 'rm -rf "$unpacked"' EXIT
    tar -xzf "$build" -C "$unpacked"
    build="$unpacked"
    ;;
esac
say() { echo "gpu-check: $*"; }
show() { printf '  %s\n' "$*"; }  # a command as --dry-run lists it

# ------------------------------------------------------------------ configure
if [ "$configure" = 1 ]; then
  if [ "$dry_run" = 1 ]; then
    say "would configure and build $build:"
    show "(cd $root && timeout $build_timeout cmake --preset cuda -B $build)"
    show "timeout $build_timeout cmake --build $build -j $(nproc)"
  else
    say "configuring and building $build with the cuda preset"
    (cd "$root" && timeout "$build_timeout" cmake --preset cuda -B "$build")
    timeout "$build_timeout" cmake --build "$build" -j "$(nproc)"
  fi
fi

# ------------------------------------------------------------------ discovery
# Catch2 test binaries (test_headers_self_contained is a compile check with no
# cases) and hullpoint-bench, in a build folder or a --pack copy.
tests=()
bench=""
if [ -d "$build/tests" ]; then
  while IFS= read -r f; do tests+=("$f"); done < <(
    find "$build/tests" -type f -perm -u+x -name 'test_*' ! -path '*/CMakeFiles/*' \
         ! -name 'test_headers_self_contained' ! -name '*.*' | sort)
fi
[ -x "$build/bench/hullpoint-bench" ] && bench="$build/bench/hullpoint-bench"

if [ ${#tests[@]} -eq 0 ] && [ -z "$bench" ]; then
  if [ "$dry_run" = 1 ] && [ "$configure" = 1 ]; then
    say "then: every test binary under $build/tests and $build/bench/hullpoint-bench, once built"
    exit 0
  elif [ "$dry_run" = 1 ]; then
    say "$build holds no test binaries or hullpoint-bench (not built yet); --configure would build it:"
    show "(cd $root && cmake --preset cuda -B $build) && cmake --build $build -j $(nproc)"
    exit 0
  fi
  say "error: no test binaries under $build/tests and no $build/bench/hullpoint-bench (build it, or pass --configure)" >&2
  exit 1
fi

# Libraries resolved outside glibc: what a bare CUDA machine may lack.
nonsystem_libs() {  # nonsystem_libs BINARY...
  ldd "$@" 2>/dev/null | awk '$2 == "=>" && $3 ~ /^\// { print $1, $3 }' \
    | grep -Ev '^(linux-vdso|ld-linux|libc\.|libm\.|libpthread\.|libdl\.|librt\.|libresolv\.|libcuda\.)' \
    | sort -u || true
}

# ------------------------------------------------------------------ pack
if [ -n "$pack" ]; then
  pack=$(abspath "$pack")
  tarball=""
  case "$pack" in *.tar.gz) tarball="$pack"; pack="${pack%.tar.gz}" ;; esac
  all=("${tests[@]}"); [ -n "$bench" ] && all+=("$bench")
  if [ "$dry_run" = 1 ]; then
    say "would copy into $pack${tarball:+ and pack it into $tarball}:"
    for f in "${all[@]}"; do show "${f#"$build"/}"; done
    nonsystem_libs "${all[@]}" | while read -r name path; do show "lib/$name (from $path)"; done
    exit 0
  fi
  if [ -e "$pack" ] && [ ! -f "$pack/source-dir" ] && [ -n "$(ls -A "$pack" 2>/dev/null)" ]; then
    say "error: $pack exists and is no --pack folder; not replacing it" >&2; exit 1
  fi
  rm -rf "$pack"
  mkdir -p "$pack/lib"
  for f in "${all[@]}"; do
    rel=${f#"$build"/}
    mkdir -p "$pack/$(dirname "$rel")"
    cp -p "$f" "$pack/$rel"
  done
  nonsystem_libs "${all[@]}" | while read -r name path; do cp -pL "$path" "$pack/lib/$name"; done
  src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null || true)
  [ -n "$src" ] || src=$(cat "$build/source-dir" 2>/dev/null || true)
  echo "$src" > "$pack/source-dir"
  if [ -n "$tarball" ]; then
    tar -czf "$tarball.partial" -C "$pack" . && mv "$tarball.partial" "$tarball"
    rm -rf "$pack"
    pack="$tarball"
  fi
  say "packed $(du -sh "$pack" | cut -f1) into $pack; run there: bench/gpu-check.sh --build $pack"
  exit 0
fi

# ------------------------------------------------------------------ environment
if [ -d "$build/lib" ]; then export LD_LIBRARY_PATH="$build/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"; fi
src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null || true)
[ -n "$src" ] || src=$(cat "$build/source-dir" 2>/dev/null || true)
if [ -n "$src" ] && [ ! -e "$src" ]; then
  if [ "$link_source" = 1 ]; then
    if [ "$dry_run" = 1 ]; then show "mkdir -p $(dirname "$src") && ln -s $root $src"
    else mkdir -p "$(dirname "$src")" && ln -s "$root" "$src" && say "linked $src -> $root"; fi
  else
    say "warning: the build's source folder $src is gone; test_io reads decks there (pass --link-source)"
  fi
fi
missing=$(ldd "${tests[@]}" ${bench:+"$bench"} 2>/dev/null | awk '/not found/ { print $1 }' | sort -u | tr '\n' ' ' || true)
[ -z "$missing" ] || say "warning: shared libraries not found: $missing(make a --pack copy on the build machine)"

bench_args=(--benchmark_out="$out/bench.json" --benchmark_out_format=json --benchmark_min_time=0.2)
[ -n "$bench_filter" ] && bench_args+=(--benchmark_filter="$bench_filter")

if [ "$dry_run" = 1 ]; then
  say "would write into $out; budget ${budget}s in all"
  [ -n "${LD_LIBRARY_PATH:-}" ] && show "export LD_LIBRARY_PATH=$LD_LIBRARY_PATH"
  show "nvidia-smi -L; nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv > $out/device.txt"
  for t in "${tests[@]}"; do
    n=$(basename "$t")
    show "timeout -k 10 $test_timeout $t --reporter junit --out $out/$n.xml > $out/$n.log 2>&1"
  done
  if [ -n "$bench" ]; then show "timeout -k 10 $bench_timeout $bench ${bench_args[*]} > $out/bench.log 2>&1"
  else show "(no hullpoint-bench in $build)"; fi
  exit 0
fi

# ------------------------------------------------------------------ run
mkdir -p "$out"
start=$(date +%s)
left() { echo $(( budget - ($(date +%s) - start) )); }
limit() { local l; l=$(left); [ "$l" -lt "$1" ] && echo "$l" || echo "$1"; }  # limit MAX
now() { date +%s.%N; }

{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "host: $(uname -n) $(uname -srm)"
  echo "build: $build"
  if command -v nvidia-smi >/dev/null 2>&1; then
    timeout 30 nvidia-smi -L || true
    timeout 30 nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv || true
  else
    echo "nvidia-smi: not found"
  fi
  if command -v nvcc >/dev/null 2>&1; then nvcc --version | tail -n 2; fi
} > "$out/device.txt" 2>&1
say "device: $(grep -m1 '^GPU' "$out/device.txt" || echo 'no nvidia-smi')"

# junit_counts XML -> "passed failed complete assertions_failed" (Catch2 v2: one
# <testcase> per leaf section; a failed one holds <failure> or <error>).
junit_counts() {
  [ -f "$1" ] || { echo "0 0 0 0"; return 0; }
  awk '
    /<testsuite / { if (match($0, /failures="[0-9]+"/)) af += substr($0, RSTART + 10, RLENGTH - 11)
                    if (match($0, /errors="[0-9]+"/)) af += substr($0, RSTART + 8, RLENGTH - 9) }
    /<testcase / { n++; open = ($0 !~ /\/>[[:space:]]*$/); bad = 0; next }
    open && /<(failure|error)[ >\/]/ { if (!bad) { bad = 1; nf++ } }
    /<\/testcase>/ { open = 0 }
    /<\/testsuites>/ { done = 1 }
    END { printf "%d %d %d %d\n", n - nf, nf, done, af }' "$1"
}
failed_cases() {
  [ -f "$1" ] || return 0
  awk '/<testcase / { name = $0; sub(/.* name="/, "", name); sub(/".*/, "", name) }
       /<(failure|error)[ >\/]/ && name != "" { if (++c <= 20) print name; name = "" }' "$1"
}

rows=()
status=0
for t in "${tests[@]}"; do
  n=$(basename "$t")
  if [ "$(left)" -lt 5 ]; then rows+=("$n|skipped|-|-|-|budget"); status=1; continue; fi
  l=$(limit "$test_timeout")
  say "running $n (timeout ${l}s)"
  rm -f "$out/$n.xml"
  t0=$(now)
  rc=0
  (cd "$out" && timeout -k 10 "$l" "$t" --reporter junit --out "$out/$n.xml") > "$out/$n.log" 2>&1 || rc=$?
  secs=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
  read -r passed failed complete af < <(junit_counts "$out/$n.xml")
  if [ "$rc" = 124 ] || [ "$rc" = 137 ]; then verdict="timeout"
  elif [ "$complete" != 1 ]; then verdict="crashed rc=$rc"
  elif [ "$rc" != 0 ] || [ "$failed" != 0 ]; then verdict="FAILED"
  else verdict="passed"; fi
  [ "$verdict" = passed ] || status=1
  rows+=("$n|$verdict|$passed|$failed|$af|$secs")
  if [ "$verdict" != passed ]; then
    failed_cases "$out/$n.xml" | sed "s/^/gpu-check:   $n failed: /"
    tail -n 5 "$out/$n.log" | sed "s/^/gpu-check:   $n log: /"
  fi
done

bench_rc="-"
if [ -n "$bench" ]; then
  l=$(limit "$bench_timeout")
  if [ "$(left)" -lt 10 ]; then bench_rc="skipped (budget)"; status=1
  else
    say "running hullpoint-bench (timeout ${l}s)"
    rm -f "$out/bench.json"
    bench_rc=0
    timeout -k 10 "$l" "$bench" "${bench_args[@]}" > "$out/bench.log" 2>&1 || bench_rc=$?
    [ "$bench_rc" = 0 ] || { status=1; tail -n 5 "$out/bench.log" | sed 's/^/gpu-check:   bench log: /'; }
  fi
fi

# ------------------------------------------------------------------ table
human() {  # numbers with k/M/G/T, as Google Benchmark prints counters
  awk -v x="$1" 'BEGIN { if (x == "") { print "-"; exit }
    s = ""; if (x >= 1e12) { x /= 1e12; s = "T" } else if (x >= 1e9) { x /= 1e9; s = "G" }
    else if (x >= 1e6) { x /= 1e6; s = "M" } else if (x >= 1e3) { x /= 1e3; s = "k" }
    printf "%.4g%s/s", x, s }'
}
echo
echo "== gpu-check summary ($(grep -m1 '^GPU' "$out/device.txt" | sed 's/ (UUID.*//' || echo 'no GPU listed'); $out) =="
printf '%-28s %-16s %7s %7s %10s %8s\n' "test binary" "result" "passed" "failed" "asserts_bad" "seconds"
for r in "${rows[@]}"; do
  IFS='|' read -r a b c d e f <<< "$r"
  printf '%-28s %-16s %7s %7s %10s %8s\n' "$a" "$b" "$c" "$d" "$e" "$f"
done
if [ -n "$bench" ]; then
  printf '%-52s %14s %16s %16s\n' "benchmark (rc=$bench_rc)" "time" "particles/s" "bytes/s"
  if [ -s "$out/bench.json" ]; then
    # Google Benchmark's JSON has one key per line: read it with awk alone.
    awk '
      function flush() { if (name != "") print name "|" t "|" unit "|" p "|" b "|" err; name = ""; t = unit = p = b = err = "" }
      function val(line) { sub(/^[^:]*:[[:space:]]*/, "", line); sub(/,[[:space:]]*$/, "", line); gsub(/"/, "", line); return line }
      /"benchmarks":/ { inb = 1 }
      inb && /^[[:space:]]*"name":/ { flush(); name = val($0) }
      inb && /"real_time":/ { t = val($0) }
      inb && /"time_unit":/ { unit = val($0) }
      inb && /"particles_per_second":/ { p = val($0) }
      inb && /"bytes_per_second":/ { b = val($0) }
      inb && /"error_message":/ { err = val($0) }
      END { flush() }' "$out/bench.json" | while IFS='|' read -r name t unit p b err; do
        if [ -n "$err" ]; then printf '%-52s %s\n' "$name" "error: $err"; continue; fi
        printf '%-52s %14s %16s %16s\n' "$name" "$(awk -v x="$t" -v u="$unit" 'BEGIN { printf "%.4g %s", x, u }')" \
               "$(human "$p")" "$(human "$b")"
      done
  else
    echo "(no $out/bench.json: see $out/bench.log)"
  fi
fi
exit "$status"
