# Every third-party package weft builds against; scripts/setup.sh installs them all from Debian.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
# OpenCV contrib's ximgproc (libopencv-contrib-dev) holds cv::ximgproc::thinning, the Zhang-Suen peer. Only
# the thinning peer test and benchmarks link it, as ${WEFT_OPENCV_XIMGPROC}; OpenCV_LIBS stays as above.
set(WEFT_OPENCV_CORE_LIBS ${OpenCV_LIBS})
find_package(OpenCV 4 REQUIRED COMPONENTS ximgproc)
set(WEFT_OPENCV_XIMGPROC ${OpenCV_LIBS})
# cv::ml::RTrees (libopencv-ml-dev), the peer of the ARF benchmarks and peer test, as ${WEFT_OPENCV_ML}.
find_package(OpenCV 4 REQUIRED COMPONENTS ml)
set(WEFT_OPENCV_ML ${OpenCV_LIBS})
set(OpenCV_LIBS ${WEFT_OPENCV_CORE_LIBS})
find_package(OpenCL REQUIRED)
find_package(xsimd REQUIRED)
# Debian 12's xsimd target asks to link a library "xtl" that does not exist (xtl is header-only); weft
# takes only xsimd's include directory.
get_target_property(WEFT_XSIMD_INCLUDE_DIRS xsimd INTERFACE_INCLUDE_DIRECTORIES)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)

# Debian 12's VTK config, pulled in by PCL, names MPI::MPI_C without finding MPI; weft needs neither, so an
# empty stand-in lets PCL's config generate. Only the PCL components weft uses are requested.
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(PCL 1.13 REQUIRED COMPONENTS common io features sample_consensus segmentation registration)

if(WEFT_BUILD_HARNESS)
  find_package(CLI11 REQUIRED)
  find_package(benchmark REQUIRED)
endif()
if(WEFT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
