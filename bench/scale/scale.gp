# Plots bench_scale's data file (issue #18 part 5): precomputation, memory and planning time
# against the sphere count, one colour per level, with the goals at 30 000 spheres. Solid:
# the per-pair visibility table (wall clock as measured); dashed: its build CPU seconds / 2
# (the wall time on 2 free cores); dotted: the clustered table (ClusteredVisibilityTable).
#   gnuplot -e "dat='scale.dat'; out='scale.png'" bench/scale/scale.gp
if (!exists("dat")) dat = 'scale.dat'
if (!exists("out")) out = 'scale.png'
set terminal pngcairo size 1400,1000 font ',11'
set output out
set multiplot layout 2,2 title 'Roadmap scale on OpenArena levels (25 % visibility distance, 2 cores)'
set key top left
set grid
set logscale xy
set xlabel 'spheres'
set xrange [2000:40000]

set title 'Precomputation [s] (goal: 180 s at 30 000)'
set ylabel 'seconds'
plot for [b=0:*] dat index b using 1:5 with linespoints lw 2 lc b+1 title columnheader(1), \
     for [b=0:*] dat index b using 1:($23/2) with linespoints dt 2 lc b+1 title 'CPU / 2', \
     for [b=0:*] dat index b using 1:($3+$16) with linespoints dt 3 lc b+1 title 'clustered', \
     180 with lines lc rgb 'red' dt 3 title 'goal'

set title 'Memory per 1000 spheres [MB] (goal: 3 MB)'
set ylabel 'MB / 1000 spheres'
plot for [b=0:*] dat index b using 1:7 with linespoints lw 2 lc b+1 title 'per-pair table', \
     for [b=0:*] dat index b using 1:18 with linespoints dt 3 lc b+1 title 'clustered', \
     3 with lines lc rgb 'red' dt 3 title 'goal'

unset logscale y
set yrange [0:*]
set title 'A* search, mean [ms] (goal: 10 ms at 30 000)'
set ylabel 'ms'
plot for [b=0:*] dat index b using 1:12 with linespoints lw 2 lc b+1 title 'wall', \
     for [b=0:*] dat index b using 1:21 with linespoints dt 2 lc b+1 title 'thread CPU', \
     10 with lines lc rgb 'red' dt 3 title 'goal'

set title 'Post-processing, mean [ms] (goal: 2 ms at 30 000)'
plot for [b=0:*] dat index b using 1:14 with linespoints lw 2 lc b+1 title 'wall', \
     for [b=0:*] dat index b using 1:22 with linespoints dt 2 lc b+1 title 'thread CPU', \
     2 with lines lc rgb 'red' dt 3 title 'goal'
unset multiplot
