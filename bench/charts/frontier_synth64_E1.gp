set terminal pngcairo noenhanced size 1100,720 font 'Sans,10'
set output 'frontier_synth64_E1.png'
set title "Speed against accuracy: synth64_E1 (degree 257), every solver setting, one run"
set xlabel 'correct significant digits of the worst root: -log10(max relative error against the certified reference)'
set ylabel 'median time per solve (ms, log scale)'
set logscale y
set grid
set key bottom right box opaque
set xrange [-5:*]
set offsets 0, 45, 0, 0
plot 'frontier_synth64_E1.dat' index 4 using 1:2 with fsteps lw 2 lc rgb '#bbbbbb' title 'frontier (no setting faster and more accurate)', \
     '' index 0 using 1:2 with points pt 7 ps 1.3 lc rgb '#1f77b4' title 'fiv', \
     '' index 1 using 1:2 with points pt 5 ps 1.3 lc rgb '#d62728' title 'MPSolve', \
     '' index 2 using 1:2 with points pt 9 ps 1.5 lc rgb '#2ca02c' title 'Arb', \
     '' index 3 using 1:2 with points pt 11 ps 1.5 lc rgb '#9467bd' title 'GSL', \
     '' index 0 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#1f77b4' notitle, \
     '' index 1 using 1:2:3 with labels offset 0.8,-0.6 left font 'Sans,8' tc rgb '#d62728' notitle, \
     '' index 2 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#2ca02c' notitle, \
     '' index 3 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#9467bd' notitle
set terminal svg noenhanced size 1100,720 font 'Sans,10'
set output 'frontier_synth64_E1.svg'
set title "Speed against accuracy: synth64_E1 (degree 257), every solver setting, one run"
set xlabel 'correct significant digits of the worst root: -log10(max relative error against the certified reference)'
set ylabel 'median time per solve (ms, log scale)'
set logscale y
set grid
set key bottom right box opaque
set xrange [-5:*]
set offsets 0, 45, 0, 0
plot 'frontier_synth64_E1.dat' index 4 using 1:2 with fsteps lw 2 lc rgb '#bbbbbb' title 'frontier (no setting faster and more accurate)', \
     '' index 0 using 1:2 with points pt 7 ps 1.3 lc rgb '#1f77b4' title 'fiv', \
     '' index 1 using 1:2 with points pt 5 ps 1.3 lc rgb '#d62728' title 'MPSolve', \
     '' index 2 using 1:2 with points pt 9 ps 1.5 lc rgb '#2ca02c' title 'Arb', \
     '' index 3 using 1:2 with points pt 11 ps 1.5 lc rgb '#9467bd' title 'GSL', \
     '' index 0 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#1f77b4' notitle, \
     '' index 1 using 1:2:3 with labels offset 0.8,-0.6 left font 'Sans,8' tc rgb '#d62728' notitle, \
     '' index 2 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#2ca02c' notitle, \
     '' index 3 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#9467bd' notitle
