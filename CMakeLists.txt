# weft: perception hot paths for robots that handle clothes, in reference, simd and opencl backends.
cmake_minimum_required(VERSION 3.25)
project(weft VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Shared libraries keep each library's private dependencies (PCL, OpenCL, OpenMP) out of what an installed
# weft asks of its consumers.
option(BUILD_SHARED_LIBS "Build weft's libraries as shared objects" ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
option(WEFT_BUILD_TESTS "Build weft's GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(WEFT_BUILD_HARNESS "Build the weft CLI and benchmark suites" ${PROJECT_IS_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(WeftDependencies)
include(WeftWarnings)
include(WeftSimd)
include(WeftEmbedOpenCL)
include(WeftHotPaths)

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(reference)
add_subdirectory(kernels)
add_subdirectory(engine)
add_subdirectory(hw_emul)
if(WEFT_BUILD_HARNESS)
  add_subdirectory(harness)
endif()
if(WEFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(WeftInstall)
