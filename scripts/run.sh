#!/usr/bin/env bash
# The main job on a fresh machine: set up, build, and open the viewer on the built-in
# default sample. With no display, render that view headlessly to a PNG instead.
# Extra arguments go to shr-studio (see build/app/shr-studio --help).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
  exec build/app/shr-studio "$@"
fi
out="${SHR_RENDER_TO:-build/shr-studio.png}"
echo "run: no display (DISPLAY is unset): rendering the viewer headlessly"
build/app/shr-studio --render-to "$out" "$@"
echo "run: open $(realpath "$out") to see it"
