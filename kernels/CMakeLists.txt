# kernels/: core types (weft_core), file I/O (weft_io) and the dispatched hot paths (weft_kernels).
add_library(weft_core
  core/src/camera.cpp
  core/src/error.cpp
  core/src/mesh.cpp
  core/src/point_cloud.cpp)
add_library(weft::core ALIAS weft_core)
target_include_directories(weft_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(weft_core PUBLIC Eigen3::Eigen)
weft_set_warnings(weft_core)
add_subdirectory(io)

add_library(weft_kernels
  src/backend.cpp
  src/integral.cpp
  src/registry.cpp
  simd/simd_target.cpp
  simd/integral_simd.cpp
  opencl/opencl_runtime.cpp
  opencl/integral_opencl.cpp)
add_library(weft::kernels ALIAS weft_kernels)
target_include_directories(weft_kernels
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/simd ${CMAKE_CURRENT_SOURCE_DIR}/opencl ${WEFT_XSIMD_INCLUDE_DIRS})
target_link_libraries(weft_kernels
  PUBLIC weft_core
  PRIVATE weft_reference OpenCL::OpenCL OpenMP::OpenMP_CXX)
weft_add_simd_kernels(weft_kernels integral)
weft_embed_opencl(weft_kernels opencl/integral.cl)
weft_set_warnings(weft_kernels)
