# Plots bench_scale's data file (issue #18 part 5): precomputation, memory and planning time
# against the sphere count, one line per level, with the goals at 30 000 spheres.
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

set title 'Precomputation [s], dashed: visibility table (goal: 180 s at 30 000)'
set ylabel 'seconds'
plot for [b=0:*] dat index b using 1:5 with linespoints lw 2 lc b+1 title columnheader(1), \
     for [b=0:*] dat index b using 1:4 with linespoints dt 2 lc b+1 notitle, \
     180 with lines lc rgb 'red' dt 3 title 'goal'

set title 'Memory per 1000 spheres [MB] (goal: 3 MB)'
set ylabel 'MB / 1000 spheres'
unset logscale y
set yrange [0:*]
plot for [b=0:*] dat index b using 1:7 with linespoints lw 2 lc b+1 notitle, \
     3 with lines lc rgb 'red' dt 3 title 'goal'

set title 'A* search, mean [ms] (goal: 10 ms at 30 000)'
set ylabel 'ms'
plot for [b=0:*] dat index b using 1:12 with linespoints lw 2 lc b+1 notitle, \
     10 with lines lc rgb 'red' dt 3 title 'goal'

set title 'Post-processing, mean [ms] (goal: 2 ms at 30 000)'
plot for [b=0:*] dat index b using 1:14 with linespoints lw 2 lc b+1 notitle, \
     2 with lines lc rgb 'red' dt 3 title 'goal'
unset multiplot
