#!/usr/bin/env bash
# Regenerates the manual's before/after figures, doc/figures/*.png, from meshes that the
# command-line tool produces: each input of ../shared/data (and the shipped mesh) is denoised
# with the settings named in the table below, and every mesh is rendered headlessly by f3d
# under xvfb-run, from the same camera for each model.
#
#   doc/make_figures.sh [--data DIR] [--build DIR]
#
# PLOTS_ONLY=1 redraws only the parameter plots. Needs: apt-get install -y f3d xvfb gnuplot-nox; the tool built in build/ (it is built if missing).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
data="$root/../shared/data"
build="$root/build"
while [ $# -gt 0 ]; do
  case "$1" in
    --data) data="$2"; shift ;;
    --build) build="$2"; shift ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "make_figures.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
for tool in f3d xvfb-run gnuplot; do
  command -v "$tool" > /dev/null || { echo "make_figures.sh: needs $tool (apt-get install -y f3d xvfb gnuplot-nox)" >&2; exit 1; }
done
[ -d "$data/noisy" ] || { echo "make_figures.sh: no meshes in $data (give --data DIR)" >&2; exit 1; }
cli="$build/bin/bilateral_denoise"
if [ ! -x "$cli" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build "$build" -j2 --target bilateral_denoise
fi
out="$here/figures"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
log="$out/figures.log"
: > "$log"
rm -f "$out"/*.png

# render MESH NAME CAMERA...: doc/figures/NAME.png, 360 x 270 pixels
render() {
  local mesh="$1" name="$2"
  shift 2
  xvfb-run -a f3d "$mesh" --output="$out/$name.png" --resolution=360,270 --bg-color=1,1,1 \
    "$@" > /dev/null 2>&1
}

# figure NAME INPUT "CAMERA" [LABEL "CLI OPTIONS"]...: the input as NAME_input.png, then one
# run of the tool per label, rendered as NAME_LABEL.png; the tool's report goes to figures.log
figure() {
  local name="$1" input="$2" camera="$3"
  shift 3
  # shellcheck disable=SC2086
  render "$input" "${name}_input" $camera
  while [ $# -gt 0 ]; do
    local label="$1" options="$2"
    shift 2
    echo "== $name $label: bilateral_denoise $(basename "$input") OUT.off $options" >> "$log"
    # shellcheck disable=SC2086
    "$cli" "$input" "$work/$name-$label.off" $options >> "$log"
    # shellcheck disable=SC2086
    render "$work/$name-$label.off" "${name}_$label" $camera
  done
}

# The parameter plots, from the benchmark's grid (benchmark/results/grid.csv): E_v against sigma_s
# and against K for Scheme I (N_II, T 10, range weights recomputed), against lambda for Scheme II
# (sigma_s 0.4, T 10), on five public pairs.
plots() {
  local grid="$root/benchmark/results/grid.csv" pd="$work/plots"
  mkdir -p "$pd"
  local pairs="fandisk_gd-0.3 fandisk_gd-0.7 block_gd-0.4 bunny_gd-0.2 julius_gd-0.2"
  for p in $pairs; do
    awk -F, -v p="$p" '$1 == p && $2 == "Scheme I" && $3 ~ /K=10 T=10 nb=vertex recompute=yes/ {
        split($3, a, /[= ]/); print a[2], $4 }' "$grid" | sort -g > "$pd/$p.sigma"
    awk -F, -v p="$p" '$1 == p && $2 == "Scheme I" && $3 ~ /^"sigma_s=0.4 K=[0-9]+ T=10 nb=vertex recompute=yes/ {
        match($3, /K=[0-9]+/); print substr($3, RSTART + 2, RLENGTH - 2), $4 }' "$grid" | sort -g > "$pd/$p.k"
    awk -F, -v p="$p" '$1 == p && $2 == "Scheme II" && $3 ~ /^"sigma_s=0.4 lambda=[0-9.]+ T=10/ {
        match($3, /lambda=[0-9.]+/); print substr($3, RSTART + 7, RLENGTH - 7), $4 }' "$grid" | sort -g > "$pd/$p.lambda"
  done
  local what file xlabel extra
  for what in sigma k lambda; do
    case $what in
      sigma) file=choose_sigma_s; xlabel="sigma_s (Scheme I, K 10)"; extra="" ;;
      k) file=choose_k; xlabel="K, normal iterations (Scheme I, sigma_s 0.4)"; extra="set logscale x" ;;
      lambda) file=choose_lambda; xlabel="lambda (Scheme II, sigma_s 0.4)"; extra="set logscale x" ;;
    esac
    local plot=""
    for p in $pairs; do
      plot="$plot${plot:+, }'$pd/$p.$what' using 1:2 with linespoints lw 2 title '$p'"
    done
    gnuplot <<GP
set terminal png size 720,380 noenhanced
set output '$out/$file.png'
$extra
set xlabel '$xlabel'
set ylabel 'E_v / mean edge length'
set logscale y
set grid
set key outside right
plot $plot
GP
  done
}
plots
[ "${PLOTS_ONLY:-0}" = 1 ] && exit 0

side="--up=+Y --camera-azimuth-angle=-50 --camera-elevation-angle=30"
figure fandisk_gd-0.7 "$data/noisy/fandisk_gd-0.7.obj" "$side" \
  plain "--guidance none" guided "--guidance patch"
render "$data/clean/fandisk.obj" fandisk_clean $side
figure fandisk_gd-0.3 "$data/noisy/fandisk_gd-0.3.obj" "$side" defaults ""
figure block_gd-0.4 "$data/noisy/block_gd-0.4.obj" "--up=+Z --camera-azimuth-angle=30 --camera-elevation-angle=35" \
  plain "--guidance none" defaults ""
figure twelve_gd-0.5-impulsive "$data/noisy/twelve_gd-0.5-impulsive.obj" "--camera-azimuth-angle=30 --camera-elevation-angle=25" \
  defaults ""
figure bunny_gd-0.2 "$data/noisy/bunny_gd-0.2.obj" "--camera-azimuth-angle=20" defaults ""
figure julius_gd-0.2 "$data/noisy/julius_gd-0.2.obj" "--camera-azimuth-angle=20" defaults ""
figure bunny-scan "$data/raw/bunny-scan-bun000.obj" "--camera-azimuth-angle=0" defaults ""
# The fold-over repair: the plain filter on fandisk_gd-0.7 without and with it, folded faces in
# red (--mark-folded), closer and larger.
for variant in "kept --keep-fold-overs" "repaired "; do
  read -r label options <<< "$variant"
  echo "== fandisk_gd-0.7 plain, $label: bilateral_denoise fandisk_gd-0.7.obj OUT.ply --guidance none --mark-folded $options" >> "$log"
  # shellcheck disable=SC2086
  "$cli" "$data/noisy/fandisk_gd-0.7.obj" "$work/folds-$label.ply" --guidance none --mark-folded $options >> "$log"
  xvfb-run -a f3d "$work/folds-$label.ply" --output="$out/folds_$label.png" --resolution=480,360 \
    --bg-color=1,1,1 $side --camera-view-angle=18 --scalars=RGBA --cells --comp=-2 > /dev/null 2>&1
done
figure shipped "$root/examples/data/fandisk_noisy.off" "$side" defaults ""
figure lblock "$root/examples/data/lblock_noisy.off" "--camera-azimuth-angle=40 --camera-elevation-angle=30" \
  plain "--guidance none" defaults ""

ls -l "$out"/*.png | awk '{ s += $5; n++; if($5 > m) m = $5 } END { printf "%d figures, %.0f kB in all, the largest %.0f kB\n", n, s / 1024, m / 1024 }'
