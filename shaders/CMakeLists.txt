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
foreach(source mesh.vert mesh.frag line.vert line.frag expand_rings.comp)
  string(REPLACE "." "_" symbol "sf_spv_${source}")
  set(out ${spv_dir}/${source}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${SKETCHFORM_GLSLANG} -V --target-env vulkan1.3 --quiet --vn ${symbol} -o ${out}
            ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${CMAKE_CURRENT_SOURCE_DIR}/common.glsl
    COMMENT "glslangValidator ${source}"
    VERBATIM)
  list(APPEND spv_headers ${out})
endforeach()
# mesh.vert and mesh.frag again with a per-vertex colour stream (a component's colour gradient,
# Mesh::colours) and its varying.
foreach(source mesh.vert mesh.frag)
  string(REPLACE "mesh." "mesh_coloured." coloured ${source})
  string(REPLACE "." "_" symbol "sf_spv_${coloured}")
  set(out ${spv_dir}/${coloured}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${SKETCHFORM_GLSLANG} -V --target-env vulkan1.3 --quiet -DVERTEX_COLOUR --vn ${symbol} -o ${out}
            ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${CMAKE_CURRENT_SOURCE_DIR}/common.glsl
    COMMENT "glslangValidator ${source} -DVERTEX_COLOUR"
    VERBATIM)
  list(APPEND spv_headers ${out})
endforeach()

add_library(sf_shaders STATIC embedded.cpp ${spv_headers})
target_include_directories(sf_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${spv_dir})
sketchform_warnings(sf_shaders)
