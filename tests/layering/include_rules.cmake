# The include rules of weft's layers, run as a ctest (`include_rules`): cmake -DWEFT_SOURCE_DIR=... -P this.
#   1. A layer includes only itself and the layers below it: core, io < reference < kernels < engine < hw_emul
#      < harness (io sits beside core and may use it).
#   2. An engine group (engine/{include/weft/engine,src}/<group>/) includes only itself, perception/ and
#      robot/; tasks/ composes the groups and may include any of them.
#   3. engine/include/weft/engine holds groups only, no loose headers.
cmake_minimum_required(VERSION 3.25)
if(NOT WEFT_SOURCE_DIR)
  message(FATAL_ERROR "include_rules.cmake: pass -DWEFT_SOURCE_DIR=<weft's source tree>")
endif()

set(rank_core 0)
set(rank_io 1)
set(rank_reference 2)
set(rank_kernels 3)
set(rank_engine 4)
set(rank_hw_emul 5)
set(rank_harness 6)
set(shared_groups perception robot)
set(violations "")

foreach(layer core io reference kernels engine hw_emul)
  file(GLOB_RECURSE sources RELATIVE ${WEFT_SOURCE_DIR}
    ${WEFT_SOURCE_DIR}/${layer}/*.hpp ${WEFT_SOURCE_DIR}/${layer}/*.cpp ${WEFT_SOURCE_DIR}/${layer}/*.h)
  foreach(source IN LISTS sources)
    set(group "")
    if(source MATCHES "^engine/(include/weft/engine|src)/([a-z_]+)/")
      set(group ${CMAKE_MATCH_2})
    endif()
    file(STRINGS ${WEFT_SOURCE_DIR}/${source} includes REGEX "^#include \"weft/")
    foreach(line IN LISTS includes)
      string(REGEX MATCH "^#include \"weft/([a-z_]+)/([a-z_]+)" _ "${line}")
      set(included_layer ${CMAKE_MATCH_1})
      set(included_group ${CMAKE_MATCH_2})
      if(NOT DEFINED rank_${included_layer})
        list(APPEND violations "${source}: unknown layer in ${line}")
      elseif(rank_${included_layer} GREATER rank_${layer} OR (layer STREQUAL "core" AND included_layer STREQUAL "io"))
        list(APPEND violations "${source} (${layer}) includes a higher layer: ${line}")
      elseif(included_layer STREQUAL "engine" AND layer STREQUAL "engine")
        if(group STREQUAL "")
          list(APPEND violations "${source} is not in an engine group")
        elseif(NOT group STREQUAL "tasks" AND NOT included_group STREQUAL group
               AND NOT included_group IN_LIST shared_groups)
          list(APPEND violations "${source} (group ${group}) includes the sibling group ${included_group}: ${line}")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

file(GLOB loose_headers RELATIVE ${WEFT_SOURCE_DIR} ${WEFT_SOURCE_DIR}/engine/include/weft/engine/*.hpp)
foreach(header IN LISTS loose_headers)
  list(APPEND violations "${header} is a loose header: engine headers live in a group folder")
endforeach()

list(LENGTH violations count)
if(count GREATER 0)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "include rules: ${count} violation(s)\n  ${text}")
endif()
message(STATUS "include rules: every layer and engine group includes only what it may")
