#!/usr/bin/env bash
# Runs the benchmarks of bench/ on the Release build in build/ and prints their markdown
# tables (thesis tables next to the peers they are compared with). Build first
# (scripts/test.sh or scripts/demo.sh). Timings on a shared machine are noisy: every
# benchmark reports medians of several runs, and ratios measured in one run.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin
cache=.cache/openarena
bsp=$("$bin/camctl-openarena" unpack oa_dm1 --cache "$cache")

# Date and machine first: the figures of bench/README.md name where they were taken.
echo "# camctl benchmarks, $(date -u +%Y-%m-%d) on $(nproc) cores of $(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2 | sed "s/^ *//"), load $(cut -d" " -f1 /proc/loadavg)"
echo

echo "## camctl-view frame time, 1280x720 (bench_view)"
OSG_FILE_PATH="$(dirname "$(dirname "$bsp")")" \
  "$bin/bench_view" --size 1280x720 --frames 30 media/scenes/*.osgt "$bsp" 2>/dev/null
echo
echo "## camctl-viewer in a window (Xvfb, llvmpipe) vs camctl-view headless, town 1280x720 (bench_viewer)"
"$bin/bench_viewer" --size 1280x720 --frames 200 --runs 5
echo
echo "## SceneCollision rays/s on OpenArena oa_dm1 vs a plain btCollisionWorld::rayTest loop (bench_rays)"
"$bin/bench_rays" --map oa_dm1 --cache "$cache"
echo
echo "## Roadmap precomputation, thesis ch. 3 Table 1 columns (bench_roadmap)"
"$bin/bench_roadmap" media/scenes/*.osgt
echo
echo "## Transitions, thesis ch. 3 Table 1 run-time rows and quality vs baselines (bench_transitions)"
"$bin/bench_transitions" media/scenes "$bsp" --spheres 3000 --triples 100 \
  --cache .cache/bench-roadmaps 2>/dev/null
echo
echo "## Dynamic scenarios, thesis ch. 3 §4 Fig. 16-19: occluded share, collisions, replanning latency, follow cost (bench_dynamic)"
"$bin/bench_dynamic" --cache .cache/bench-roadmaps 2>/dev/null
echo
echo "## Stereo: ch. 4 Table 2 content scaling and solver cost (bench_stereo)"
"$bin/bench_stereo"
echo
echo "## Color: held-out error vs affine, OpenCV ccm and root-polynomial; solve time; LUT (bench_color)"
"$bin/bench_color"
echo
echo "## Color: ColorBalancePass frame time, headless (bench_color_pass)"
"$bin/bench_color_pass"
