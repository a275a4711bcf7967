# engine/render: the Vulkan-free parts (sub-allocator, deferred destruction, camera, PNG) and the renderer
# on Mesa lavapipe with validation layers on (render_fixture.hpp fails a test on any validation message).
sketchform_test(render_tests
  SOURCES sub_allocator_test.cpp deferred_test.cpp camera_test.cpp png_test.cpp context_test.cpp
          render_target_test.cpp scene_renderer_test.cpp lavapipe_resident.cpp
  LIBS sf_render sf_io sf_eval)
