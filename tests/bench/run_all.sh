#!/usr/bin/env bash
# Runs every benchmark of tests/bench and prints one table of ratios, all
# measured in this one run (docs/performance.md). Builds nothing: configure
# and build first, e.g.
#   cmake -S . -B build-perf -DCMAKE_BUILD_TYPE=Release -DINTGRL_BUILD_BENCHMARKS=ON
#   cmake --build build-perf -j2
# Usage: tests/bench/run_all.sh [BUILD_DIR] [--repetitions N] [--callgrind]
#   BUILD_DIR      default build-perf
#   --repetitions  how many times each measurement is taken (default 5);
#                  the table quotes medians
#   --callgrind    also count instructions of the two whole runs (FINTIM=1)
#                  with valgrind --tool=callgrind, which noise does not move
# Times are CPU times (user + system) unless marked wall: on a shared,
# noisy machine they move much less than wall-clock times.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=build-perf
reps=5
callgrind=0
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) reps=$2; shift 2 ;;
    --callgrind) callgrind=1; shift ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) build=$1; shift ;;
  esac
done
case "$build" in /*) ;; *) build="$root/$build" ;; esac

intgrl="$build/intgrl"
bench="$build/tests/bench/intgrl_bench"
reference="$build/tests/bench/reference_run"
for f in "$intgrl" "$bench" "$reference"; do
  [ -x "$f" ] || { echo "run_all.sh: $f is missing; build with -DINTGRL_BUILD_BENCHMARKS=ON" >&2; exit 66; }
done

listing="$root/examples/thesis/appendix_b_sine.csmp"
fintim=100
prdel=10
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 1. Per derivative evaluation and front end (Google Benchmark).
"$bench" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$work/bench.json" 2> "$work/bench.err"

# 2. Whole runs as processes, interleaved, each $reps times: intgrl with
# each --tier (auto is the default) and the hand-written program.
whole_intgrl=("$intgrl" run "$listing" --set FINTIM=$fintim --set PRDEL=$prdel --set OUTDEL=$prdel --quiet)
whole_reference=("$reference" $fintim $prdel)
# The code cache (docs/performance.md) is a private one, primed once, so
# that "jit, warm cache" loads every object and the others compile.
export XDG_CACHE_HOME="$work/cache"
"$intgrl" run "$listing" --set FINTIM=$prdel --set PRDEL=$prdel --set OUTDEL=$prdel --quiet --tier jit > /dev/null
declare -A config=([interp]="--tier interp" [jit]="--tier jit --no-cache" [jit_warm]="--tier jit"
                   [auto]="--tier auto --no-cache")
for ((i = 0; i < reps; ++i)); do
  for name in interp jit jit_warm auto; do
    # shellcheck disable=SC2086
    /usr/bin/time -f "%e %U %S" -o "$work/t" "${whole_intgrl[@]}" ${config[$name]} > /dev/null
    cat "$work/t" >> "$work/intgrl_$name.times"
  done
  /usr/bin/time -f "%e %U %S" -o "$work/t" "${whole_reference[@]}" > /dev/null
  cat "$work/t" >> "$work/reference.times"
done

# 3. Optionally, instruction counts of the whole runs to FINTIM = 1.
if [ "$callgrind" = 1 ]; then
  count() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >/dev/null |
      sed -n 's/.*Collected : *\([0-9]*\).*/\1/p'
  }
  count "$intgrl" run "$listing" --set FINTIM=1 --set PRDEL=1 --set OUTDEL=1 --quiet --tier interp > "$work/intgrl_interp.ir"
  count "$intgrl" run "$listing" --set FINTIM=1 --set PRDEL=1 --set OUTDEL=1 --quiet --tier jit > "$work/intgrl_jit.ir"
  count "$intgrl" run "$listing" --set FINTIM=10 --set PRDEL=1 --set OUTDEL=1 --quiet --tier jit > "$work/intgrl_jit10.ir"
  count "$reference" 10 1 > "$work/reference10.ir"
  count "$reference" 1 1 > "$work/reference.ir"
fi

python3 - "$work" "$reps" "$fintim" <<'PY'
import json, statistics, subprocess, sys, os
work, reps, fintim = sys.argv[1], int(sys.argv[2]), sys.argv[3]
bench = json.load(open(os.path.join(work, "bench.json")))
median = {}
for b in bench["benchmarks"]:
    if b.get("aggregate_name") == "median":
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        median[b["run_name"]] = (b["cpu_time"] * scale, b["real_time"] * scale)

def times(name):
    rows = [list(map(float, l.split())) for l in open(os.path.join(work, name))]
    return statistics.median(r[1] + r[2] for r in rows), statistics.median(r[0] for r in rows)

rows = []
def row(what, mine, ref, unit, target):
    ratio = f"{mine / ref:.2f}x" if ref else ""
    fmt = (lambda x: f"{x * 1e9:.1f} ns") if unit == "ns" else \
          (lambda x: f"{x * 1e3:.3f} ms") if unit == "ms" else \
          (lambda x: f"{x:.2f} s") if unit == "s" else (lambda x: f"{x / 1e6:.1f} M")
    rows.append((what, fmt(mine), fmt(ref) if ref else "", ratio, target))

ref_eval = median.get("BM_DerivativeReference", (None,))[0]
for tier, label in [("Raw", "compiled code, reference tier"), ("Threaded", "threaded dispatch only"),
                    ("Fused", "simplified + fused, no hoisting"), ("Optimized", "optimized interpreter"),
                    ("Evaluate", "optimized interpreter, via ModelState::Evaluate"),
                    ("Jit", "JIT (native code of the optimized stream)"),
                    ("JitEvaluate", "JIT, via ModelState::Evaluate")]:
    key = "BM_DerivativeIntgrl_" + tier
    if key in median:
        row(f"derivative evaluation: {label}", median[key][0], ref_eval, "ns",
            "<= 1.3x" if tier in ("Optimized", "Evaluate", "Jit", "JitEvaluate") else "")
cpu_r, wall_r = times("reference.times")
for name, label, target in [("interp", "--tier interp", "<= 1.3x"),
                            ("jit", "--tier jit, compiling (--no-cache)", "<= 1.1x"),
                            ("jit_warm", "--tier jit, warm code cache", "<= 1.05x"),
                            ("auto", "--tier auto (background compile, --no-cache)", "<= 1.1x")]:
    cpu_i, wall_i = times(f"intgrl_{name}.times")
    row(f"whole run FINTIM={fintim} {label} (CPU)", cpu_i, cpu_r, "s", target)
    row(f"whole run FINTIM={fintim} {label} (wall)", wall_i, wall_r, "s", "")
def ir(name):
    path = os.path.join(work, name)
    return float(open(path).read() or 0) if os.path.exists(path) else 0
for label, mine, ref in [("FINTIM=1 --tier interp", "intgrl_interp.ir", "reference.ir"),
                         ("FINTIM=1 --tier jit", "intgrl_jit.ir", "reference.ir"),
                         ("FINTIM=10 --tier jit", "intgrl_jit10.ir", "reference10.ir")]:
    if ir(mine) and ir(ref):
        row(f"whole run {label} (instructions, callgrind)", ir(mine), ir(ref), "M", "")
for name in sorted(k for k in median if k.startswith("BM_FrontEnd/")):
    row("front end: " + name.split("/", 1)[1], median[name][0], None, "ms", "<= 1 ms")
for name in sorted(k for k in median if k.startswith("BM_FrontEndJit/")):
    row("front end + JIT codegen: " + name.split("/", 1)[1], median[name][0], None, "ms", "")

w = [max(len(r[i]) for r in rows + [("measurement", "intgrl", "hand-written", "ratio", "target")]) for i in range(5)]
head = ("measurement", "intgrl", "hand-written", "ratio", "target")
print("| " + " | ".join(h.ljust(w[i]) for i, h in enumerate(head)) + " |")
print("| " + " | ".join("-" * w[i] for i in range(5)) + " |")
for r in rows:
    print("| " + " | ".join(c.ljust(w[i]) for i, c in enumerate(r)) + " |")
print(f"\nmedians of {reps} repetitions; CPU = user + system time")
PY
