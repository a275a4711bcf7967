sketchform_test(generate_tests
  SOURCES lathe_test.cpp params_test.cpp sweep_test.cpp rings_test.cpp topology_test.cpp surface_test.cpp
    detail_errors_test.cpp along_test.cpp
    mesh_properties.cpp
  LIBS sf_generate)
