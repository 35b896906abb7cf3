set terminal pngcairo noenhanced size 1200,780 font 'Sans,10'
set output 'frontier_synth128_E1.png'
set title "Speed against accuracy: synth128_E1 (degree 513), every solver setting, one run (further right: more correct digits; lower: faster)"
set xlabel 'correct significant digits of the worst root: -log10(max relative error against the certified reference)'
set ylabel 'median wall time per solve (ms, log scale)'
set logscale y
set grid
set key bottom right box opaque
set lmargin at screen 0.0750
set rmargin at screen 0.9850
set bmargin at screen 0.0850
set tmargin at screen 0.9400
set xrange [-5:100]
set yrange [1e1:1e5]
plot 'frontier_synth128_E1.dat' index 7 using 1:2 with fsteps lw 2 lc rgb '#bbbbbb' title 'frontier (no setting faster and more accurate)', \
     '' index 0 using 1:2 with points pt 7 ps 1.6 lc rgb '#08306b' title 'fiv modal (modal form of the model)', \
     '' index 1 using 1:2 with points pt 7 ps 1.3 lc rgb '#1f77b4' title 'fiv aberth (expanded coefficients)', \
     '' index 2 using 1:2 with points pt 13 ps 1.6 lc rgb '#17becf' title 'fiv double (double Aberth, certified discs)', \
     '' index 3 using 1:2 with points pt 6 ps 1.3 lc rgb '#9ecae1' title 'fiv model, fixed, perturb', \
     '' index 4 using 1:2 with points pt 5 ps 1.3 lc rgb '#d62728' title 'MPSolve secsolve (s)', \
     '' index 5 using 1:2 with points pt 4 ps 1.3 lc rgb '#ff7f0e' title 'MPSolve unisolve (u)', \
     '' index 6 using 1:2 with points pt 11 ps 1.5 lc rgb '#9467bd' title 'GSL companion', \
     '' index 0 using 4:5:3 with labels left font 'Sans,8' tc rgb '#08306b' notitle, \
     '' index 1 using 4:5:3 with labels left font 'Sans,8' tc rgb '#1f77b4' notitle, \
     '' index 2 using 4:5:3 with labels left font 'Sans,8' tc rgb '#17becf' notitle, \
     '' index 3 using 4:5:3 with labels left font 'Sans,8' tc rgb '#9ecae1' notitle, \
     '' index 4 using 4:5:3 with labels left font 'Sans,8' tc rgb '#d62728' notitle, \
     '' index 5 using 4:5:3 with labels left font 'Sans,8' tc rgb '#ff7f0e' notitle, \
     '' index 6 using 4:5:3 with labels left font 'Sans,8' tc rgb '#9467bd' notitle
set terminal svg noenhanced size 1200,780 font 'Sans,10'
set output 'frontier_synth128_E1.svg'
set title "Speed against accuracy: synth128_E1 (degree 513), every solver setting, one run (further right: more correct digits; lower: faster)"
set xlabel 'correct significant digits of the worst root: -log10(max relative error against the certified reference)'
set ylabel 'median wall time per solve (ms, log scale)'
set logscale y
set grid
set key bottom right box opaque
set lmargin at screen 0.0750
set rmargin at screen 0.9850
set bmargin at screen 0.0850
set tmargin at screen 0.9400
set xrange [-5:100]
set yrange [1e1:1e5]
plot 'frontier_synth128_E1.dat' index 7 using 1:2 with fsteps lw 2 lc rgb '#bbbbbb' title 'frontier (no setting faster and more accurate)', \
     '' index 0 using 1:2 with points pt 7 ps 1.6 lc rgb '#08306b' title 'fiv modal (modal form of the model)', \
     '' index 1 using 1:2 with points pt 7 ps 1.3 lc rgb '#1f77b4' title 'fiv aberth (expanded coefficients)', \
     '' index 2 using 1:2 with points pt 13 ps 1.6 lc rgb '#17becf' title 'fiv double (double Aberth, certified discs)', \
     '' index 3 using 1:2 with points pt 6 ps 1.3 lc rgb '#9ecae1' title 'fiv model, fixed, perturb', \
     '' index 4 using 1:2 with points pt 5 ps 1.3 lc rgb '#d62728' title 'MPSolve secsolve (s)', \
     '' index 5 using 1:2 with points pt 4 ps 1.3 lc rgb '#ff7f0e' title 'MPSolve unisolve (u)', \
     '' index 6 using 1:2 with points pt 11 ps 1.5 lc rgb '#9467bd' title 'GSL companion', \
     '' index 0 using 4:5:3 with labels left font 'Sans,8' tc rgb '#08306b' notitle, \
     '' index 1 using 4:5:3 with labels left font 'Sans,8' tc rgb '#1f77b4' notitle, \
     '' index 2 using 4:5:3 with labels left font 'Sans,8' tc rgb '#17becf' notitle, \
     '' index 3 using 4:5:3 with labels left font 'Sans,8' tc rgb '#9ecae1' notitle, \
     '' index 4 using 4:5:3 with labels left font 'Sans,8' tc rgb '#d62728' notitle, \
     '' index 5 using 4:5:3 with labels left font 'Sans,8' tc rgb '#ff7f0e' notitle, \
     '' index 6 using 4:5:3 with labels left font 'Sans,8' tc rgb '#9467bd' notitle
