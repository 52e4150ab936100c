# CUDA: the library compiled by nvcc with SBRDF_FUNC = __host__ __device__ inline (agreement.cu):
#   cuda_ptx    every model's evaluation, normalization and sampling in a kernel, to PTX;
#   cuda_build  the whole agreement program (host and device code, host compiler = this build's).
# Neither needs a GPU; running the program on one compares the kernel with the C++ (not in CI).
# nvcc comes from PyPI wheels that scripts/test.sh installs into a cache folder (scripts/cuda.sh)
# and names with -DSCHLICKBRDF_NVCC: nothing is downloaded by a configure step. Without it the
# tests are registered and skipped with a message that says how to get nvcc.
set(SCHLICKBRDF_NVCC "" CACHE FILEPATH "nvcc for the CUDA compile tests (scripts/test.sh installs one from PyPI)")

set(_sbrdf_cuda_src "${CMAKE_CURRENT_SOURCE_DIR}/agreement.cu")
if(SCHLICKBRDF_NVCC AND EXISTS "${SCHLICKBRDF_NVCC}")
  # GLM's include folders, except the compiler's own system folders (an explicit -I/usr/include
  # would break the C++ library's #include_next).
  get_target_property(_glm_dirs glm::glm INTERFACE_INCLUDE_DIRECTORIES)
  set(_includes "-I${PROJECT_SOURCE_DIR}/include")
  foreach(_d IN LISTS _glm_dirs)
    if(_d AND NOT _d IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
      list(APPEND _includes "-I${_d}")
    endif()
  endforeach()
  # GLM 0.9.9.8's defaulted constructors carry __host__ __device__, which nvcc ignores with warning
  # 20012: GLM's, suppressed; every other warning is an error.
  set(_flags -std=c++17 -ccbin "${CMAKE_CXX_COMPILER}" --fmad=false -diag-suppress 20012 --Werror all-warnings)
  add_test(NAME cuda_ptx
           COMMAND "${SCHLICKBRDF_NVCC}" ${_flags} ${_includes} -ptx "${_sbrdf_cuda_src}"
                   -o "${CMAKE_CURRENT_BINARY_DIR}/agreement.ptx")
  add_test(NAME cuda_build
           COMMAND "${SCHLICKBRDF_NVCC}" ${_flags} ${_includes} "${_sbrdf_cuda_src}"
                   -o "${CMAKE_CURRENT_BINARY_DIR}/agreement")
  set_tests_properties(cuda_ptx cuda_build PROPERTIES LABELS cuda TIMEOUT 300)
else()
  foreach(_t cuda_ptx cuda_build)
    add_test(NAME ${_t}
             COMMAND sh -c "echo 'skipped: no nvcc (SCHLICKBRDF_NVCC is empty). scripts/test.sh installs nvcc from PyPI \
(nvidia-cuda-nvcc) and passes it; here that install failed or was not run.'; exit 77")
    set_tests_properties(${_t} PROPERTIES LABELS cuda SKIP_RETURN_CODE 77)
  endforeach()
endif()
