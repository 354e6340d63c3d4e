# kernels/: the dispatched hot paths (weft_kernels): API, dispatch and registry, simd/ and opencl/.

add_library(weft_kernels
  src/backend.cpp
  src/integral.cpp
  src/normals.cpp
  src/normals_frame.cpp
  src/finddd.cpp
  src/descriptor_pca_fit.cpp
  src/descriptor_pca_file.cpp
  src/descriptor_pca_project.cpp
  src/zhang_suen.cpp
  src/ridge.cpp
  src/ridge_points.cpp
  src/normal_edges.cpp
  src/icp.cpp
  src/arf.cpp
  src/registry.cpp
  simd/simd_target.cpp
  simd/integral_simd.cpp
  simd/normals_simd.cpp
  simd/finddd_simd.cpp
  simd/zhang_suen_simd.cpp
  simd/ridge_simd.cpp
  simd/normal_edges_simd.cpp
  simd/icp_simd.cpp
  simd/arf_simd.cpp
  opencl/opencl_runtime.cpp
  opencl/opencl_image_transfer.cpp
  opencl/integral_opencl.cpp
  opencl/normals_opencl.cpp
  opencl/finddd_opencl.cpp
  opencl/zhang_suen_opencl.cpp
  opencl/ridge_opencl.cpp
  opencl/normal_edges_opencl.cpp
  opencl/icp_opencl.cpp
  opencl/arf_opencl.cpp)
add_library(weft::kernels ALIAS weft_kernels)
target_include_directories(weft_kernels
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/simd ${CMAKE_CURRENT_SOURCE_DIR}/opencl ${CMAKE_CURRENT_BINARY_DIR}/simd
          ${WEFT_XSIMD_INCLUDE_DIRS})
weft_write_simd_features(${CMAKE_CURRENT_BINARY_DIR}/simd/simd_target_features.hpp)
target_link_libraries(weft_kernels
  PUBLIC weft_core
  PRIVATE weft_reference OpenCL::OpenCL OpenMP::OpenMP_CXX)
weft_add_simd_kernels(weft_kernels integral)
weft_add_simd_kernels(weft_kernels normals)
# FINDDD's votes are defined by separate IEEE multiplies and adds (orientation_bins.hpp): no FMA contraction.
weft_add_simd_kernels(weft_kernels finddd COMPILE_OPTIONS -ffp-contract=off -fno-math-errno)
weft_add_simd_kernels(weft_kernels zhang_suen)
# The ridge filter, like FINDDD, is defined by separate IEEE multiplies and adds (ridge.hpp).
weft_add_simd_kernels(weft_kernels ridge COMPILE_OPTIONS -ffp-contract=off -fno-math-errno)
# Normal-based edges are defined by separate IEEE products and sums (normal_edges.hpp): no FMA contraction.
weft_add_simd_kernels(weft_kernels normal_edges COMPILE_OPTIONS -ffp-contract=off)
# ICP correspondences are defined by separate IEEE multiplies and adds (icp.hpp): no FMA contraction.
weft_add_simd_kernels(weft_kernels icp COMPILE_OPTIONS -ffp-contract=off)
weft_embed_opencl(weft_kernels opencl/integral.cl opencl/normals.cl opencl/finddd.cl opencl/zhang_suen.cl
  opencl/ridge.cl opencl/normal_edges.cl opencl/icp.cl opencl/arf.cl)
# ARF leaves are decided by float compares after separate divides, floors and adds: no FMA contraction.
weft_add_simd_kernels(weft_kernels arf COMPILE_OPTIONS -ffp-contract=off)
weft_set_warnings(weft_kernels)
