#!/usr/bin/env bash
# A real single-node Slurm, started from Debian's packages (slurmctld slurmd
# slurm-client munge) in a scratch folder, running a 4-shard sweep and a
# 4-shard fuzz campaign through sbatch: one array task of each is cancelled
# midway (scancel JOBID_K), the merge job refuses the incomplete set, the
# missing shard is resubmitted as the merge asks, and the merged reports
# must equal the single-machine ones. Stops the daemons it started (by PID).
# Skipped, saying why, only where the daemons cannot start.
# Usage: scripts/test-slurm.sh BUILD_DIR
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$here/build-test}" && pwd)
lblcheck=$build/cli/lblcheck
slow=$build/tests/estimators/broken/slow_fix.so

skip() { echo "SKIP slurm test: $*"; exit 0; }
fail() { echo "FAIL slurm test: $*"; exit 1; }
[[ $(id -u) -eq 0 ]] || skip "needs root (slurmd runs jobs as their user; SlurmUser=root)"
for d in slurmctld slurmd sbatch squeue scancel munged mungekey python3; do
  command -v $d >/dev/null || skip "$d is not installed (scripts/install-deps.sh --tests)"
done
[[ -x $lblcheck && -f $slow ]] || fail "build $build first (lblcheck, slow_fix.so)"

scratch=$(mktemp -d /tmp/lblcheck-slurm.XXXXXX)
host=$(hostname)
pids=()
stop_daemons() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
}
trap 'stop_daemons; [[ ${keep:-0} == 1 ]] || rm -rf "$scratch"' EXIT

mkdir -p "$scratch"/{munge,state,spool,etc,log}
chmod 700 "$scratch/munge"
mungekey -c -k "$scratch/munge/munge.key" >/dev/null 2>&1 || skip "mungekey -c failed"
munged --force --key-file="$scratch/munge/munge.key" --socket="$scratch/munge/munge.socket" \
  --pid-file="$scratch/munge/munged.pid" --log-file="$scratch/log/munged.log" \
  --seed-file="$scratch/munge/munge.seed" || skip "munged does not start here"
for _ in $(seq 50); do [[ -s $scratch/munge/munged.pid ]] && break; sleep 0.1; done
pids+=("$(cat "$scratch/munge/munged.pid")")

# Ports away from a system Slurm's defaults (6817/6818).
port=$(( 20000 + RANDOM % 20000 ))
cat > "$scratch/etc/slurm.conf" <<CONF
ClusterName=lblcheck
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$scratch/munge/munge.socket
SlurmctldPort=$port
SlurmdPort=$(( port + 1 ))
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$scratch/etc/slurm.conf
slurmctld -i || skip "slurmctld does not start here (log: $(tail -3 "$scratch/log/slurmctld.log" 2>/dev/null))"
for _ in $(seq 50); do [[ -s $scratch/slurmctld.pid ]] && break; sleep 0.1; done
[[ -s $scratch/slurmctld.pid ]] && pids+=("$(cat "$scratch/slurmctld.pid")")
slurmd || skip "slurmd does not start here (log: $(tail -3 "$scratch/log/slurmd.log" 2>/dev/null))"
for _ in $(seq 50); do [[ -s $scratch/slurmd.pid ]] && break; sleep 0.1; done
[[ -s $scratch/slurmd.pid ]] && pids+=("$(cat "$scratch/slurmd.pid")")
up=0
for _ in $(seq 150); do
  if sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then up=1; break; fi
  sleep 0.2
done
[[ $up == 1 ]] || skip "the node did not come up (slurmd log: $(tail -3 "$scratch/log/slurmd.log"))"
echo "slurm: single node $host up (daemons ${pids[*]})"

# Cancels array task K of the job array once it runs (or at once if it is still pending).
cancel_task_midway() {
  local job=$1 k=$2
  for _ in $(seq 200); do
    st=$(squeue -h -j "${job}_$k" -o %T 2>/dev/null)
    [[ $st == RUNNING ]] && break
    sleep 0.05
  done
  sleep 0.3
  scancel "${job}_$k" && echo "slurm: cancelled ${job}_$k (was ${st:-gone})"
}
wait_run_jobs() {  # until no job of the run's name is queued
  local name=$1
  for _ in $(seq 1800); do
    [[ -z $(squeue -h -n "$name" -o %i 2>/dev/null) ]] && return 0
    sleep 0.2
  done
  fail "jobs of $name still queued after 6 minutes"
}
# Runs one sharded kind through sbatch with task 2 cancelled, resubmits
# what the merge asks for, and waits for the final merge.
run_through_slurm() {
  local kind=$1 dir=$2; shift 2
  # --wait in the background: it must return once the run's jobs have
  # ended, with the merge's exit (2: the set is incomplete).
  "$lblcheck" slurm "$kind" --shards 4 --wait -o "$dir" "$@" > "$dir.submit.log" 2>&1 &
  local waiter=$! job=""
  for _ in $(seq 100); do
    job=$(sed -n 's/submitted: job array \([0-9]*\).*/\1/p' "$dir.submit.log")
    [[ -n $job ]] && break
    sleep 0.1
  done
  [[ -n $job ]] || fail "submit: $(cat "$dir.submit.log")"
  cat "$dir.submit.log"
  cancel_task_midway "$job" 2
  wait "$waiter"
  local waited=$?
  name=lblcheck-$kind-$(cat "$dir/slurm/token")
  [[ -z $(squeue -h -n "$name" -o %i) ]] || fail "--wait returned while jobs of the run were queued"
  state=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['state'])" "$dir/report/merge.json")
  if [[ $state == incomplete ]]; then
    missing=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['missing_array'])" "$dir/report/merge.json")
    [[ $missing == 2 ]] || fail "$kind: the merge names shards '$missing' missing, not 2"
    [[ $waited == 2 ]] || fail "$kind: --wait exited $waited, not the refusing merge's 2"
    grep -q "sbatch --parsable --array=2" "$dir"/slurm/merge-*.log || fail "$kind: the merge job does not say what to resubmit"
    jid=$(sbatch --parsable --array="$missing" "$dir/slurm/shard.sbatch") || fail "resubmit"
    sbatch --parsable --dependency=afterany:"$jid" "$dir/slurm/merge.sbatch" >/dev/null || fail "resubmit merge"
    echo "slurm: $kind: resubmitted shard $missing as job $jid, then the merge"
    wait_run_jobs "$name"
  else
    echo "slurm: $kind: task 2 had finished before the cancel reached it (state $state)"
  fi
  [[ $(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['state'])" "$dir/report/merge.json") == complete ]] \
    || fail "$kind: the final merge is not complete: $(cat "$dir/report/merge.json")"
}

start=$(date +%s)
sweep_args=(--estimator "$slow" --spacing-m 10 --refine-levels 1 --threads 1)
"$lblcheck" sweep "${sweep_args[@]}" -o "$scratch/single-sweep" >/dev/null
run_through_slurm sweep "$scratch/sweep" "${sweep_args[@]}"
for f in cells.csv regions.json; do
  cmp -s "$scratch/single-sweep/$f" "$scratch/sweep/report/$f" || fail "sweep: merged $f differs"
done
python3 - "$scratch/single-sweep/summary.json" "$scratch/sweep/report/summary.json" <<'PY' || fail "sweep: summary.json differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for s in (a, b):
    s.pop("resources"); s.pop("resource_failure_found")
    # What names the run, not its results: the merge is another command.
    for run_field in ("lblcheck_version", "command_line", "date_utc"):
        s["provenance"].pop(run_field)
sys.exit(0 if a == b else 1)
PY
echo "slurm: sweep through sbatch (task cancelled, resubmitted) = single-machine sweep"

fuzz_args=(--estimator "$slow" --properties exact,outlier --max-cases 40 --seed 5)
"$lblcheck" fuzz "${fuzz_args[@]}" -o "$scratch/single-fuzz" >/dev/null
run_through_slurm fuzz "$scratch/fuzz" "${fuzz_args[@]}"
python3 - "$scratch/single-fuzz/summary.json" "$scratch/fuzz/report/summary.json" <<'PY' || fail "fuzz: findings differ"
import json, sys
def findings(p):
    s = json.load(open(p))
    return (s["cases"], s["properties"], [(f["signature"], f["case"], f["detail"]) for f in s["failures"]])
a, b = (findings(p) for p in sys.argv[1:])
sys.exit(0 if a == b else 1)
PY
echo "slurm: fuzz campaign through sbatch (task cancelled, resubmitted) = single-machine campaign"
echo "PASS slurm test in $(( $(date +%s) - start )) s"
