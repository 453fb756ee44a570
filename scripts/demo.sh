#!/usr/bin/env bash
# The main job: installs the dependencies, builds camctl, renders the sample scenes and
# an OpenArena level into out/, and writes the benchmark tables to out/bench.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"

bin=build/bin
out=out
mkdir -p "$out"

echo "== sample scenes (media/scenes) -> $out/"
for scene in media/scenes/*.osgt; do
  name=$(basename "$scene" .osgt)
  # The last frame of a short orbit: raised 20 degrees, so flat scenes are not seen edge-on.
  "$bin/camctl-view" "$scene" --size 1280x720 --orbit --frames 8 --out "$out/$name.png"
  "$bin/camctl-view" "$scene" --size 640x360 --orbit --frames 60 --out "$out/${name}_orbit.mp4"
done

echo "== OpenArena level oa_dm1 -> $out/"
bsp=$("$bin/camctl-openarena" unpack oa_dm1 --cache .cache/openarena)
# The bsp plugin looks textures up as textures/...: the unpacked root goes on OSG's file path.
export OSG_FILE_PATH="$(dirname "$(dirname "$bsp")")"
"$bin/camctl-view" "$bsp" --size 1280x720 --orbit --frames 8 --out "$out/oa_dm1.png" 2>/dev/null
"$bin/camctl-view" "$bsp" --size 640x360 --orbit --frames 60 --out "$out/oa_dm1_orbit.mp4" 2>/dev/null
unset OSG_FILE_PATH

echo "== benchmarks -> $out/bench.md"
scripts/bench.sh | tee "$out/bench.md"
echo "demo: outputs in $out/"
ls -la "$out"
