# shaders/: GLSL compiled by glslangValidator (Debian's glslang-tools) at build time into SPIR-V headers
# in the build tree, embedded into sf_shaders (see embedded.hpp). A shader that does not compile fails the
# build; no SPIR-V is ever committed.
find_program(SKETCHFORM_GLSLANG glslangValidator)
if(NOT SKETCHFORM_GLSLANG)
  message(FATAL_ERROR "glslangValidator not found: the renderer's shaders cannot be compiled. "
                      "Install glslang-tools (bash cmake/install-deps.sh).")
endif()

set(spv_dir ${CMAKE_CURRENT_BINARY_DIR}/spv)
file(MAKE_DIRECTORY ${spv_dir})
set(spv_headers)
# sf_compile_shader(SOURCE NAME [DEFINES...]): SOURCE compiled into spv/NAME.h as sf_spv_<NAME, dots as
# underscores>, with -D for each define.
function(sf_compile_shader source name)
  string(REPLACE "." "_" symbol "sf_spv_${name}")
  set(out ${spv_dir}/${name}.h)
  set(defines)
  foreach(define ${ARGN})
    list(APPEND defines -D${define})
  endforeach()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${SKETCHFORM_GLSLANG} -V --target-env vulkan1.3 --quiet ${defines} --vn ${symbol} -o ${out}
            ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${CMAKE_CURRENT_SOURCE_DIR}/common.glsl
    COMMENT "glslangValidator ${source} ${defines}"
    VERBATIM)
  set(spv_headers ${spv_headers} ${out} PARENT_SCOPE)
endfunction()
foreach(source mesh.vert mesh.frag line.vert line.frag expand_rings.comp)
  sf_compile_shader(${source} ${source})
endforeach()
# mesh.vert and mesh.frag again with a per-vertex colour stream (a component's colour gradient,
# Mesh::colours) and its varying.
sf_compile_shader(mesh.vert mesh_coloured.vert VERTEX_COLOUR)
sf_compile_shader(mesh.frag mesh_coloured.frag VERTEX_COLOUR)

add_library(sf_shaders STATIC embedded.cpp ${spv_headers})
target_include_directories(sf_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${spv_dir})
sketchform_warnings(sf_shaders)
