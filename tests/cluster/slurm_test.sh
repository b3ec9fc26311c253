#!/bin/bash
# The Slurm test of intgrl sweep's distribution model (issue 15): a real
# single-node Slurm (Debian's slurm-wlm with munge) started under a temporary
# directory, examples/cluster/slurm_sweep.sh submitting a job array of 3
# shards and the dependent merge job with `sbatch --wait`, and the merged
# table compared byte for byte with the same sweep run in one process.
#
#   tests/cluster/slurm_test.sh BUILD/intgrl SOURCE_DIR
#
# Exit 0: passed; 1: failed; 77 (ctest's SKIP_RETURN_CODE): Slurm is not
# installed or its daemons cannot start on this machine, with the reason.
set -uo pipefail
INTGRL=$(realpath "$1")
SRC=$(realpath "$2")

skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

for tool in munged mungekey slurmctld slurmd sbatch sinfo; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (Debian packages slurm-wlm and munge; .ci/install-deps installs them)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd runs jobs as their users and must be started as root; this test is not root"

T=$(mktemp -d /tmp/intgrl-slurm-XXXXXX)
chmod 755 "$T"
stop_daemons() {
  for pidfile in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munge/munged.pid"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2> /dev/null
  done
  sleep 1
  rm -rf "$T"
}
trap stop_daemons EXIT

show_logs() {
  for log in "$T/munge/munged.log" "$T/slurmctld.log" "$T/slurmd.log"; do
    [ -f "$log" ] && { echo "--- $log"; tail -20 "$log"; }
  done
}

# munge: a fresh key, the daemon as the munge user with its socket here
# (the socket's folder must be open to all, the key's private).
mkdir -p "$T/munge/key"
mungekey --create --keyfile="$T/munge/key/munge.key" > /dev/null 2>&1 || skip "mungekey --create failed"
chown -R munge: "$T/munge" 2> /dev/null || skip "there is no munge user to run munged as"
chmod 755 "$T/munge"
chmod 700 "$T/munge/key"
chmod 600 "$T/munge/key/munge.key"
runuser -u munge -- munged --key-file="$T/munge/key/munge.key" --socket="$T/munge/munge.socket" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/munge/munged.log" --seed-file="$T/munge/munged.seed" \
  || { show_logs; skip "munged cannot start here"; }

# slurmctld and slurmd on this host, on ports of their own.
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
mkdir -p "$T/state" "$T/spool"
cat > "$T/slurm.conf" << CONF
ClusterName=intgrltest
SlurmctldHost=$host
SlurmUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
slurmctld -f "$SLURM_CONF" || { show_logs; skip "slurmctld cannot start here"; }
slurmd -f "$SLURM_CONF" || { show_logs; skip "slurmd cannot start here"; }
for _ in $(seq 1 60); do
  state=$(sinfo -h -N -o %t 2> /dev/null | head -1)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || { show_logs; skip "the Slurm node did not come up (state '${state:-none}')"; }
echo "slurm up: node $host idle"

# The sweep: Appendix A's PD step, max tracking error against K1 for three MU.
cd "$T"
listing="$SRC/examples/thesis/appendix_a_pd_step.csmp"
options="--list MU=0.1,0.2,0.3 --grid K1=5:30:6 --set FINTIM=0.3 --metric MAXE=max(abs(THE)) --metric EFINAL=final(THE)"
"$INTGRL" sweep "$listing" $options --quiet -j 1 --out "$T/unsharded.csv" || fail "the unsharded sweep failed"

WAIT=--wait INTGRL="$INTGRL" OUT="$T/results" LISTING="$listing" SWEEP_OPTIONS="$options" \
  timeout 300 "$SRC/examples/cluster/slurm_sweep.sh" 3 || { show_logs; cat "$T"/results/*.log; fail "the job array or the merge failed"; }

ls "$T/results"
cmp "$T/unsharded.csv" "$T/results/all.csv" || { diff "$T/unsharded.csv" "$T/results/all.csv" | head; fail "merged shards differ from the unsharded sweep"; }
rows=$(($(wc -l < "$T/results/all.csv") - 1))
[ "$rows" -eq 18 ] || fail "expected 18 rows, found $rows"
for k in 1 2 3; do
  [ -s "$T/results/shard-$k.csv" ] || fail "shard $k wrote nothing"
done
echo "PASS: 3 shards on Slurm merged into $rows rows, byte-identical to the unsharded sweep"
