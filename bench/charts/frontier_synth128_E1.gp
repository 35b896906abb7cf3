set terminal pngcairo noenhanced size 1200,780 font 'Sans,10'
set output 'frontier_synth128_E1.png'
set title "Speed against accuracy: synth128_E1 (degree 513), every solver setting, one run (further right: more correct digits; lower: faster)"
set xlabel 'correct significant digits of the worst root: -log10(max relative error against the certified reference)'
set ylabel 'median wall time per solve (ms, log scale)'
set logscale y
set grid
set key bottom right box opaque
set xrange [-5:*]
set offsets 0, 45, graph 0.05, graph 0.05
plot 'frontier_synth128_E1.dat' index 2 using 1:2 with fsteps lw 2 lc rgb '#bbbbbb' title 'frontier (no setting faster and more accurate)', \
     '' index 0 using 1:2 with points pt 7 ps 1.6 lc rgb '#08306b' title 'fiv modal (modal form of the model)', \
     '' index 1 using 1:2 with points pt 5 ps 1.3 lc rgb '#d62728' title 'MPSolve secsolve (s)', \
     '' index 0 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#08306b' notitle, \
     '' index 1 using 1:2:3 with labels offset 0.8,-0.6 left font 'Sans,8' tc rgb '#d62728' notitle
set terminal svg noenhanced size 1200,780 font 'Sans,10'
set output 'frontier_synth128_E1.svg'
set title "Speed against accuracy: synth128_E1 (degree 513), every solver setting, one run (further right: more correct digits; lower: faster)"
set xlabel 'correct significant digits of the worst root: -log10(max relative error against the certified reference)'
set ylabel 'median wall time per solve (ms, log scale)'
set logscale y
set grid
set key bottom right box opaque
set xrange [-5:*]
set offsets 0, 45, graph 0.05, graph 0.05
plot 'frontier_synth128_E1.dat' index 2 using 1:2 with fsteps lw 2 lc rgb '#bbbbbb' title 'frontier (no setting faster and more accurate)', \
     '' index 0 using 1:2 with points pt 7 ps 1.6 lc rgb '#08306b' title 'fiv modal (modal form of the model)', \
     '' index 1 using 1:2 with points pt 5 ps 1.3 lc rgb '#d62728' title 'MPSolve secsolve (s)', \
     '' index 0 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#08306b' notitle, \
     '' index 1 using 1:2:3 with labels offset 0.8,-0.6 left font 'Sans,8' tc rgb '#d62728' notitle
