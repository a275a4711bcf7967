# The one `sketchform` executable (DESIGN.md): main.cpp dispatches; cli/ holds the headless subcommands,
# which link only the engine and never GLFW, Vulkan or ImGui. The editor's sources will sit beside cli/
# and be the only ones that include a windowing library.

# The command-line parser and the progress bar on their own, so tests/cli links and unit-tests them
# without the executable.
add_library(sf_cli_args STATIC cli/args.cpp cli/progress.cpp)
target_include_directories(sf_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_cli_args PUBLIC sf_core)
sketchform_warnings(sf_cli_args)

add_executable(sketchform main.cpp cli/commands.cpp cli/bench.cpp cli/render.cpp)
target_link_libraries(sketchform PRIVATE sf_cli_args sf_io sf_eval sf_render ${CMAKE_DL_LIBS})
# The source dir is baked in so `sketchform` with no FILE finds assets/default.sketchform from any
# working directory (see cli/commands.hpp, defaultScenePath).
target_compile_definitions(sketchform PRIVATE SKETCHFORM_VERSION="${PROJECT_VERSION}"
                                              SKETCHFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sketchform_warnings(sketchform)

# Builds the projects in assets/ from code (see assets/README.md). Part of the normal build so an API
# change breaks it at once, and tests/cli checks that the committed files are what it makes.
add_subdirectory(${PROJECT_SOURCE_DIR}/assets ${CMAKE_CURRENT_BINARY_DIR}/assets)

# The editor's logic without a window (issue 5): undo, strokes and layers, keymap, autosave, the G/S/R
# tool. No ImGui, GLFW or Vulkan, so tests/editor runs it headless; the window links it.
add_library(sf_editor_core STATIC app/history.cpp app/stroke.cpp app/layers.cpp app/keymap.cpp
                                  app/paths.cpp app/autosave.cpp app/transform_tool.cpp app/edit.cpp
                                  app/settings.cpp app/file_browser.cpp app/canvas_view.cpp
                                  app/timeline_view.cpp)
target_include_directories(sf_editor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_editor_core PUBLIC sf_io sf_anim sf_scene sf_geometry sf_core)
sketchform_warnings(sf_editor_core)
