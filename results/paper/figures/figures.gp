set terminal pngcairo size 900,600 noenhanced
set datafile separator ','
set grid
set key top right
set terminal pngcairo size 900,1000 noenhanced
set output 'results/paper/figures/fig6a_base_position.png'
set multiplot layout 3,1 title 'Fig. 6(a) case 2: base and CoM position, kinematics vs truth (black lines: double to single support)'
set xrange [9.5:12.5]
set arrow from 9.596000, graph 0 to 9.596000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 9.964000, graph 0 to 9.964000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 10.316000, graph 0 to 10.316000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 10.672000, graph 0 to 10.672000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 11.024000, graph 0 to 11.024000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 11.384000, graph 0 to 11.384000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 11.752000, graph 0 to 11.752000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 12.116000, graph 0 to 12.116000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 12.480000, graph 0 to 12.480000, graph 1 nohead lc rgb 'black' lw 0.5
set key outside top center horizontal
unset xlabel
set ylabel 'x [m]'
plot 'results/paper/runs/case2/trace.csv' every ::1 using ($2):($4) with lines lw 2 title 'true base', '' every ::1 using ($2):($16) with lines title 'kinematics-only base', '' every ::1 using ($2):($22) with lines lw 2 dt 3 title 'kinematics-only CoM', '' every ::1 using ($2):($10) with lines dt 2 title 'fused base (MoCap)'
unset xlabel
set ylabel 'y [m]'
plot 'results/paper/runs/case2/trace.csv' every ::1 using ($2):($5) with lines lw 2 title 'true base', '' every ::1 using ($2):($17) with lines title 'kinematics-only base', '' every ::1 using ($2):($23) with lines lw 2 dt 3 title 'kinematics-only CoM', '' every ::1 using ($2):($11) with lines dt 2 title 'fused base (MoCap)'
set xlabel 'time [s]'
set ylabel 'z [m]'
plot 'results/paper/runs/case2/trace.csv' every ::1 using ($2):($6) with lines lw 2 title 'true base', '' every ::1 using ($2):($18) with lines title 'kinematics-only base', '' every ::1 using ($2):($24) with lines lw 2 dt 3 title 'kinematics-only CoM', '' every ::1 using ($2):($12) with lines dt 2 title 'fused base (MoCap)'
unset multiplot
unset arrow
unset xrange
unset xlabel
set key inside top right vertical
set terminal pngcairo size 900,600 noenhanced
set terminal pngcairo size 900,1000 noenhanced
set output 'results/paper/figures/fig6b_base_velocity.png'
set multiplot layout 3,1 title 'Fig. 6(b) case 2: base velocity, kinematics vs truth (black lines: double to single support)'
set xrange [9.5:12.5]
set arrow from 9.596000, graph 0 to 9.596000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 9.964000, graph 0 to 9.964000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 10.316000, graph 0 to 10.316000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 10.672000, graph 0 to 10.672000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 11.024000, graph 0 to 11.024000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 11.384000, graph 0 to 11.384000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 11.752000, graph 0 to 11.752000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 12.116000, graph 0 to 12.116000, graph 1 nohead lc rgb 'black' lw 0.5
set arrow from 12.480000, graph 0 to 12.480000, graph 1 nohead lc rgb 'black' lw 0.5
set key outside top center horizontal
unset xlabel
set ylabel 'vx [m/s]'
plot 'results/paper/runs/case2/trace.csv' every ::1 using ($2):($7) with lines lw 2 title 'true', '' every ::1 using ($2):($19) with lines title 'kinematics only', '' every ::1 using ($2):($13) with lines dt 2 title 'fused (MoCap)'
unset xlabel
set ylabel 'vy [m/s]'
plot 'results/paper/runs/case2/trace.csv' every ::1 using ($2):($8) with lines lw 2 title 'true', '' every ::1 using ($2):($20) with lines title 'kinematics only', '' every ::1 using ($2):($14) with lines dt 2 title 'fused (MoCap)'
set xlabel 'time [s]'
set ylabel 'vz [m/s]'
plot 'results/paper/runs/case2/trace.csv' every ::1 using ($2):($9) with lines lw 2 title 'true', '' every ::1 using ($2):($21) with lines title 'kinematics only', '' every ::1 using ($2):($15) with lines dt 2 title 'fused (MoCap)'
unset multiplot
unset arrow
unset xrange
unset xlabel
set key inside top right vertical
set terminal pngcairo size 900,600 noenhanced
set output 'results/paper/figures/fig7a_case1_phase.png'
set title 'Fig. 7(a) case 1: lateral phase path from release to the fall'
set xlabel 'y [m]'
set ylabel 'ydot [m/s]'
plot 'results/paper/runs/case1/trace.csv' every ::1 using (($2)>=4.5 && ($2)<=5.98933 ? ($5) : NaN):($8) with lines title 'true base'
set output 'results/paper/figures/fig7b_case2_phase.png'
set title 'Fig. 7(b) case 2: lateral phase path of four steps (20 to 24)'
plot 'results/paper/runs/case2/trace.csv' every ::1 using (($2)>=11.6787 && ($2)<=13.1353 ? ($5) : NaN):($8) with lines title 'true base'
set output 'results/paper/figures/fig7c_estimation_error.png'
set title 'Fig. 7(c): lateral base estimation error'
set xlabel 'time [s]'
set ylabel 'estimate - true y [m]'
plot 'results/paper/runs/case1/trace.csv' every ::1 using ($2):(($17)-($5)) with lines title 'case 1: kinematics (used)', 'results/paper/runs/case2/trace.csv' every ::1 using ($2):(($17)-($5)) with lines title 'case 2: kinematics (not used)', 'results/paper/runs/case2/trace.csv' every ::1 using ($2):(($11)-($5)) with lines lw 2 title 'case 2: fused (used)'
set output 'results/paper/figures/fig7d_case2_position.png'
set title 'Fig. 7(d) case 2: base position'
set xlabel 'time [s]'
set ylabel 'position [m]'
plot 'results/paper/runs/case2/trace.csv' every ::1 using ($2):($4) with lines title 'x', '' every ::1 using ($2):($5) with lines title 'y'
