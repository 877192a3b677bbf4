#!/usr/bin/env bash
# CUDA specifics for provision.sh's Kokkos 3.4.01 build (compile-tested with nvcc 13.0).
#
#   bash cmake/kokkos-cuda.sh cmake-args SRC   extra Kokkos CMake arguments, one line
#   bash cmake/kokkos-cuda.sh patch SRC        minimal fixes to the unpacked Kokkos at SRC
#
# Kokkos 3.4 predates CUDA 13; the fixes below are guarded so they change nothing
# with older CUDA, and applying them twice changes nothing either.
set -euo pipefail

cmd="${1:-}"
src="${2:-}"
if [ -z "$cmd" ] || [ ! -d "$src/core/src/Cuda" ]; then
  echo "usage: kokkos-cuda.sh cmake-args|patch KOKKOS_SOURCE_DIR" >&2; exit 2
fi
src=$(cd "$src" && pwd)

case "$cmd" in
cmake-args)
  # nvcc_wrapper is the C++ compiler for Kokkos and its users. Static libraries and
  # the static CUDA runtime, so that binaries need only the CUDA driver at run time.
  # Kokkos 3.4 knows no Hopper arch and Kokkos::initialize aborts when the major
  # compute capability its own kernels were compiled for differs from the GPU's, so
  # the library also carries sm_90 code (H100/H200), through patch (3b).
  cuda_root="${CUDA_ROOT:-/usr/local/cuda}"
  cudart=$cuda_root/lib64/libcudart_static.a
  [ -f "$cudart" ] || cudart=$cuda_root/lib/libcudart_static.a
  [ -f "$cudart" ] || { echo "kokkos-cuda.sh: no libcudart_static.a under $cuda_root (set CUDA_ROOT)" >&2; exit 1; }
  echo "-DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ARCH_AMPERE80=ON" \
       "-DCMAKE_CXX_COMPILER=$src/bin/nvcc_wrapper -DBUILD_SHARED_LIBS=OFF" \
       "-DCMAKE_CXX_FLAGS=--generate-code=arch=compute_90,code=sm_90" \
       "-DCUDAToolkit_ROOT=$cuda_root -DCUDA_cudart_LIBRARY=$cudart"
  ;;
patch)
  half="$src/core/src/Cuda/Kokkos_Cuda_Half.hpp"
  space="$src/core/src/Cuda/Kokkos_CudaSpace.cpp"
  wrapper="$src/bin/nvcc_wrapper"

  # (1) CUDA 13: __half's conversions from half_t are no longer found implicitly and
  # __half2double is gone. In the CUDA >= 11.1 branch ("CUDA 11.1 versions follow") pass
  # the storage type explicitly and widen __half2float's result to double. Also define
  # the bool conversions that branch forgot (a warning in every user file, so -Werror
  # breaks where Kokkos is not included as a system header).
  grep -q 'hullpoint' "$half" || perl -0pi -e '
    s{(#else  // CUDA 11.1 versions follow\n)}{$1
// hullpoint: CUDA 13 needs the explicit conversion of half_t to its storage type.
#if CUDART_VERSION >= 13000
#define KOKKOS_IMPL_HALF_ARG(v) static_cast<half_t::impl_type>(v)
// hullpoint: this branch lacks the bool conversions (declared above, used by
// half_t): every file that includes Kokkos_Core.hpp warns "used but never defined".
KOKKOS_INLINE_FUNCTION
half_t cast_to_half(bool val) { return cast_to_half(static_cast<float>(val)); }
template <class T>
KOKKOS_INLINE_FUNCTION std::enable_if_t<std::is_same<T, bool>::value, T>
cast_from_half(half_t val) { return static_cast<T>(cast_from_half<float>(val)); }
#else
#define KOKKOS_IMPL_HALF_ARG(v) (v)
#endif
};
    s{\n\s*return __half2double\(val\);}{\n#if CUDART_VERSION >= 13000  // hullpoint: no __half2double in CUDA 13
  return static_cast<double>(__half2float(KOKKOS_IMPL_HALF_ARG(val)));
#else
  return __half2double(val);
#endif};
    s{(cast_from_half\(half_t val\) \{\n\s*return __half2\w+)\(val\)}{$1(KOKKOS_IMPL_HALF_ARG(val))}g;
  ' "$half"

  # (2) CUDA 13: cudaMemPrefetchAsync takes a cudaMemLocation and flags.
  grep -q 'hullpoint' "$space" || perl -0pi -e '
    s{(\n\s*)CUDA_SAFE_CALL\(cudaMemPrefetchAsync\(ptr, bytes, space.cuda_device\(\),\s*space.cuda_stream\(\)\)\);}{
#if CUDART_VERSION >= 13000  // hullpoint: CUDA 13 signature (location, flags)
    cudaMemLocation loc{};
    loc.type = cudaMemLocationTypeDevice;
    loc.id   = space.cuda_device();
    CUDA_SAFE_CALL(cudaMemPrefetchAsync(ptr, bytes, loc, 0, space.cuda_stream()));
#else$&
#endif};
  ' "$space"

  # (3a) nvcc 12+ rejects nvcc_wrapper's default sm_35, which CMake's compiler checks
  # (for Kokkos and for every downstream project) use; default to our AMPERE80 arch.
  # (3b) nvcc_wrapper allows one -arch/-gencode and hands unknown flags to the host
  # compiler; pass nvcc's --generate-code=... through, to add GPUs beside -arch=sm_80.
  # shellcheck disable=SC2016  # $cuda_args and $1 belong to nvcc_wrapper
  grep -q 'hullpoint' "$wrapper" || sed -i \
    -e 's|^default_arch="sm_35"$|default_arch="sm_80"  # hullpoint: nvcc 13 rejects sm_35|' \
    -e 's#^  \#Handle -arch argument .* with = sign$#  --generate-code=*)  \# hullpoint: extra code targets go to nvcc\n    cuda_args="$cuda_args $1"\n    ;;\n&#' \
    "$wrapper"

  # Fail loudly if this Kokkos differs from the one the fixes were written for.
  if [ "$(grep -c 'KOKKOS_IMPL_HALF_ARG(val)' "$half")" -lt 8 ] \
     || ! grep -q 'cudaMemPrefetchAsync(ptr, bytes, loc, 0' "$space" \
     || ! grep -q '^default_arch="sm_80"' "$wrapper" || ! grep -q '^  --generate-code=' "$wrapper"; then
    echo "kokkos-cuda.sh: patch did not apply to $src" >&2; exit 1
  fi
  ;;
*) echo "kokkos-cuda.sh: unknown subcommand '$cmd'" >&2; exit 2 ;;
esac
