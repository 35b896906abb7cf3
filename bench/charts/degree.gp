set terminal pngcairo noenhanced size 1000,700 font 'Sans,10'
set output 'degree.png'
set title "Time against degree, 16 digits asked (synthetic p_E1, 16 to 500 modes), log-log; slope = least-squares fit of log t on log n"
set xlabel 'degree n'
set ylabel 'median wall time per solve (ms)'
set logscale xy
set grid
set key top left box opaque
set xtics (65, 129, 257, 513, 1025, 2001)
set xrange [55:2301]
plot 'degree.dat' index 0 using 1:2 with linespoints lw 2 pt 5 lc rgb '#1f77b4' title 'fiv aberth 16d (slope 2.99)', \
     'degree.dat' index 1 using 1:2 with linespoints lw 2 pt 6 lc rgb '#9ecae1' title 'fiv model 16d (slope 3.01)', \
     'degree.dat' index 2 using 1:2 with linespoints lw 3 pt 7 lc rgb '#08306b' title 'fiv modal 16d (slope 1.75)', \
     'degree.dat' index 3 using 1:2 with linespoints lw 2 pt 8 lc rgb '#17becf' title 'fiv double (slope 2.25)', \
     'degree.dat' index 4 using 1:2 with linespoints lw 2 pt 9 lc rgb '#d62728' title 'mpsolve s 16d (slope 2.53)', \
     'degree.dat' index 5 using 1:2 with linespoints lw 2 pt 10 lc rgb '#ff7f0e' title 'mpsolve u 16d (slope 2.94)', \
     'degree.dat' index 6 using 1:2 with linespoints lw 2 pt 11 lc rgb '#2ca02c' title 'arb 16d (slope 3.28)', \
     'degree.dat' index 7 using 1:2 with linespoints lw 2 pt 12 lc rgb '#9467bd' title 'gsl companion (slope 2.58)', \
     0.826964 * (x / 65)**2.1 with lines dt 2 lw 1.5 lc rgb '#08306b' title 'goal: slope 2.1 (drawn through fiv modal at degree 65)', \
     '+' using (2001):(2000) every ::0::0 with points pt 3 ps 3 lw 2 lc rgb '#000000' title 'goal: every root of degree 2001 certified in 2 s'
set terminal svg noenhanced size 1000,700 font 'Sans,10'
set output 'degree.svg'
set title "Time against degree, 16 digits asked (synthetic p_E1, 16 to 500 modes), log-log; slope = least-squares fit of log t on log n"
set xlabel 'degree n'
set ylabel 'median wall time per solve (ms)'
set logscale xy
set grid
set key top left box opaque
set xtics (65, 129, 257, 513, 1025, 2001)
set xrange [55:2301]
plot 'degree.dat' index 0 using 1:2 with linespoints lw 2 pt 5 lc rgb '#1f77b4' title 'fiv aberth 16d (slope 2.99)', \
     'degree.dat' index 1 using 1:2 with linespoints lw 2 pt 6 lc rgb '#9ecae1' title 'fiv model 16d (slope 3.01)', \
     'degree.dat' index 2 using 1:2 with linespoints lw 3 pt 7 lc rgb '#08306b' title 'fiv modal 16d (slope 1.75)', \
     'degree.dat' index 3 using 1:2 with linespoints lw 2 pt 8 lc rgb '#17becf' title 'fiv double (slope 2.25)', \
     'degree.dat' index 4 using 1:2 with linespoints lw 2 pt 9 lc rgb '#d62728' title 'mpsolve s 16d (slope 2.53)', \
     'degree.dat' index 5 using 1:2 with linespoints lw 2 pt 10 lc rgb '#ff7f0e' title 'mpsolve u 16d (slope 2.94)', \
     'degree.dat' index 6 using 1:2 with linespoints lw 2 pt 11 lc rgb '#2ca02c' title 'arb 16d (slope 3.28)', \
     'degree.dat' index 7 using 1:2 with linespoints lw 2 pt 12 lc rgb '#9467bd' title 'gsl companion (slope 2.58)', \
     0.826964 * (x / 65)**2.1 with lines dt 2 lw 1.5 lc rgb '#08306b' title 'goal: slope 2.1 (drawn through fiv modal at degree 65)', \
     '+' using (2001):(2000) every ::0::0 with points pt 3 ps 3 lw 2 lc rgb '#000000' title 'goal: every root of degree 2001 certified in 2 s'
