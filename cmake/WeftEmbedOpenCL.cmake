# weft_embed_opencl(target file.cl ...): embeds OpenCL C sources in the binary at build time, so the
# installed CLI needs no kernel files beside it. opencl_sources.hpp declares the lookup.
set(WEFT_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_opencl_sources.cmake)

function(weft_embed_opencl target)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/opencl/embedded_opencl_sources.cpp)
  set(inputs)
  foreach(cl_file IN LISTS ARGN)
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/${cl_file})
  endforeach()
  string(REPLACE ";" "|" inputs_arg "${inputs}")
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUTS=${inputs_arg} -DOUTPUT=${output} -P ${WEFT_EMBED_SCRIPT}
    DEPENDS ${inputs} ${WEFT_EMBED_SCRIPT}
    COMMENT "Embedding OpenCL kernels"
    VERBATIM)
  target_sources(${target} PRIVATE ${output})
endfunction()
