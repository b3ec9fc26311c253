#!/bin/bash
# A sweep with GNU parallel: one shard per job slot, on this host or on
# several (--sshloginfile; each host needs intgrl and the listing at the same
# path, and --transferfile/--return copy the files where they do not share
# a file system). Then the shards are merged.
#
#   examples/cluster/parallel_sweep.sh 8                 # 8 shards here
#   HOSTS=hosts.txt examples/cluster/parallel_sweep.sh 16
set -euo pipefail
SHARDS=${1:-4}
INTGRL=${INTGRL:-intgrl}
OUT=${OUT:-results}
LISTING=${LISTING:-examples/thesis/appendix_a_pd_step.csmp}
SWEEP_OPTIONS=${SWEEP_OPTIONS:---list MU=0.1,0.2,0.3 --grid K1=2:40:39 --metric MAXE=max(abs(THE))}
mkdir -p "$OUT"
hosts=()
if [ -n "${HOSTS:-}" ]; then hosts=(--sshloginfile "$HOSTS" --workdir . --return "$OUT/shard-{}.csv" --cleanup); fi
# One thread per shard: parallel runs as many shards at once as there are cores.
seq 1 "$SHARDS" | parallel --halt now,fail=1 "${hosts[@]}" \
  "$INTGRL sweep $LISTING $SWEEP_OPTIONS -j 1 --quiet --resume --shard {}/$SHARDS --out $OUT/shard-{}.csv"
"$INTGRL" merge --out "$OUT/all.csv" "$OUT"/shard-*.csv
