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
  libstb-dev                    # stb_image: the editor reads reference images (PNG, JPEG)
  libtbb-dev                    # the evaluator's worker pool (oneTBB)
  libosd-dev                    # OpenSubdiv: Catmull-Clark subdivision (engine/surface)
  libopenvdb-dev libboost-dev   # OpenVDB level sets: fuse (engine/surface); its headers need Boost's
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
  fonts-dejavu-core             # the editor's interface font, DejaVu Sans
  # tools/slurm's test (tests/slurm) starts a real one-node Slurm cluster in a temporary folder: munged,
  # slurmctld, slurmd and the client commands (sbatch, squeue, scontrol, sinfo); never as services
  munge slurmctld slurmd slurm-client
  librsvg2-bin                  # rsvg-convert: the bench --plot test draws the SVG with a real renderer
)
if [ "${SKETCHFORM_NO_BLENDER:-0}" != 1 ]; then
  # checks that exported OBJ files import as quads and glTF files play as they do in Sketchform; its
  # glTF add-on needs numpy
  packages+=(blender python3-numpy)
fi
# Node.js runs the real glTF clients of the export tests (the Khronos validator, three.js). A machine
# whose node and npm come from elsewhere (NodeSource) keeps them: Debian's npm would conflict.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if [ "$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null)" != installed ]; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  as_root=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: run as root (missing: ${missing[*]})" >&2; exit 1; }
    as_root=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  # munge's, slurmctld's and slurmd's postinst start their services through invoke-rc.d, which without
  # systemd runs the init scripts: a munged would be left running (the Slurm ones stop for want of
  # /etc/slurm/slurm.conf). A policy-rc.d that denies every start (exit 101) keeps the install from
  # starting anything; it is ours only while apt runs, and only when the machine had none (containers
  # often have one).
  policy=/usr/sbin/policy-rc.d
  if [ ! -e "$policy" ]; then
    "${as_root[@]}" sh -c "printf '#!/bin/sh\\nexit 101\\n' > $policy && chmod 755 $policy"
    trap '"${as_root[@]}" rm -f "$policy"' EXIT
  fi
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  if [ -n "$(trap -p EXIT)" ]; then
    "${as_root[@]}" rm -f "$policy"
    trap - EXIT
  fi
fi

# The glTF clients, at the versions of the committed lockfile, into tests/gltf/node_modules (npm's
# registry; nothing global). Skipped when that folder already matches the lockfile.
clients="$(cd "$(dirname "$0")/.." && pwd)/tests/gltf"
if ! cmp -s "$clients/package-lock.json" "$clients/node_modules/.package-lock.json.installed" 2>/dev/null; then
  echo "install-deps: installing the glTF clients (npm ci in tests/gltf)"
  (cd "$clients" && npm ci --no-audit --no-fund --loglevel=error >/dev/null) || {
    echo "install-deps: npm ci in tests/gltf failed: the glTF tests need the npm registry (and its" \
         "certificate authority, for a registry behind a proxy: npm's cafile or NODE_EXTRA_CA_CERTS)" >&2
    exit 1
  }
  cp "$clients/package-lock.json" "$clients/node_modules/.package-lock.json.installed"
fi
