#!/usr/bin/env bash
# A one-node Slurm for real (Debian's slurm-wlm 22.05 and munge), started here and stopped by PID. Runs the
# job array of docs/cluster.md for bench/quick.yaml as two tasks and its merge job, then the same script as
# one task that its time limit stops mid-run, and its resubmission; both results must be byte-identical to
# one process running everything. Usage: test_slurm.sh SOURCE_DIR PLGA_BENCH
set -euo pipefail
src=$(cd "$1" && pwd)
plga=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
for tool in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" >/dev/null || { echo "test_slurm: $tool is missing (scripts/test.sh installs slurm-wlm and munge)" >&2; exit 1; }
done
[ "$(id -u)" -eq 0 ] || { echo "test_slurm: slurmd needs root" >&2; exit 1; }

T=$(mktemp -d /tmp/plga-slurm.XXXXXX)
node=$(hostname -s)
port=$((20000 + $$ % 20000))
export SLURM_CONF=$T/slurm.conf

stop() {
  local status=$?
  for pidfile in "$T"/slurmd.pid "$T"/slurmctld.pid "$T"/munged.pid; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  sleep 1
  if [ $status -ne 0 ]; then
    echo "test_slurm: failed; logs:" >&2
    tail -n 20 "$T"/*.log "$T"/*.out 2>/dev/null >&2 || true
  fi
  rm -rf "$T"
  exit $status
}
trap stop EXIT

# munge: its own key and socket, so it touches nothing of the machine's
dd if=/dev/urandom of="$T/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge.key"
munged --force --socket="$T/munge.sock" --key-file="$T/munge.key" --pid-file="$T/munged.pid" \
  --log-file="$T/munged.log" --seed-file="$T/munged.seed"

mkdir -p "$T/state" "$T/spool"
cat >"$SLURM_CONF" <<EOF
ClusterName=plgatest
SlurmctldHost=$node
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge.sock
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
KillWait=30
MinJobAge=600
NodeName=$node CPUs=2 RealMemory=2000 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -i
slurmd
for _ in $(seq 60); do
  [ "$(sinfo -h -o %T 2>/dev/null)" = idle ] && break
  sleep 1
done
[ "$(sinfo -h -o %T)" = idle ] || { echo "test_slurm: the node did not come up" >&2; exit 1; }
echo "test_slurm: one-node Slurm $(sinfo -V | cut -d' ' -f2) up on $node"

# the documented script, pointed at bench/quick.yaml, this build and this test's directory
script=$(awk '/^## Slurm job array/{on=1} on && /^```sh/{if (!done) {grab=1; next}} grab && /^```/{exit} grab{print}' "$src/docs/cluster.md")
grep -q '^exec build/src/cli/plga-bench run' <<<"$script" || { echo "test_slurm: docs/cluster.md's script does not exec plga-bench" >&2; exit 1; }
adapt() {
  sed -e "s#bench/paper.yaml#bench/quick.yaml#; s#build/src/cli/plga-bench#$plga#g; s#results/runs/#$T/$1/#g" \
      -e "s#--array=1-16#--array=1-2#; s#^shards=16#shards=$2#; s#--cpus-per-task=4#--cpus-per-task=1#; s#--mem=8G#--mem=500M#" \
      -e "s#--job-name=plga-paper#--job-name=plga-$1#"
}
adapt array 2 <<<"$script" >"$T/array.slurm"
adapt timed 1 <<<"$script" >"$T/timed.slurm"

# wait until job $1 has left the queue, at most $2 seconds
wait_job() {
  for _ in $(seq "$2"); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 1
  done
  echo "test_slurm: job $1 still queued after $2 s" >&2
  squeue >&2
  return 1
}
state() { scontrol show job "$1" | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' '; }
same() {  # the files a schedule must not change, report.md above its wall-time section
  for f in records.jsonl summary.csv stats.csv figures/success_generic.png figures/entropy.png; do
    cmp -s "$T/one/$f" "$1/$f" || { echo "test_slurm: $1/$f differs from one process's" >&2; exit 1; }
  done
  cmp -s <(sed '/^## Wall time per stage/,$d' "$T/one/report.md") <(sed '/^## Wall time per stage/,$d' "$1/report.md") ||
    { echo "test_slurm: $1/report.md differs from one process's" >&2; exit 1; }
}

cd "$src"
# the networks one process trains are kept for the array and the resubmission (the records are the same
# bytes whether an item trains or loads, which `same` checks); the timed task trains, to be stopped mid-run
export PLGA_POLICY_CACHE=$T/policies
"$plga" run bench/quick.yaml --out "$T/one" >"$T/one.log" 2>&1
items=$(grep -c '"id": ' "$T/one/experiment.json")

# the array of two tasks, and the merge job that waits for it
array=$(sbatch --parsable --output="$T/array-%a.out" "$T/array.slurm")
merge_job=$(sbatch --parsable --output="$T/merge.out" --dependency=afterok:"$array" \
  --wrap "$plga merge $T/array/paper-shards/* --out $T/array/paper")
wait_job "$array" 600
wait_job "$merge_job" 120
[ "$(state "$array")" = "JobState=COMPLETED " ] || { echo "test_slurm: array ended $(state "$array")" >&2; exit 1; }
[ "$(state "$merge_job")" = "JobState=COMPLETED " ] || { echo "test_slurm: merge job ended $(state "$merge_job")" >&2; exit 1; }
same "$T/array/paper"
echo "test_slurm: array of 2 tasks and its merge job: byte-identical to one process"

# one task whose time limit comes before its end: Slurm's SIGTERM (--signal=B:TERM@120, 120 s before a
# 3-minute limit) reaches plga-bench through exec; it finishes the running item, keeps it and exits 130
timed=$(sbatch --parsable --output="$T/timed-%a.out" --array=1 --time=3 --export=ALL,PLGA_POLICY_CACHE= "$T/timed.slurm")
wait_job "$timed" 400
out="$T/timed/paper-shards/1"
kept=$(find "$out/items" -name '*.json' ! -name '*.timing.json' | wc -l)
scontrol show job "$timed" | grep -q 'ExitCode=130:0' || { echo "test_slurm: the timed task ended $(state "$timed") $(scontrol show job "$timed" | grep -o 'ExitCode=[0-9:]*')" >&2; exit 1; }
grep -q '^interrupted: ' "$T/timed-1.out" || { echo "test_slurm: the timed task did not report its stop" >&2; exit 1; }
[ "$kept" -ge 1 ] && [ "$kept" -lt "$items" ] || { echo "test_slurm: the timed task kept $kept of $items items" >&2; exit 1; }
[ ! -e "$out/report.md" ] || { echo "test_slurm: the stopped task wrote a report" >&2; exit 1; }
echo "test_slurm: the time limit stopped the task cleanly (exit 130) with $kept of $items items kept"

resubmitted=$(sbatch --parsable --output="$T/timed-%a.out" --array=1 "$T/timed.slurm")
wait_job "$resubmitted" 600
[ "$(state "$resubmitted")" = "JobState=COMPLETED " ] || { echo "test_slurm: the resubmission ended $(state "$resubmitted")" >&2; exit 1; }
grep -q "$kept already complete" "$T/timed-1.out" || { echo "test_slurm: the resubmission did not skip the kept items" >&2; exit 1; }
same "$out"
echo "test_slurm: the resubmission skipped $kept items and finished byte-identical to one process"
