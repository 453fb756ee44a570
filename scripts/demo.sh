#!/usr/bin/env bash
# The main job: installs the dependencies, builds camctl, renders the sample scenes and
# an OpenArena level into out/, and writes the benchmark tables to out/bench.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh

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
# As the first player sees the level (its spawn point), and an orbit around it from outside.
"$bin/camctl-view" "$bsp" --size 1280x720 --out "$out/oa_dm1.png"
"$bin/camctl-view" "$bsp" --size 640x360 --orbit --frames 60 --out "$out/oa_dm1_orbit.mp4"

echo "== visibility transition in the town (ch. 3, Fig. 15 top) -> $out/"
# From a street crossing to the square, looking at the well: the planner flies over the
# roofs to where the well is visible; the overview shows the path on the roadmap spheres.
"$bin/camctl-roadmap" build media/scenes/town.osgt -o "$out/town.camroadmap" --dx 2.5
"$bin/camctl-view" media/scenes/town.osgt --roadmap "$out/town.camroadmap" \
  --transition -31.5,-31.5,2 -5,-5,2.5 0,0,1 --camera-radius 0.2 --size 640x360 \
  --out "$out/town_transition.mp4" --overview "$out/town_transition.png"

echo "== visibility transition in OpenArena oa_dm1 -> $out/"
# A game camera's shot (camctl-openarena shot): from the first spawn point to the farthest
# one that sees an item, looking at it. The roadmap is built from the level's brushes, its
# free space kept connected to the spawn points (the void outside the level dropped).
read -r start end focus < <("$bin/camctl-openarena" shot oa_dm1 --cache .cache/openarena)
"$bin/camctl-roadmap" build "$bsp" -o "$out/oa_dm1.camroadmap" 2>"$out/oa_dm1_roadmap.log"
"$bin/camctl-view" "$bsp" --roadmap "$out/oa_dm1.camroadmap" \
  --transition "$start" "$end" "$focus" --camera-radius 0.15 \
  --size 640x360 --out "$out/oa_dm1_transition.mp4" --overview "$out/oa_dm1_transition.png" 2>"$out/oa_dm1_transition.log"

echo "== benchmarks -> $out/bench.md"
scripts/bench.sh | tee "$out/bench.md"
echo "== AR app (ch. 5 §5): sample video -> camctl-ar -> $out/ar_demo.mp4, $out/ar_side_by_side.mp4"
# The simulated hand-held clip of the marker card with its ground truth, the demo object,
# the camera's intrinsics (from the truth's first row), then the AR composite (rbf
# balancing) and the none | affine | rbf comparison; bench_ar adds its figures to bench.md.
"$bin/camctl-make-sample-video" --card media/marker/card.json -o "$out/ar_sample.mp4" --frames 90
"$bin/camctl-make-ar-toy" "$out/ar_toy.osgt"
awk -F, '/^#/ { next } !header { for (i = 1; i <= NF; i++) c[$i] = i; header = 1; next }
  { printf "%%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ %s, 0., %s, 0., %s, %s, 0., 0., 1. ]\n",
      $c["fx"], $c["cx"], $c["fy"], $c["cy"]; exit }' "$out/ar_sample.mp4.truth.csv" > "$out/ar_camera.yml"
"$bin/camctl-ar" --video "$out/ar_sample.mp4" --card media/marker/card.json --model "$out/ar_toy.osgt" \
  --intrinsics "$out/ar_camera.yml" -o "$out/ar_demo.mp4" --diagnostics "$out/ar_demo.csv"
"$bin/camctl-ar" --video "$out/ar_sample.mp4" --card media/marker/card.json --model "$out/ar_toy.osgt" \
  --intrinsics "$out/ar_camera.yml" -o "$out/ar_side_by_side.mp4" --side-by-side
{ echo; echo "## AR app: color, outliers, tracking, fps on the sample video (bench_ar)"; "$bin/bench_ar" "$out/ar_sample.mp4"; } | tee -a "$out/bench.md"
# A planar natural-feature target instead of the card (the thesis' book cover, ch. 5 Fig. 19):
# python3-skimage's CC0 coffee photograph as the filmed surface, 0.21 m wide.
coffee=$(dpkg -L python3-skimage | grep '/skimage/data/coffee\.png$' | head -n 1)
echo "== AR app on a planar target ($coffee) -> $out/ar_target.mp4"
"$bin/camctl-make-sample-video" --target "$coffee" --target-width 0.21 -o "$out/ar_target_sample.mp4" --frames 90
"$bin/camctl-ar" --video "$out/ar_target_sample.mp4" --target "$coffee" --target-width 0.21 \
  --model "$out/ar_toy.osgt" --intrinsics "$out/ar_camera.yml" -o "$out/ar_target.mp4" \
  --diagnostics "$out/ar_target.csv"

echo "demo: outputs in $out/"
ls -la "$out"
