# reference/: the scalar, single-threaded specification of every hot path. Depends on core types only.
add_library(weft_reference
  src/integral.cpp
  src/normals.cpp
  src/finddd.cpp
  src/descriptor_pca.cpp
  src/zhang_suen.cpp
  src/normal_edges.cpp
  src/icp.cpp
  src/arf.cpp)
# ICP correspondences are defined by separate IEEE multiplies and adds (kernels/.../icp.hpp).
set_property(SOURCE src/icp.cpp APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
add_library(weft::reference ALIAS weft_reference)
target_include_directories(weft_reference PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(weft_reference PUBLIC weft_core)
weft_set_warnings(weft_reference)
# The ridge filter is defined by separate IEEE multiplies and adds (kernels/include/weft/kernels/ridge.hpp).
target_sources(weft_reference PRIVATE src/ridge.cpp)
set_property(SOURCE src/ridge.cpp APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
# Normal-based edges are defined by separate IEEE products and sums (normal_edges.hpp): no FMA contraction.
set_property(SOURCE src/normal_edges.cpp APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
