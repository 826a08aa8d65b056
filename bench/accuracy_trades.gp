set terminal pngcairo size 1000,650 noenhanced
set output 'bench/accuracy_trades.png'
set title 'speed against accuracy: mean over scenes and frames, 256 x 256'
set xlabel 'rendering rate relative to the accurate reference (x)'
set ylabel 'differing pixels against the reference (%), 0 drawn at 0.001'
set logscale xy
set yrange [0.0005:100]
set key outside right
names = "fast all_trades subpixel snap depth transform lighting tess_spheres tess_patches lights"
plot for [i=0:9] 'bench/accuracy_trades.dat' index i using 3:($4 > 0.001 ? $4 : 0.001) with linespoints title word(names, i + 1), '' index 0:9 using 3:($4 > 0.001 ? $4 : 0.001):1 with labels font ',7' offset 0,0.7 notitle
