# hw_emul/: the emulated robot — procedural garments, scenes, and an Embree-rendered RGB-D camera — behind
# the engine's hardware interfaces.
find_package(embree 3 REQUIRED)
find_package(orocos_kdl REQUIRED)  # Debian's liborocos-kdl-dev: no imported target, a plain library name
add_library(weft_hw_emul
  src/cap_drop.cpp
  src/cloth_scenarios.cpp
  src/coat_check_truth.cpp
  src/cloth_simulation.cpp
  src/cloth_world.cpp
  src/dihedral_angle.cpp
  src/fault_injector.cpp
  src/fold_truth.cpp
  src/ir_range_sensor.cpp
  src/jaw_gripper.cpp
  src/kinematic_arm.cpp
  src/ray_caster.cpp
  src/garment.cpp
  src/garment_outline.cpp
  src/scene.cpp
  src/depth_renderer.cpp
  src/named_scenes.cpp
  src/scene_files.cpp
  src/workcell.cpp
  src/workcell_camera.cpp
  src/workcell_layout.cpp)
add_library(weft::hw_emul ALIAS weft_hw_emul)
target_include_directories(weft_hw_emul
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(weft_hw_emul
  PUBLIC weft_engine
  PRIVATE weft_io embree nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX ${OpenCV_LIBS} ${orocos_kdl_LIBRARIES})
weft_set_warnings(weft_hw_emul)
