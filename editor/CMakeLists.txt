# The one `sketchform` executable (DESIGN.md): main.cpp dispatches; cli/ holds the headless subcommands,
# which link only the engine and never GLFW, Vulkan or ImGui. The editor's sources will sit beside cli/
# and be the only ones that include a windowing library.

# The command-line parser and the progress bar on their own, so tests/cli links and unit-tests them
# without the executable.
add_library(sf_cli_args STATIC cli/args.cpp cli/progress.cpp cli/plot.cpp cli/sequence.cpp)
target_include_directories(sf_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_cli_args PUBLIC sf_core)
sketchform_warnings(sf_cli_args)

# Between the Evaluator and the renderer, for the headless commands and the editor's viewport alike: draw
# items, bounds, the preview level of detail, and what the viewport sheds under frame-time pressure.
add_library(sf_scene_view STATIC view/scene_view.cpp view/shedding.cpp)
target_include_directories(sf_scene_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_scene_view PUBLIC sf_eval sf_render)
sketchform_warnings(sf_scene_view)

add_executable(sketchform main.cpp cli/commands.cpp cli/bench.cpp cli/render.cpp cli/fuse_export.cpp)
target_link_libraries(sketchform PRIVATE sf_cli_args sf_editor_window sf_scene_view sf_io sf_eval sf_render)
# The source dir is baked in so `sketchform` with no FILE finds assets/default.sketchform from any
# working directory (see cli/commands.hpp, defaultScenePath).
target_compile_definitions(sketchform PRIVATE SKETCHFORM_VERSION="${PROJECT_VERSION}"
                                              SKETCHFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sketchform_warnings(sketchform)

# stb (Debian's libstb-dev, which builds its implementations): stb_image reads the editor's reference
# images (issue 17), stb_image_write makes the example's picture.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)  # GLOBAL: tests/editor writes pictures too

# Builds the projects in assets/ from code (see assets/README.md). Part of the normal build so an API
# change breaks it at once, and tests/cli checks that the committed files are what it makes.
add_subdirectory(${PROJECT_SOURCE_DIR}/assets ${CMAKE_CURRENT_BINARY_DIR}/assets)

# The editor's logic without a window (issue 5): undo, strokes and layers, keymap, autosave, the G/S/R
# tool. No ImGui, GLFW or Vulkan, so tests/editor runs it headless; the window links it.
add_library(sf_editor_core STATIC app/history.cpp app/stroke.cpp app/layers.cpp app/keymap.cpp
                                  app/paths.cpp app/autosave.cpp app/transform_tool.cpp app/edit.cpp
                                  app/settings.cpp app/file_browser.cpp app/canvas_view.cpp
                                  app/timeline_view.cpp app/keymap_editing.cpp app/gradient.cpp
                                  app/clipboard.cpp app/appearance.cpp app/selection.cpp
                                  app/fuse_selection.cpp app/reference.cpp)
target_include_directories(sf_editor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# oneTBB (as the Evaluator's pool): the reference picture layer is composed a band of rows per worker.
find_package(TBB REQUIRED)
target_link_libraries(sf_editor_core PRIVATE PkgConfig::STB TBB::tbb)
target_link_libraries(sf_editor_core PUBLIC sf_io sf_anim sf_scene sf_geometry sf_core)
sketchform_warnings(sf_editor_core)

# The editor's window (issue 5): GLFW, Vulkan and Dear ImGui 1.86 (Debian's libimgui-dev, whose static
# library holds the GLFW and Vulkan backends). The only code that includes a windowing library; the
# subcommands link it but never call it, so they run without a display.
find_package(Vulkan REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(XCB_SHM REQUIRED IMPORTED_TARGET xcb xcb-shm)
add_library(sf_editor_window STATIC window/app.cpp window/platform.cpp window/shm_present.cpp window/viewport.cpp window/input.cpp window/canvas.cpp
                                    window/components_panel.cpp window/properties_panel.cpp
                                    window/timeline_panel.cpp window/keymap_panel.cpp window/file_dialog.cpp
                                    window/frame_loop.cpp window/layout.cpp window/actions.cpp
                                    window/file_actions.cpp window/dialogs.cpp
                                    window/fuse_action.cpp window/reference_images.cpp)
target_include_directories(sf_editor_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_editor_window PUBLIC sf_editor_core sf_scene_view sf_eval sf_pick sf_render
                                       PRIVATE PkgConfig::IMGUI PkgConfig::GLFW PkgConfig::XCB_SHM Vulkan::Vulkan)
# The glTF export names the version in asset.generator.
target_compile_definitions(sf_editor_window PRIVATE SKETCHFORM_VERSION="${PROJECT_VERSION}")
sketchform_warnings(sf_editor_window)
