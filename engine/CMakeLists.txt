# Engine modules: each is its own static library, so an include that crosses the module table in
# DESIGN.md fails to link instead of passing review.
#
#   sf_core      Result<T>                                   (header only)
#   sf_geometry  polylines, functions, ray queries, Mesh     uses glm
#   sf_generate  lathe, sweep, cross sections, topology      uses geometry
#   sf_scene     Document, components, transforms           uses generate
#   sf_anim      keyframes, easing, timeline, evaluation     uses scene
#   sf_surface   Catmull-Clark subdivision, fuse            uses geometry, generate; OpenSubdiv, OpenVDB (private)
#   sf_eval      per-frame evaluation, dirty tracking, mesh cache  uses anim, scene, surface
#   sf_io        project files (cereal), OBJ and glTF export uses scene, anim, eval
#   sf_render    Vulkan device, targets, buffers, camera, PNG     uses scene; Vulkan, libpng (private)
#   sf_pick      ray picking: an Embree BVH per component   uses eval, scene, geometry; Embree (private)

add_library(sf_core INTERFACE)
target_include_directories(sf_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

function(sketchform_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(sf_${name} STATIC ${M_SOURCES})
  target_link_libraries(sf_${name} PUBLIC sf_core ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  sketchform_warnings(sf_${name})
endfunction()

sketchform_module(geometry
  SOURCES src/geometry/polyline.cpp src/geometry/function.cpp src/geometry/segment_bvh.cpp
          src/geometry/mesh.cpp src/geometry/mesh_bvh.cpp
  DEPS glm::glm)

sketchform_module(generate
  SOURCES src/generate/common.cpp src/generate/rings.cpp src/generate/detail_errors.cpp src/generate/topology.cpp src/generate/lathe.cpp
          src/generate/sweep.cpp src/generate/along.cpp
  DEPS sf_geometry)

sketchform_module(scene
  SOURCES src/scene/document.cpp src/scene/reference.cpp
  DEPS sf_generate)

sketchform_module(anim
  SOURCES src/anim/easing.cpp src/anim/keyframes.cpp src/anim/interpolate.cpp src/anim/timeline.cpp
          src/anim/evaluate.cpp
  DEPS sf_scene)

# Catmull-Clark subdivision (Debian's libosd-dev 3.5): the only module that includes OpenSubdiv. Its Far
# layer is in osdCPU; OpenSubdiv stays private, surface's header speaks Mesh. Found by hand: Debian's
# OpenSubdivConfig.cmake names static libraries the package does not ship, so find_package fails.
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
add_library(sf_opensubdiv INTERFACE)
target_include_directories(sf_opensubdiv SYSTEM INTERFACE ${OPENSUBDIV_INCLUDE_DIR})
target_link_libraries(sf_opensubdiv INTERFACE ${OPENSUBDIV_CPU_LIBRARY})
# Fuse (issue 15): Debian's libopenvdb-dev 10, also only in this module and only in its sources (its
# headers are heavy; none of surface's public headers includes them). Found by hand too: Debian's
# FindOpenVDB.cmake asks for Boost's iostreams CMake package, which its dependencies do not install.
# Its headers need Boost's (header-only parts: libboost-dev), Imath (half) and oneTBB; libopenvdb.so
# links Blosc, zlib and Boost iostreams itself.
find_path(OPENVDB_INCLUDE_DIR openvdb/openvdb.h REQUIRED)
find_library(OPENVDB_LIBRARY openvdb REQUIRED)
find_path(OPENVDB_BOOST_INCLUDE_DIR boost/numeric/conversion/conversion_traits.hpp REQUIRED)
find_package(Imath CONFIG REQUIRED)
find_package(TBB REQUIRED)
add_library(sf_openvdb INTERFACE)
target_include_directories(sf_openvdb SYSTEM INTERFACE ${OPENVDB_INCLUDE_DIR} ${OPENVDB_BOOST_INCLUDE_DIR})
target_link_libraries(sf_openvdb INTERFACE ${OPENVDB_LIBRARY} Imath::Imath TBB::tbb)
sketchform_module(surface
  SOURCES src/surface/subdivide.cpp src/surface/fuse.cpp
  DEPS sf_geometry sf_generate
  PRIVATE_DEPS sf_opensubdiv sf_openvdb)

find_package(cereal REQUIRED)
# oneTBB (Debian's libtbb-dev) is the worker pool: persistent threads and work stealing (found above).
sketchform_module(eval
  SOURCES src/eval/evaluator.cpp src/eval/synthetic_scene.cpp
  DEPS sf_anim sf_scene sf_surface
  PRIVATE_DEPS TBB::tbb)

# glTF export samples the Evaluator (what the renderer draws), so io sits above eval. rapidjson (a
# header library, also cereal's) writes the glTF JSON.
sketchform_module(io
  SOURCES src/io/atomic_file.cpp src/io/project.cpp src/io/obj.cpp src/io/gltf.cpp
          src/io/fused.cpp
  DEPS sf_scene sf_anim sf_eval sf_surface
  PRIVATE_DEPS cereal::cereal)

# CPU picking: one triangle BVH per component over the Evaluator's meshes (pick/picker.hpp says why it
# is its own module, above eval and beside render).
find_package(embree 3 REQUIRED)
sketchform_module(pick
  SOURCES src/pick/picker.cpp src/pick/embree_mesh.cpp
  DEPS sf_eval sf_scene sf_geometry
  PRIVATE_DEPS embree)

# The renderer (issue 4). Shaders compile at build time into sf_shaders (shaders/CMakeLists.txt); Vulkan
# and libpng stay private: render's public headers are Vulkan-free.
find_package(Vulkan REQUIRED)
find_package(PNG REQUIRED)
add_subdirectory(${PROJECT_SOURCE_DIR}/shaders ${CMAKE_CURRENT_BINARY_DIR}/shaders)
sketchform_module(render
  SOURCES src/render/sub_allocator.cpp src/render/deferred.cpp src/render/camera.cpp src/render/png.cpp
          src/render/context.cpp src/render/render_target.cpp src/render/scene_renderer.cpp
          src/render/frustum.cpp src/render/detail.cpp src/render/swapchain.cpp
          src/render/ui_pass.cpp src/render/host_frame.cpp src/render/ring_expander.cpp
  DEPS sf_scene
  PRIVATE_DEPS Vulkan::Vulkan PNG::PNG sf_shaders ${CMAKE_DL_LIBS})
