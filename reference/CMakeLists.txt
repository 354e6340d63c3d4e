# reference/: the scalar, single-threaded specification of every hot path. Depends on core types only.
weft_hot_path_sources(WEFT_REFERENCE_SOURCES src/<name>.cpp)
add_library(weft_reference ${WEFT_REFERENCE_SOURCES} src/descriptor_pca.cpp)
# A strict_fp hot path is defined by separate IEEE multiplies and adds (its kernels/... header): no FMA
# contraction in the specification either.
foreach(hot_path IN LISTS WEFT_HOT_PATHS)
  if(WEFT_HOT_PATH_STRICT_FP_${hot_path})
    set_property(SOURCE src/${hot_path}.cpp APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
  endif()
endforeach()
add_library(weft::reference ALIAS weft_reference)
target_include_directories(weft_reference PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(weft_reference PUBLIC weft_core)
weft_set_warnings(weft_reference)
# Functions start on a cache line so a reference row's time does not depend on where the linker puts it
# (the branchy Zhang-Suen reference ran 30 % slower when hot_paths.def changed the link order).
target_compile_options(weft_reference PRIVATE -falign-functions=64)
