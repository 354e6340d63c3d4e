# io/: weft_io, the file formats (PNG/TIFF images, PCD clouds, PLY/OBJ meshes) and the OpenCV/PCL
# conversions. PLY and OBJ are parsed here, strictly; images go through OpenCV and PCD data through PCL.
add_library(weft_io
  src/file_bytes.cpp
  src/png_structure.cpp
  src/image_io.cpp
  src/opencv_convert.cpp
  src/pcl_convert.cpp
  src/pcd_header.cpp
  src/pcd_io.cpp
  src/polygon.cpp
  src/ply_io.cpp
  src/obj_io.cpp
  src/mesh_io.cpp)
add_library(weft::io ALIAS weft_io)
target_include_directories(weft_io
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# PCL stays private to the shared libweft_io, so that find_package(weft) needs no PCL (whose Debian config
# drags in VTK and fails outside a project with C enabled). Only pcl_convert.hpp exposes PCL types; a
# project that includes it finds PCL itself. SYSTEM keeps PCL's headers' warnings out.
target_include_directories(weft_io SYSTEM PUBLIC "$<BUILD_INTERFACE:${PCL_INCLUDE_DIRS}>")
target_link_libraries(weft_io PUBLIC weft_core ${OpenCV_LIBS} PRIVATE ${PCL_LIBRARIES})
weft_set_warnings(weft_io)
