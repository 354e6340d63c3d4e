set terminal pngcairo size 900,600 noenhanced
set output 'bench_results/trials_fold-seed7.png'
set title 'fold-from-pile: folded per garment type (seed 7, bars: Wilson 95 %), beside seed 002 Table III'
set ylabel 'episodes folded (%)'
set yrange [0:105]
set grid ytics
set key top left
set style fill solid 0.7 border -1
set boxwidth 0.35
set xrange [-0.6:3.600000]
plot 'bench_results/trials_fold-seed7.dat' using ($1-0.18):2:xtic(6) with boxes lc rgb '#1f77b4' title 'weft', '' using ($1-0.18):2:3:4 with yerrorbars lc 'black' pt 0 notitle, '' using ($1+0.18):($5 < 0 ? 1/0 : $5) with boxes lc rgb '#999999' title 'seed 002'
