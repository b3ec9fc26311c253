#!/usr/bin/env bash
# Peak memory of a 100,000-run sweep (issue 16's target: under 100 MB):
# Appendix A PD over a 1,000 x 100 MU x K1 grid, short runs (FINTIM =
# 0.01, so the sweep is about the runs' bookkeeping, not their steps), one
# metric, the results table to a file. Prints the peak RSS and the time.
# Usage: tests/bench/sweep_memory.sh [BUILD_DIR] [RUNS_PER_AXIS_MU]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-build-perf}
mu_count=${2:-1000}
case "$build" in /*) ;; *) build="$root/$build" ;; esac
[ -x "$build/intgrl" ] || { echo "sweep_memory.sh: $build/intgrl is missing" >&2; exit 66; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/time -f "%M %e %U %S" -o "$work/t" "$build/intgrl" sweep "$root/examples/thesis/appendix_a_pd_step.csmp" \
  --grid MU=0.01:0.3:"$mu_count" --grid K1=2:40:100 --set FINTIM=0.01 \
  --metric 'ESS=final(THE)' --out "$work/sweep.csv" --quiet
read -r rss wall user sys < "$work/t"
runs=$(($(wc -l < "$work/sweep.csv") - 1))
echo "runs $runs, peak RSS $((rss / 1024)) MB (target < 100 MB), wall $wall s, CPU $(awk "BEGIN{print $user + $sys}") s"
