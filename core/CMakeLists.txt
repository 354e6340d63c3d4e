# core/: weft_core, the core types every layer shares (images, cameras, clouds, meshes, weft::Error, traces).
add_library(weft_core
  src/arf_forest.cpp
  src/camera.cpp
  src/error.cpp
  src/gaussian_kernel.cpp
  src/orientation_bins.cpp
  src/mesh.cpp
  src/distance_field.cpp
  src/closest_point_triangle.cpp
  src/point_cloud.cpp
  src/trace.cpp
  src/stage_timer.cpp)
add_library(weft::core ALIAS weft_core)
target_include_directories(weft_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(weft_core PUBLIC Eigen3::Eigen)
weft_set_warnings(weft_core)
# FINDDD's votes are defined by separate IEEE multiplies and adds (orientation_bins.hpp): no FMA contraction.
set_property(SOURCE src/orientation_bins.cpp APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
