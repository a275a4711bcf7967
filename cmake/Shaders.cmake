# sf_compile_shader(SOURCE NAME [DEFINES...]): the GLSL file SOURCE (relative to the calling directory)
# compiled by glslangValidator (Debian's glslang-tools) at build time into the SPIR-V header
# ${CMAKE_CURRENT_BINARY_DIR}/spv/NAME.h, which defines `const uint32_t sf_spv_<NAME, dots as
# underscores>[]`, with -D for each define and shaders/ on the include path (common.glsl, which every
# shader may include and is a dependency of each). Appends the header to `spv_headers` in the caller's
# scope. A shader that does not compile fails the build; no SPIR-V is ever committed.
find_program(SKETCHFORM_GLSLANG glslangValidator)
if(NOT SKETCHFORM_GLSLANG)
  message(FATAL_ERROR "glslangValidator not found: the renderer's shaders cannot be compiled. "
                      "Install glslang-tools (bash cmake/install-deps.sh).")
endif()

function(sf_compile_shader source name)
  string(REPLACE "." "_" symbol "sf_spv_${name}")
  set(spv_dir ${CMAKE_CURRENT_BINARY_DIR}/spv)
  file(MAKE_DIRECTORY ${spv_dir})
  set(out ${spv_dir}/${name}.h)
  set(defines)
  foreach(define ${ARGN})
    list(APPEND defines -D${define})
  endforeach()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${SKETCHFORM_GLSLANG} -V --target-env vulkan1.3 --quiet -I${PROJECT_SOURCE_DIR}/shaders ${defines}
            --vn ${symbol} -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${PROJECT_SOURCE_DIR}/shaders/common.glsl
    COMMENT "glslangValidator ${source} ${defines}"
    VERBATIM)
  set(spv_headers ${spv_headers} ${out} PARENT_SCOPE)
endfunction()
