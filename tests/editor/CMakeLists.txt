sketchform_test(editor_tests
  SOURCES history_test.cpp stroke_test.cpp layers_test.cpp keymap_test.cpp paths_test.cpp autosave_test.cpp
          transform_tool_test.cpp edit_test.cpp settings_test.cpp file_browser_test.cpp
          canvas_view_test.cpp timeline_view_test.cpp
          keymap_editing_test.cpp gradient_test.cpp clipboard_test.cpp appearance_test.cpp selection_test.cpp
          reference_test.cpp
  LIBS sf_editor_core PkgConfig::STB)

# The viewport's shedding under frame-time pressure (issue 13), with the pressure it feeds.
sketchform_test(shedding_tests
  SOURCES shedding_test.cpp
  LIBS sf_scene_view)

# The components panel's Fuse (issue 15): which components it takes.
sketchform_test(fuse_selection_tests
  SOURCES fuse_selection_test.cpp
  LIBS sf_editor_core)
