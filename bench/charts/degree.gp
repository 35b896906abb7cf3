set terminal pngcairo noenhanced size 1000,700 font 'Sans,10'
set output 'degree.png'
set title "Time against degree, 16 digits asked (synthetic p_E1, 16 to 128 modes), log-log; slope = least-squares fit of log t on log n"
set xlabel 'degree n'
set ylabel 'median time per solve (ms)'
set logscale xy
set grid
set key top left box opaque
set xtics (65, 129, 257, 513)
set xrange [55:590]
plot 'degree.dat' index 0 using 1:2 with linespoints lw 2 pt 5 lc rgb '#1f77b4' title 'fiv aberth 16d (slope 3.55)', \
     'degree.dat' index 1 using 1:2 with linespoints lw 2 pt 6 lc rgb '#17becf' title 'fiv model 16d (slope 3.36)', \
     'degree.dat' index 2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#08306b' title 'fiv modal 16d (slope 2.37)', \
     'degree.dat' index 3 using 1:2 with linespoints lw 2 pt 8 lc rgb '#7f7f7f' title 'fiv double (slope 2.13)', \
     'degree.dat' index 4 using 1:2 with linespoints lw 2 pt 9 lc rgb '#d62728' title 'mpsolve s 16d (slope 2.49)', \
     'degree.dat' index 5 using 1:2 with linespoints lw 2 pt 10 lc rgb '#ff7f0e' title 'mpsolve u 16d (slope 2.85)', \
     'degree.dat' index 6 using 1:2 with linespoints lw 2 pt 11 lc rgb '#2ca02c' title 'arb 16d (slope 3.23)', \
     'degree.dat' index 7 using 1:2 with linespoints lw 2 pt 12 lc rgb '#9467bd' title 'gsl companion (slope 2.54)'
set terminal svg noenhanced size 1000,700 font 'Sans,10'
set output 'degree.svg'
set title "Time against degree, 16 digits asked (synthetic p_E1, 16 to 128 modes), log-log; slope = least-squares fit of log t on log n"
set xlabel 'degree n'
set ylabel 'median time per solve (ms)'
set logscale xy
set grid
set key top left box opaque
set xtics (65, 129, 257, 513)
set xrange [55:590]
plot 'degree.dat' index 0 using 1:2 with linespoints lw 2 pt 5 lc rgb '#1f77b4' title 'fiv aberth 16d (slope 3.55)', \
     'degree.dat' index 1 using 1:2 with linespoints lw 2 pt 6 lc rgb '#17becf' title 'fiv model 16d (slope 3.36)', \
     'degree.dat' index 2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#08306b' title 'fiv modal 16d (slope 2.37)', \
     'degree.dat' index 3 using 1:2 with linespoints lw 2 pt 8 lc rgb '#7f7f7f' title 'fiv double (slope 2.13)', \
     'degree.dat' index 4 using 1:2 with linespoints lw 2 pt 9 lc rgb '#d62728' title 'mpsolve s 16d (slope 2.49)', \
     'degree.dat' index 5 using 1:2 with linespoints lw 2 pt 10 lc rgb '#ff7f0e' title 'mpsolve u 16d (slope 2.85)', \
     'degree.dat' index 6 using 1:2 with linespoints lw 2 pt 11 lc rgb '#2ca02c' title 'arb 16d (slope 3.23)', \
     'degree.dat' index 7 using 1:2 with linespoints lw 2 pt 12 lc rgb '#9467bd' title 'gsl companion (slope 2.54)'
