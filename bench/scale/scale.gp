# Plots bench_scale's data files (issue #18 part 5; one scene per file): precomputation, memory and planning time
# against the sphere count, one colour per level and table, with the goals at 30 000 spheres.
# Solid: wall clock as measured on the shared machine; dashed: CPU (the build's CPU seconds / 2,
# the wall time on 2 free cores; the planning thread's CPU time).
#   gnuplot -e "files='bench/scale/islandctf.dat bench/scale/islanddm.dat'; out='scale.png'" bench/scale/scale.gp
if (!exists("files")) files = 'bench/scale/islandctf.dat'
if (!exists("out")) out = 'scale.png'
set terminal pngcairo size 1400,1000 font ',11'
set output out
set multiplot layout 2,2 title 'Roadmap scale on OpenArena levels (25 % visibility distance, 2 cores; product path: per-pair below 8000 spheres, clustered from there)'
set key top left
set grid
set logscale xy
set xlabel 'spheres'
set xrange [2000:40000]

set title 'Precomputation [s] (goal: 180 s at 30 000)'
set ylabel 'seconds'
plot for [f in files] f using 1:5 with linespoints lw 2 title columnheader(1), \
     for [f in files] f using 1:($23/2) with linespoints dt 2 title 'CPU / 2', \
     180 with lines lc rgb 'red' dt 3 title 'goal'

set title 'Memory per 1000 spheres [MB] (goal: 3 MB)'
set ylabel 'MB / 1000 spheres'
plot for [f in files] f using 1:7 with linespoints lw 2 title columnheader(1), \
     3 with lines lc rgb 'red' dt 3 title 'goal'

unset logscale y
set yrange [0:*]
set title 'A* search, mean [ms] (goal: 10 ms at 30 000)'
set ylabel 'ms'
plot for [f in files] f using 1:12 with linespoints lw 2 title columnheader(1), \
     for [f in files] f using 1:21 with linespoints dt 2 title 'thread CPU', \
     10 with lines lc rgb 'red' dt 3 title 'goal'

set title 'Post-processing, mean [ms] (goal: 2 ms at 30 000)'
plot for [f in files] f using 1:14 with linespoints lw 2 title columnheader(1), \
     for [f in files] f using 1:22 with linespoints dt 2 title 'thread CPU', \
     2 with lines lc rgb 'red' dt 3 title 'goal'
unset multiplot
