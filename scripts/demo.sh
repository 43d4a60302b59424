#!/usr/bin/env bash
# The main job: the pursuit scenario (scenes/pursuit.yaml, the paper's section VI) into
# OUT/pursuit/: timeseries.csv, events.csv, summary.json, scene.resolved.yaml, the plots and
# the paper's figures 13 and 14 (fig13_xy.png, fig14_azimuth.png, fig_elevation.png,
# fig_pointing_error.png).
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-out}
mkdir -p "$OUT"
"$BUILD/bin/scansim" run scenes/pursuit.yaml --out "$OUT/pursuit"
echo "demo: results in $OUT/pursuit/ ($(cd "$OUT/pursuit" && ls | tr '\n' ' '))"
