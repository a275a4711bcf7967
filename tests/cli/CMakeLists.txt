# The command line: the parser as a library (args_test), the real executable run as a child process
# (commands_test), and the example projects in assets/ (assets_test).
sketchform_test(cli_tests
  SOURCES args_test.cpp commands_test.cpp animation_commands_test.cpp render_commands_test.cpp
    chunk_commands_test.cpp plot_test.cpp sequence_test.cpp
    screen_detail_test.cpp assets_test.cpp
  LIBS sf_cli_args sf_io sf_render sf_scene_view sf_eval)
add_dependencies(cli_tests sketchform sketchform_make_assets)
target_compile_definitions(cli_tests PRIVATE
  SKETCHFORM_EXE="$<TARGET_FILE:sketchform>"
  SKETCHFORM_MAKE_ASSETS_EXE="$<TARGET_FILE:sketchform_make_assets>"
  SKETCHFORM_EXPECTED_VERSION="${PROJECT_VERSION}")

# export --fuse (issue 15): its own executable, so it links only the parser and io.
sketchform_test(fuse_cli_tests
  SOURCES fuse_commands_test.cpp
  LIBS sf_cli_args sf_io)
add_dependencies(fuse_cli_tests sketchform)
target_compile_definitions(fuse_cli_tests PRIVATE SKETCHFORM_EXE="$<TARGET_FILE:sketchform>")
