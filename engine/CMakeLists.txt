# engine/: perception stages and planners built on the kernels; the robot loop and its hardware interfaces.
add_library(weft_engine
  src/contour_graph.cpp
  src/depth_frame.cpp
  src/arf_inference.cpp
  src/arf_model.cpp
  src/arf_training.cpp
  src/mean_curvature.cpp)
add_library(weft::engine ALIAS weft_engine)
target_include_directories(weft_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(weft_engine PUBLIC weft_kernels PRIVATE weft_reference OpenMP::OpenMP_CXX)
weft_set_warnings(weft_engine)
