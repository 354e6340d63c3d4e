# install: headers, libraries, the CLI, and an exported weftConfig.cmake so that another CMake project can
# `find_package(weft)` and link weft::engine (tests/install builds such a consumer).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(WEFT_EXPORTED_TARGETS weft_core weft_io weft_reference weft_kernels weft_engine)
foreach(target IN LISTS WEFT_EXPORTED_TARGETS)
  string(REPLACE "weft_" "" export_name ${target})  # weft_engine is imported as weft::engine
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
endforeach()
install(TARGETS ${WEFT_EXPORTED_TARGETS} EXPORT weftTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(include_dir core/include io/include kernels/include reference/include engine/include)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${include_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
if(WEFT_BUILD_HARNESS)
  install(TARGETS weft weft_benchmarks RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

set(WEFT_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/weft)
install(EXPORT weftTargets NAMESPACE weft:: DESTINATION ${WEFT_CONFIG_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/weftConfig.cmake.in
  ${PROJECT_BINARY_DIR}/weftConfig.cmake INSTALL_DESTINATION ${WEFT_CONFIG_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/weftConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/weftConfig.cmake ${PROJECT_BINARY_DIR}/weftConfigVersion.cmake
  DESTINATION ${WEFT_CONFIG_DIR})
