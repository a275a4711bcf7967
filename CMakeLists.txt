cmake_minimum_required(VERSION 3.25)
project(Sketchform VERSION 0.1.0 LANGUAGES CXX)

# Sketchform: sketch-based 3D modeling and animation. See README.md for use and ../shared/DESIGN.md
# (mirrored in the module table of engine/CMakeLists.txt) for the architecture.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SKETCHFORM_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)
option(SKETCHFORM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

include(cmake/Warnings.cmake)
include(cmake/Shaders.cmake)

find_package(glm REQUIRED)

add_subdirectory(engine)
if(NOT SKETCHFORM_FUZZ)
  add_subdirectory(editor)
endif()

if(SKETCHFORM_BUILD_TESTS OR SKETCHFORM_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()
