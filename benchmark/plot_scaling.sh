#!/usr/bin/env bash
# Draws benchmark/results[/quick]/scaling.png from scaling.csv in the same folder: time per face
# of the library call against model size, one line per scheme and thread count, on log axes,
# with the cost per face of the reference implementations as horizontal lines (one thread,
# measured on the project's machines: the research code's plain filter 14-22 us per face, its
# global scheme about 900, its guided filter about 180), and, from scaling_fixed_work.csv if
# there, the guided method at a fixed 5 rounds on one model at six sizes.
#   benchmark/plot_scaling.sh RESULTS_DIR
set -euo pipefail
out="$1"
sc="$out/scaling.csv"
pd="$(mktemp -d)"
trap 'rm -rf "$pd"' EXIT
awk -F, -v d="$pd" 'NR > 1 && $5 == "library call" { f = d "/" $3 "_" $4 "_thread.dat"; print $2, $6 / $2 * 1e6 > f }' "$sc"
# the fixed-work series (one model at six sizes, the guided method at 5 rounds), fastest of its
# passes per size, if the run measured it
fw="$out/scaling_fixed_work.csv"
if [ -f "$fw" ]; then
  awk -F, -v d="$pd" 'NR > 1 { k = $2 " " $4; if (!(k in best) || $6 < best[k]) best[k] = $6 }
    END { for (k in best) { split(k, a, " "); print a[1], best[k] / a[1] * 1e6 > (d "/guided at 5 rounds, one model,_" a[2] "_thread.dat") } }' "$fw"
  for f in "$pd"/"guided at 5 rounds, one model,"_*.dat; do sort -n "$f" -o "$f"; done
fi
plot=""
for f in "$pd"/*.dat; do
  t=$(basename "$f" .dat | tr '_' ' ')
  plot="$plot${plot:+, }'$f' using 1:2 with linespoints lw 2 title '$t'"
done
plot="$plot, 22 with lines dt 2 lc rgb '#606060' title 'reference code, plain filter (14-22)'"
plot="$plot, 14 with lines dt 2 lc rgb '#606060' notitle"
plot="$plot, 180 with lines dt 3 lc rgb '#a00000' title 'reference code, guided filter (180)'"
plot="$plot, 900 with lines dt 4 lc rgb '#0000a0' title 'reference code, global scheme (900)'"
gnuplot <<GP
set terminal png size 900,700
set output '$out/scaling.png'
set logscale x
set logscale y
set xlabel 'faces'
set ylabel 'microseconds per face (library call), log scale'
set yrange [0.5:2000]
set title 'Time per face against model size; horizontal lines: the reference implementations, one thread'
set key below
set grid
set format y '%g'
plot $plot
GP
