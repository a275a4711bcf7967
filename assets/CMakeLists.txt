# sketchform_make_assets: writes the example projects of this folder from code (see README.md).
# Added from editor/CMakeLists.txt; built with everything else so it cannot rot, run only on demand.
add_executable(sketchform_make_assets
  make_assets.cpp
  gallery/shapes.cpp
  gallery/snail.cpp
  gallery/pumpkin.cpp
  gallery/gourd.cpp
  gallery/pot.cpp
  gallery/leg.cpp
  gallery/biped.cpp
  gallery/crab.cpp
  gallery/porpoise.cpp
  gallery/run_cycle.cpp
  gallery/drill_and_horn.cpp
  gallery/traced_vase.cpp)
# stb_image_write encodes the traced vase's reference picture (PkgConfig::STB: editor/CMakeLists.txt).
target_link_libraries(sketchform_make_assets PRIVATE sf_io sf_anim PkgConfig::STB)
target_compile_definitions(sketchform_make_assets PRIVATE SKETCHFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sketchform_warnings(sketchform_make_assets)
