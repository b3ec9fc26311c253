#!/usr/bin/env bash
# The large-model benchmark (docs/performance.md, "Large models"): the 1-D
# heat equation of examples/heat/heat.csmp with NC = 10 ... 100,000 cells,
# run by intgrl and by the same model written by hand in C++
# (tests/bench/heat_reference.cpp, g++ -O2 or the build's flags), explicit
# (RK5, DELT = 0.25*dx^2, stable: the largest eigenvalue times DELT is 1)
# and implicit (CVODE BDF with the band solver, RELERR 1E-6, ABSERR 1E-9,
# DELMAX 1E-5, so that the number of steps is set by FINTIM). Each run
# makes about 1E7 (RK5) or 5E6 (BDF) cell-steps, at least 20 steps. All rows come from this one run: per repetition every
# N and both programs are run one after another (interleaved), and the
# table quotes medians of CPU time (user + system) and of peak RSS. intgrl
# runs with --no-cache: every run compiles, as the first run of a listing does.
#
# Builds nothing: configure with -DINTGRL_BUILD_BENCHMARKS=ON and build.
# Usage: tests/bench/heat_bench.sh [BUILD_DIR] [--repetitions N] [--sizes "10 100"]
#                                  [--tier auto|jit|interp] [--methods "rk5 bdf"]
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=build-perf
reps=3
sizes="10 100 1000 10000 100000"
tier=auto
methods="rk5 bdf"
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) reps=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --tier) tier=$2; shift 2 ;;
    --methods) methods=$2; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) build=$1; shift ;;
  esac
done
case "$build" in /*) ;; *) build="$root/$build" ;; esac
intgrl="$build/intgrl"
reference="$build/tests/bench/heat_reference"
for f in "$intgrl" "$reference"; do
  [ -x "$f" ] || { echo "heat_bench.sh: $f is missing; build with -DINTGRL_BUILD_BENCHMARKS=ON" >&2; exit 66; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# About 1E7 cell-steps per explicit run (at least 20 steps), so that each
# run takes a similar time whatever N.
steps_for() { local s=$(($2 / $1)); [ $s -lt 20 ] && s=20; echo $s; }
bdf_delmax=1e-5
delt_of() { python3 -c "print(repr(0.25 * (1.0 / ($1 + 1)) ** 2))"; }
times_of() { python3 -c "print(repr($1 * $2))"; }

listing_of() {
  local n=$1 out="$work/heat$1.csmp"
  sed -e "s/PARAM NC=100/PARAM NC=$n/" -e "s/INTGRL(UIC,UDOT,100)/INTGRL(UIC,UDOT,$n)/" \
    "$root/examples/heat/heat.csmp" > "$out"
  echo "$out"
}

# Runs a command; appends "cpu_seconds peak_kb" to $1.
timed() {
  local into=$1; shift
  CPU_TIME_STDOUT="$work/out" CPU_TIME_STDERR="$work/err" "$root/tests/bench/cpu_time.py" "$work/t" "$@" || {
    echo "heat_bench.sh: failed: $*" >&2; sed -n '1,5p' "$work/err" >&2; echo "fail fail" >> "$into"; return 0; }
  cat "$work/t" >> "$into"
  # intgrl --stats: LLVM's compile time, when it compiled.
  local ms
  ms=$(sed -n 's/.*compiled in \([0-9.]*\) ms.*/\1/p' "$work/err" | tail -1)
  [ -n "$ms" ] && echo "$ms" >> "$into.compile"
  return 0
}

for ((r = 0; r < reps; ++r)); do
  for n in $sizes; do
    listing=$(listing_of "$n")
    for m in $methods; do
      if [ "$m" = rk5 ]; then
        delt=$(delt_of "$n"); steps=$(steps_for "$n" 10000000); fintim=$(times_of "$delt" "$steps")
        timed "$work/intgrl_${m}_$n" "$intgrl" run "$listing" --tier "$tier" --no-cache --quiet --stats \
          --set DELT="$delt" --set FINTIM="$fintim" --set PRDEL="$fintim"
        timed "$work/hand_${m}_$n" "$reference" "$n" rk5 "$fintim" "$delt"
        echo "$steps" > "$work/steps_${m}_$n"
      else
        fintim=$(times_of "$bdf_delmax" "$(steps_for "$n" 5000000)")
        timed "$work/intgrl_${m}_$n" "$intgrl" run "$listing" --tier "$tier" --no-cache --quiet --stats --method CVODE \
          --set RELERR=1e-6 --set ABSERR=1e-9 --set DELMAX=$bdf_delmax --set FINTIM="$fintim" --set PRDEL="$fintim"
        sed -n 's/^CVODE: steps \([0-9]*\).*/\1/p' "$work/err" > "$work/steps_${m}_$n"
        timed "$work/hand_${m}_$n" "$reference" "$n" bdf "$fintim" 1e-6 1e-9 "$bdf_delmax"
        sed -n 's/.* steps \([0-9]*\) .*/\1/p' "$work/out" > "$work/hand_steps_${m}_$n"
      fi
    done
  done
done

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else print v[int((NR + 1) / 2)] }'; }

echo "| method | N | steps | intgrl (CPU s) | hand-written (CPU s) | ratio | intgrl ns/step/cell | hand ns/step/cell | LLVM compile | intgrl peak RSS | hand peak RSS |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for m in $methods; do
  for n in $sizes; do
    mine=$(cut -d' ' -f1 "$work/intgrl_${m}_$n" | grep -v fail | median)
    hand=$(cut -d' ' -f1 "$work/hand_${m}_$n" | grep -v fail | median)
    rss=$(cut -d' ' -f2 "$work/intgrl_${m}_$n" | grep -v fail | median)
    hand_rss=$(cut -d' ' -f2 "$work/hand_${m}_$n" | grep -v fail | median)
    compile=$( [ -f "$work/intgrl_${m}_$n.compile" ] && median < "$work/intgrl_${m}_$n.compile" || echo -)
    steps=$(cat "$work/steps_${m}_$n" 2>/dev/null || echo -)
    hand_steps=$(cat "$work/hand_steps_${m}_$n" 2>/dev/null || echo "$steps")
    python3 - "$m" "$n" "$steps" "$hand_steps" "$mine" "$hand" "$compile" "$rss" "$hand_rss" <<'EOF'
import sys
m, n, steps, hand_steps, mine, hand, compile_ms, rss, hand_rss = sys.argv[1:]
def num(x):
    try: return float(x)
    except ValueError: return None
n = int(n); s = num(steps); hs = num(hand_steps); a = num(mine); b = num(hand)
ratio = f"{a / b:.2f}x" if a and b else "-"
per = lambda t, k: f"{t / (k * n) * 1e9:.1f}" if t is not None and k else "-"
steps_text = f"{int(s)}" if s else "-"
if hs and s and hs != s: steps_text += f" (hand {int(hs)})"
mb = lambda k: f"{float(k) / 1024:.0f} MB" if num(k) else "-"
c = f"{float(compile_ms):.0f} ms" if num(compile_ms) else "-"
print(f"| {m} | {n:,} | {steps_text} | {a if a is not None else 'failed'} | {b if b is not None else '-'} | {ratio} "
      f"| {per(a, s)} | {per(b, hs)} | {c} | {mb(rss)} | {mb(hand_rss)} |")
EOF
  done
done
