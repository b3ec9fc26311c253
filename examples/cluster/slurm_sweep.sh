#!/bin/bash
# A sweep as a Slurm job array: N tasks, each running one interleaved shard
# (--shard K/N), then a merge job that starts when every task has ended
# successfully. Submit from the directory that holds the listing:
#
#   examples/cluster/slurm_sweep.sh 8          # 8 shards
#
# INTGRL (the binary), LISTING, SWEEP_OPTIONS (split into words at blanks)
# and OUT can be set in the environment; every shard must be given the same
# options, or merge refuses their files. CPUS sets the threads of each task.
# WAIT=--wait makes each sbatch return only when its jobs have ended
# (tests/cluster/slurm_test.sh uses it).
set -euo pipefail
SHARDS=${1:-4}
INTGRL=${INTGRL:-intgrl}
OUT=${OUT:-results}
LISTING=${LISTING:-examples/thesis/appendix_a_pd_step.csmp}
SWEEP_OPTIONS=${SWEEP_OPTIONS:---list MU=0.1,0.2,0.3 --grid K1=2:40:39 --metric MAXE=max(abs(THE))}
mkdir -p "$OUT"

# The task's script, with every word quoted for the shell (metrics have
# parentheses).
read -ra words <<< "$SWEEP_OPTIONS"
cat > "$OUT/shard.sh" << SCRIPT
#!/bin/bash
# One shard of the sweep; --resume: a requeued task goes on from its rows.
exec $(printf '%q ' "$INTGRL" sweep "$LISTING" "${words[@]}") -j "\${SLURM_CPUS_PER_TASK:-1}" --quiet --resume \\
  --shard "\${SLURM_ARRAY_TASK_ID}/$SHARDS" --out "$OUT/shard-\${SLURM_ARRAY_TASK_ID}.csv"
SCRIPT
cat > "$OUT/merge.sh" << SCRIPT
#!/bin/bash
exec $(printf '%q ' "$INTGRL") merge --out "$OUT/all.csv" $(for k in $(seq 1 "$SHARDS"); do printf '%q ' "$OUT/shard-$k.csv"; done)
SCRIPT

array=$(sbatch --parsable ${WAIT:-} --array=1-"$SHARDS" --job-name=intgrl-sweep \
  --output="$OUT/shard-%a.log" --cpus-per-task="${CPUS:-1}" "$OUT/shard.sh")
array=${array%%;*}
# The merge runs only once every task of the array has succeeded.
merge=$(sbatch --parsable ${WAIT:-} --dependency=afterok:"$array" --job-name=intgrl-merge \
  --output="$OUT/merge.log" "$OUT/merge.sh")
echo "array $array ($SHARDS shards), merge job ${merge%%;*}: the merged table is $OUT/all.csv"
