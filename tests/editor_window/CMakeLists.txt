# The editor end to end: the real executable on its own Xvfb server, on lavapipe with validation on,
# driven by xdotool (issue 5, "Tests"). xcb reads the screen back.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XCB REQUIRED IMPORTED_TARGET xcb)
sketchform_test(editor_window_tests
  SOURCES editor_window_test.cpp
  LIBS sf_io sf_render PkgConfig::XCB)
add_dependencies(editor_window_tests sketchform)
target_compile_definitions(editor_window_tests PRIVATE SKETCHFORM_EXE="$<TARGET_FILE:sketchform>")
