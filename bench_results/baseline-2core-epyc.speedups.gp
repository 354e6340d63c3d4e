set terminal pngcairo size 2016,800 noenhanced
set output 'bench_results/baseline-2core-epyc.speedups.png'
set title 'Speed-up of each fast backend (median real time; 1 = as fast; above 1 = faster)'
set datafile missing 'NaN'
set logscale y
set ylabel 'speed-up (log scale)'
set style data histogram
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set boxwidth 0.9
set xtics rotate by -60 font ',8'
set grid ytics
set key top left
set bmargin 18
set rmargin 16
plot 'bench_results/baseline-2core-epyc.speedups.dat' using 2:xtic(1) title 'x reference', '' using 3 title 'x fastest peer (same run)', 1 with lines lc 'black' dt 2 notitle
