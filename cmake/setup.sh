#!/usr/bin/env bash
# The two set-up commands of the README.
#   bash cmake/setup.sh run    install what is missing, build (release), run Sketchform on the default scene
#   bash cmake/setup.sh test   install what is missing, build both presets, run every test, the format
#                              check and a short fuzz run of the project loader
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

bash cmake/install-deps.sh

case "${1:-}" in
  run)
    cmake --preset release >/dev/null
    cmake --build --preset release --target sketchform -j "$jobs"
    ./build/release/editor/sketchform
    ;;
  test)
    bash cmake/check-format.sh
    for preset in release debug; do
      echo "== $preset: configure, build, test"
      cmake --preset "$preset" >/dev/null
      cmake --build --preset "$preset" -j "$jobs"
      ctest --preset "$preset" -j "$jobs"
    done
    echo "== fuzz: a fixed-seed libFuzzer run of the project loader over the kept corpus"
    cmake --preset fuzz >/dev/null
    # Only the fuzzer and what it links: the rest is built and tested by the two presets above.
    cmake --build --preset fuzz --target project_fuzz -j "$jobs"
    bash tests/fuzz/run-fuzz.sh build/fuzz/tests/fuzz/project_fuzz "${SKETCHFORM_FUZZ_SECONDS:-180}"
    echo "== all tests passed"
    ;;
  *)
    echo "usage: bash cmake/setup.sh run|test" >&2
    exit 2
    ;;
esac
