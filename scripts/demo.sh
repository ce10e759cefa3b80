#!/usr/bin/env bash
# Builds rt and renders the demo image (the lecture's scene) to seed_scene.png.
# Extra arguments go to the example: scripts/demo.sh -W 1920 -H 1080 -b 4
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build/demo -DCMAKE_BUILD_TYPE=Release -DRT_BUILD_TESTS=OFF >/dev/null
cmake --build build/demo -j"$(nproc)" --target seed_scene >/dev/null
build/demo/examples/seed_scene -o seed_scene.png "$@"
