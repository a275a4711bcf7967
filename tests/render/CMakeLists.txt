# engine/render: the Vulkan-free parts (sub-allocator, deferred destruction, camera, PNG, frustum, level
# of detail) and the renderer on Mesa lavapipe with validation layers on (render_fixture.hpp fails a
# test on any validation message). ring_expander_test.cpp, the GPU vertex pass against the CPU's, runs
# with synchronisation validation on as well, as does gpu_vertex_pass_test.cpp, the renderer drawing
# from it.
# srgb_encode_test.cpp runs shaders/common.glsl's encodeSrgb on the device through a probe compute shader
# of its own (shaders/srgb_probe.comp here, compiled like the renderer's), so it links Vulkan itself.
find_package(Vulkan REQUIRED)
set(probe_header ${CMAKE_CURRENT_BINARY_DIR}/spv/srgb_probe.comp.h)
add_custom_command(
  OUTPUT ${probe_header}
  COMMAND ${SKETCHFORM_GLSLANG} -V --target-env vulkan1.3 --quiet -I${PROJECT_SOURCE_DIR}/shaders
          --vn sf_spv_srgb_probe_comp -o ${probe_header} ${CMAKE_CURRENT_SOURCE_DIR}/shaders/srgb_probe.comp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/srgb_probe.comp ${PROJECT_SOURCE_DIR}/shaders/common.glsl
  COMMENT "glslangValidator tests/render/shaders/srgb_probe.comp"
  VERBATIM)
sketchform_test(render_tests
  SOURCES sub_allocator_test.cpp deferred_test.cpp camera_test.cpp png_test.cpp context_test.cpp
          render_target_test.cpp scene_renderer_test.cpp frustum_test.cpp detail_test.cpp picking_test.cpp
          ring_expander_test.cpp gpu_vertex_pass_test.cpp srgb_encode_test.cpp ${probe_header}
  LIBS sf_render sf_io sf_eval sf_pick Vulkan::Vulkan)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/spv)

# The swapchain on a real X window (Xvfb, started by the test; xcb for the window). Its own executable
# because it is the one render test that links xcb (render/vulkan_interop.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(XCB REQUIRED IMPORTED_TARGET xcb)
sketchform_test(render_swapchain_tests
  SOURCES swapchain_test.cpp
  LIBS sf_render sf_scene Vulkan::Vulkan PkgConfig::XCB)
