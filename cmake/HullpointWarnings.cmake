# Warnings for hullpoint's own targets only (PRIVATE: nothing reaches a consumer).
function(hullpoint_warnings target)
  if(HULLPOINT_HAS_CUDA)
    # nvcc_wrapper forwards host warnings; -Wpedantic trips on nvcc's own
    # generated code, so CUDA builds keep -Wall -Wextra only.
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  endif()
  if(HULLPOINT_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  hullpoint_cuda_targets(${target})  # cmake/HullpointCuda.cmake
endfunction()
