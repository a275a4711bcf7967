# engine/render: the Vulkan-free parts (sub-allocator, deferred destruction, camera, PNG, frustum, level
# of detail) and the renderer on Mesa lavapipe with validation layers on (render_fixture.hpp fails a
# test on any validation message). ring_expander_test.cpp, the GPU vertex pass against the CPU's, runs
# with synchronisation validation on as well, as does gpu_vertex_pass_test.cpp, the renderer drawing
# from it.
# srgb_encode_test.cpp runs shaders/common.glsl's encodeSrgb on the device through a probe compute shader
# of its own (shaders/srgb_probe.comp here, compiled like the renderer's), so it links Vulkan itself.
find_package(Vulkan REQUIRED)
set(spv_headers)
sf_compile_shader(shaders/srgb_probe.comp srgb_probe.comp)
sketchform_test(render_tests
  SOURCES sub_allocator_test.cpp deferred_test.cpp camera_test.cpp png_test.cpp context_test.cpp
          render_target_test.cpp scene_renderer_test.cpp frustum_test.cpp detail_test.cpp picking_test.cpp
          ring_expander_test.cpp gpu_vertex_pass_test.cpp srgb_encode_test.cpp ${spv_headers}
  LIBS sf_render sf_io sf_eval sf_pick Vulkan::Vulkan)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/spv)

# The swapchain on a real X window (Xvfb, started by the test; xcb for the window). Its own executable
# because it is the one render test that links xcb (render/vulkan_interop.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(XCB REQUIRED IMPORTED_TARGET xcb)
sketchform_test(render_swapchain_tests
  SOURCES swapchain_test.cpp
  LIBS sf_render sf_scene Vulkan::Vulkan PkgConfig::XCB)
