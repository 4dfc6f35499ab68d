#!/usr/bin/env bash
# Installs what SHR Studio needs and this machine lacks; does nothing when all is there.
#   - Debian packages (through apt-get; as root, or with sudo); libopenblas0-pthread becomes
#     libtorch's BLAS through Debian's alternatives (the reference BLAS ran the networks ~6x slower),
#   - the built-in default face model: the npm package @mediapipe/face_mesh, pinned, into
#     ${SHR_DEPS_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/shr-studio}.
set -euo pipefail

packages=(
  cmake ninja-build pkg-config g++ ccache
  libeigen3-dev libopencv-dev opencv-data libtorch-dev libgloo-dev libassimp-dev libdlib-dev libdlib-data
  libopenblas0-pthread
  libhdf5-dev libmatio-dev nlohmann-json3-dev libcli11-dev
  libimgui-dev libglfw3-dev libgl-dev libegl-dev
  libegl-mesa0 libgl1-mesa-dri libglx-mesa0
  libplplot-dev plplot-driver-cairo fonts-dejavu-core
  libgtest-dev
  libexpat1-dev   # the CVAT XML reader (core/data's cvat_xml)
  clang-14 libclang-rt-14-dev   # the sanitized build and the fuzz targets (scripts/sanitize.sh, fuzz.sh)
  pybind11-dev python3-dev python3-numpy python3-pytest   # the Python module (python/)
  help2man   # the man pages, made from --help
)
mediapipe_package="@mediapipe/face_mesh"
mediapipe_version="0.4.1657299874"   # keep in step with core/model/include/shr/model/mediapipe_face.h
deps_dir="${SHR_DEPS_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/shr-studio}"

say() { printf 'setup: %s\n' "$*"; }

# apt-get needs root; use sudo when there is one and we are not root.
sudo=""
if [[ $(id -u) -ne 0 ]] && command -v sudo >/dev/null; then sudo=sudo; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  say "installing ${#missing[@]} Debian packages: ${missing[*]}"
  if [[ $(id -u) -ne 0 && -z $sudo ]]; then
    say "need root (or sudo) to install: ${missing[*]}"
    exit 1
  fi
  $sudo apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
    "${missing[@]}" >/dev/null
fi

package_json="$deps_dir/node_modules/$mediapipe_package/package.json"
if ! grep -q "\"version\": *\"$mediapipe_version\"" "$package_json" 2>/dev/null; then
  if ! command -v npm >/dev/null; then
    say "npm is not installed; installing Debian's npm for the default face model"
    { $sudo apt-get update -qq && $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq npm >/dev/null; } || {
      say "cannot install npm: the default face model ($mediapipe_package@$mediapipe_version) is"
      say "missing. Install npm, or use another model with --model FILE."
      exit 1
    }
  fi
  say "installing the default face model: $mediapipe_package@$mediapipe_version into $deps_dir"
  mkdir -p "$deps_dir"
  npm install --prefix "$deps_dir" --no-audit --no-fund --loglevel=error \
    "$mediapipe_package@$mediapipe_version" >/dev/null || {
    say "npm could not install $mediapipe_package@$mediapipe_version (is the npm registry"
    say "reachable?). Without it only --model FILE works."
    exit 1
  }
fi
say "all dependencies present"
