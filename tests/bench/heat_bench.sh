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
# table quotes medians of CPU time (user + system) and of peak RSS.
# Three figures per row:
# - cold: intgrl with --no-cache, so every run compiles, as the first run
#   of a listing does; the whole process against the whole process.
# - warm: intgrl with a code cache filled before the first repetition, as
#   every later run of the same listing finds it.
# - per step: (whole run - short run) / (steps - short run's steps) for
#   each program, the short run being one DELT (RK5) or one DELMAX (BDF):
#   the time per step per cell without the costs a run pays once (process,
#   libraries, LLVM's compile, the setup of the model).
# Both programs run pinned to one CPU (--pin, default 0; --pin none to let
# the scheduler choose): the two vCPUs of the machines we measure on run
# subnormal arithmetic at different speeds, and the 10-cell run is in the
# subnormal range for most of its steps.
#
# Builds nothing: configure with -DINTGRL_BUILD_BENCHMARKS=ON and build.
# Usage: tests/bench/heat_bench.sh [BUILD_DIR] [--repetitions N] [--sizes "10 100"]
#                                  [--tier auto|jit|interp] [--methods "rk5 bdf"] [--pin CPU|none]
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=build-perf
reps=3
sizes="10 100 1000 10000 100000"
tier=auto
methods="rk5 bdf"
pin=0
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) reps=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --tier) tier=$2; shift 2 ;;
    --methods) methods=$2; shift 2 ;;
    --pin) pin=$2; shift 2 ;;
    -h|--help) sed -n '2,29p' "$0"; exit 0 ;;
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
pinned=()
if [ "$pin" != none ]; then
  command -v taskset > /dev/null || { echo "heat_bench.sh: taskset is missing (util-linux); use --pin none" >&2; exit 69; }
  pinned=(taskset -c "$pin")
fi
# The warm runs' code cache, filled by the first warm run of each listing
# (which is not timed).
cache="$work/cache"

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
  CPU_TIME_STDOUT="$work/out" CPU_TIME_STDERR="$work/err" "$root/tests/bench/cpu_time.py" "$work/t" "${pinned[@]}" "$@" || {
    echo "heat_bench.sh: failed: $*" >&2; sed -n '1,5p' "$work/err" >&2; echo "fail fail" >> "$into"; return 0; }
  cat "$work/t" >> "$into"
  # intgrl --stats: LLVM's compile time, when it compiled.
  local ms
  ms=$(sed -n 's/.*compiled in \([0-9.]*\) ms.*/\1/p' "$work/err" | tail -1)
  [ -n "$ms" ] && echo "$ms" >> "$into.compile"
  return 0
}

# Sets cmd to intgrl's RK5 run of listing $1 to FINTIM $2 with DELT $3.
rk5_command() {
  cmd=("$intgrl" run "$1" --tier "$tier" --quiet --stats --set DELT="$3" --set FINTIM="$2" --set PRDEL="$2")
}
# Sets cmd to intgrl's CVODE BDF run of listing $1 to FINTIM $2.
bdf_command() {
  cmd=("$intgrl" run "$1" --tier "$tier" --quiet --stats --method CVODE --set RELERR=1e-6 --set ABSERR=1e-9
       --set DELMAX=$bdf_delmax --set FINTIM="$2" --set PRDEL="$2")
}
cvode_steps() { sed -n 's/^CVODE: steps \([0-9]*\).*/\1/p' "$work/err"; }
hand_steps() { sed -n 's/.* steps \([0-9]*\) .*/\1/p' "$work/out"; }

# The warm run of cmd into $1: the first one for a listing fills the cache
# and is not timed.
timed_warm() {
  local into=$1 key=$2
  [ -e "$work/warmed_$key" ] || { env XDG_CACHE_HOME="$cache" "${cmd[@]}" > /dev/null 2>&1; touch "$work/warmed_$key"; }
  timed "$into" env XDG_CACHE_HOME="$cache" "${cmd[@]}"
}

# One repetition of method $1 at $2 cells (listing $3): cold, warm, short,
# and the hand-written program's whole and short runs, into
# $work/<what>_<method>_<cells>, with the step counts beside them.
run_method() {
  local m=$1 n=$2 listing=$3 k="$1_$2"
  if [ "$m" = rk5 ]; then
    local delt fintim steps
    delt=$(delt_of "$n"); steps=$(steps_for "$n" 10000000); fintim=$(times_of "$delt" "$steps")
    rk5_command "$listing" "$fintim" "$delt"
    timed "$work/intgrl_$k" "${cmd[@]}" --no-cache
    timed_warm "$work/warm_$k" "$k"
    rk5_command "$listing" "$delt" "$delt"
    timed "$work/short_$k" "${cmd[@]}" --no-cache
    timed "$work/hand_$k" "$reference" "$n" rk5 "$fintim" "$delt"
    timed "$work/hand_short_$k" "$reference" "$n" rk5 "$delt" "$delt"
    echo "$steps" > "$work/steps_$k"; echo "$steps" > "$work/hand_steps_$k"
    echo 1 > "$work/short_steps_$k"; echo 1 > "$work/hand_short_steps_$k"
  else
    local fintim
    fintim=$(times_of "$bdf_delmax" "$(steps_for "$n" 5000000)")
    bdf_command "$listing" "$fintim"
    timed "$work/intgrl_$k" "${cmd[@]}" --no-cache
    cvode_steps > "$work/steps_$k"
    timed_warm "$work/warm_$k" "$k"
    bdf_command "$listing" "$bdf_delmax"
    timed "$work/short_$k" "${cmd[@]}" --no-cache
    cvode_steps > "$work/short_steps_$k"
    timed "$work/hand_$k" "$reference" "$n" bdf "$fintim" 1e-6 1e-9 "$bdf_delmax"
    hand_steps > "$work/hand_steps_$k"
    timed "$work/hand_short_$k" "$reference" "$n" bdf "$bdf_delmax" 1e-6 1e-9 "$bdf_delmax"
    hand_steps > "$work/hand_short_steps_$k"
  fi
}

for ((r = 0; r < reps; ++r)); do
  for n in $sizes; do
    listing=$(listing_of "$n")
    for m in $methods; do run_method "$m" "$n" "$listing"; done
  done
done

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else print v[int((NR + 1) / 2)] }'; }

echo "| method | N | steps | intgrl cold (CPU s) | intgrl warm (CPU s) | hand-written (CPU s) | cold ratio | warm ratio | intgrl ns/step/cell | hand ns/step/cell | per-step ratio | LLVM compile | intgrl peak RSS | hand peak RSS |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
# A file's median CPU time (column 1) or peak RSS (column 2).
median_of() { if [ -f "$1" ]; then cut -d' ' -f"$2" "$1" | grep -v fail | median; else echo -; fi; }
for m in $methods; do
  for n in $sizes; do
    k="${m}_$n"
    compile=$( [ -f "$work/intgrl_$k.compile" ] && median < "$work/intgrl_$k.compile" || echo -)
    python3 - "$m" "$n" "$(median_of "$work/intgrl_$k" 1)" "$(median_of "$work/warm_$k" 1)" \
      "$(median_of "$work/short_$k" 1)" "$(median_of "$work/hand_$k" 1)" "$(median_of "$work/hand_short_$k" 1)" \
      "$(cat "$work/steps_$k" 2>/dev/null)" "$(cat "$work/short_steps_$k" 2>/dev/null)" \
      "$(cat "$work/hand_steps_$k" 2>/dev/null)" "$(cat "$work/hand_short_steps_$k" 2>/dev/null)" \
      "$compile" "$(median_of "$work/intgrl_$k" 2)" "$(median_of "$work/hand_$k" 2)" <<'EOF'
import sys
m, n, cold, warm, short, hand, hand_short, steps, short_steps, hand_steps, hand_short_steps, compile_ms, rss, hand_rss = sys.argv[1:]
def num(x):
    try: return float(x)
    except ValueError: return None
n = int(n)
cold, warm, short, hand, hand_short = map(num, (cold, warm, short, hand, hand_short))
steps, short_steps, hand_steps, hand_short_steps = map(num, (steps, short_steps, hand_steps, hand_short_steps))
ratio = lambda a, b: f"{a / b:.2f}x" if a and b else "-"
# Time per step per cell without what a run pays once: the whole run less
# the short run, over the steps between them.
def per_step(whole, once, k, k_once):
    if None in (whole, once, k, k_once) or k <= k_once: return None
    return (whole - once) / ((k - k_once) * n) * 1e9
mine_per = per_step(cold, short, steps, short_steps)
hand_per = per_step(hand, hand_short, hand_steps, hand_short_steps)
text = lambda x: "-" if x is None else f"{x:.1f}"
seconds = lambda x: "failed" if x is None else f"{x:.3f}"
steps_text = f"{int(steps)}" if steps else "-"
if hand_steps and steps and hand_steps != steps: steps_text += f" (hand {int(hand_steps)})"
mb = lambda k: f"{float(k) / 1024:.0f} MB" if num(k) else "-"
c = f"{float(compile_ms):.0f} ms" if num(compile_ms) else "-"
print(f"| {m} | {n:,} | {steps_text} | {seconds(cold)} | {seconds(warm)} | {seconds(hand)} | {ratio(cold, hand)} "
      f"| {ratio(warm, hand)} | {text(mine_per)} | {text(hand_per)} | {ratio(mine_per, hand_per)} | {c} | {mb(rss)} "
      f"| {mb(hand_rss)} |")
EOF
  done
done
