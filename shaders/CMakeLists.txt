# shaders/: GLSL compiled by glslangValidator (Debian's glslang-tools) at build time into SPIR-V headers
# in the build tree (cmake/Shaders.cmake), embedded into sf_shaders (see embedded.hpp).
# sf_compile_shader: cmake/Shaders.cmake.
set(spv_headers)
foreach(source mesh.vert mesh.frag line.vert line.frag expand_rings.comp)
  sf_compile_shader(${source} ${source})
endforeach()
# mesh.vert and mesh.frag again with a per-vertex colour stream (a component's colour gradient,
# Mesh::colours) and its varying.
sf_compile_shader(mesh.vert mesh_coloured.vert VERTEX_COLOUR)
sf_compile_shader(mesh.frag mesh_coloured.frag VERTEX_COLOUR)

add_library(sf_shaders STATIC embedded.cpp ${spv_headers})
target_include_directories(sf_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/spv)
sketchform_warnings(sf_shaders)
