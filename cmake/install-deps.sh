#!/usr/bin/env bash
# Installs every Debian 12 package Sketchform needs to build, run and test, and only those.
# Unattended, as root (or through sudo when it is available). Quick when everything is present: it only
# calls apt when a package is missing.
#   SKETCHFORM_NO_BLENDER=1  skips Blender (about 170 packages), used only by the OBJ import test, which
#                            then reports itself as skipped.
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ pkg-config
  libglm-dev libcereal-dev rapidjson-dev
  libtbb-dev                    # the evaluator's worker pool (oneTBB)
  # test and benchmark
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev   # libFuzzer for the project-file fuzzer
  clang-format                  # the formatting check
  libembree-dev                 # Embree: the picking BVH (pick_bench also compares it with our own)
  # renderer: the Vulkan loader and headers, lavapipe (the CPU device of every render test), the
  # validation layers every render test runs with, glslangValidator for the shaders, libpng for PNG output
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools libpng-dev
  ffmpeg                        # sketchform render -o OUT.mp4 / OUT.gif pipes frames to it
  # renderer's window path: the swapchain test opens a real X window (xcb) on an Xvfb server it starts
  xvfb libxcb1-dev
  # the editor: Dear ImGui 1.86 (with its GLFW and Vulkan backends) on GLFW; xdotool drives the real
  # window in the end-to-end test
  libimgui-dev libglfw3-dev xdotool
  libxcb-shm0-dev               # the editor puts lavapipe's frames into its X window through MIT-SHM
)
if [ "${SKETCHFORM_NO_BLENDER:-0}" != 1 ]; then
  packages+=(blender)           # checks that exported OBJ files import as quads
fi

missing=()
for p in "${packages[@]}"; do
  if [ "$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null)" != installed ]; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root (missing: ${missing[*]})" >&2; exit 1; }
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
