# kernels/: the dispatched hot paths (weft_kernels): API, dispatch and registry, simd/ and opencl/.
# Each hot path of hot_paths.def brings its dispatch, its simd and its OpenCL host code (and kernels below).
weft_hot_path_sources(WEFT_KERNEL_SOURCES src/<name>.cpp simd/<name>_simd.cpp simd/<name>_simd_kernels.hpp
  opencl/<name>_opencl.cpp)
add_library(weft_kernels
  ${WEFT_KERNEL_SOURCES}
  src/backend.cpp
  src/normals_frame.cpp
  src/descriptor_pca_fit.cpp
  src/descriptor_pca_file.cpp
  src/descriptor_pca_project.cpp
  src/ridge_points.cpp
  src/registry.cpp
  simd/simd_target.cpp
  opencl/opencl_runtime.cpp
  opencl/opencl_image_transfer.cpp)
add_library(weft::kernels ALIAS weft_kernels)
target_include_directories(weft_kernels
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/simd ${CMAKE_CURRENT_SOURCE_DIR}/opencl ${CMAKE_CURRENT_BINARY_DIR}/simd
          ${WEFT_XSIMD_INCLUDE_DIRS})
weft_write_simd_features(${CMAKE_CURRENT_BINARY_DIR}/simd/simd_target_features.hpp)
target_link_libraries(weft_kernels
  PUBLIC weft_core
  PRIVATE weft_reference OpenCL::OpenCL OpenMP::OpenMP_CXX)
# A strict_fp hot path is defined by separate IEEE multiplies and adds (its header says so): its simd copies
# must not contract them into FMAs, or they stop agreeing with the reference to the bit.
foreach(hot_path IN LISTS WEFT_HOT_PATHS)
  if(WEFT_HOT_PATH_STRICT_FP_${hot_path})
    weft_add_simd_kernels(weft_kernels ${hot_path} COMPILE_OPTIONS -ffp-contract=off -fno-math-errno)
  else()
    weft_add_simd_kernels(weft_kernels ${hot_path})
  endif()
endforeach()
weft_hot_path_sources(WEFT_OPENCL_PROGRAMS opencl/<name>.cl)
weft_embed_opencl(weft_kernels ${WEFT_OPENCL_PROGRAMS})
weft_set_warnings(weft_kernels)
