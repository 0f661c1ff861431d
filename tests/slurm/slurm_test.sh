#!/bin/bash
# A real single-node Slurm (Debian's slurm-wlm and munge) runs examples/slurm's sweeps: munged,
# slurmctld and slurmd in the foreground on localhost with a minimal slurm.conf written here; a
# 4-task array of a `benchmark` sweep and its merge job, a 4-task array of a `reproduce` sweep and
# its merge, submitted with sbatch (examples/slurm/submit.sh). Then the merged results must equal one
# unsharded run: the benchmark database run by run (status, path length, checks), the reproduce JSON
# byte for byte (timings aside). Exits 77 (ctest: skipped) with the reason where Slurm cannot
# start here: not root, a package missing, a daemon that does not come up. Never faked.
#   tests/slurm/slurm_test.sh SENSORPLAN_CLI SOURCE_DIR
set -uo pipefail
CLI=$(realpath "${1:?usage: slurm_test.sh CLI SOURCE_DIR}")
SRC=$(realpath "${2:?usage: slurm_test.sh CLI SOURCE_DIR}")
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }
[ "$(id -u)" = 0 ] || skip "not root (slurmd runs jobs as their user and needs root to start here)"
for tool in munged slurmctld slurmd sbatch squeue sinfo ompl_benchmark_statistics python3; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (apt-get install slurm-wlm munge ompl-demos)"
done

W=$(mktemp -d /tmp/sensorplan-slurm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2> /dev/null; done
  [ -n "${KEEP:-}" ] || rm -rf "$W"
}
trap cleanup EXIT
mkdir -p "$W"/{state,spool,run,log,munge,out}
dd if=/dev/urandom of="$W/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$W/munge/munge.key"
munged -F --key-file="$W/munge/munge.key" --socket="$W/run/munge.sock" --pid-file="$W/run/munged.pid" \
  --log-file="$W/log/munged.log" --seed-file="$W/munge/seed" --force > "$W/log/munged.out" 2>&1 &
pids+=($!)
# Free ports near a random base, so that two test runs on one machine do not meet.
base=$((20000 + RANDOM % 20000))
host=$(hostname -s)
cat > "$W/slurm.conf" << CONF
ClusterName=sensorplan-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$W/run/munge.sock
CredType=cred/munge
StateSaveLocation=$W/state
SlurmdSpoolDir=$W/spool
SlurmctldPidFile=$W/run/slurmctld.pid
SlurmdPidFile=$W/run/slurmd.pid
SlurmctldPort=$base
SlurmdPort=$((base + 1))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$W/slurm.conf
sleep 1
slurmctld -D -f "$SLURM_CONF" > "$W/log/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$W/log/slurmd.log" 2>&1 &
pids+=($!)
up=""
for _ in $(seq 1 30); do
  if sinfo -h -o %T 2> /dev/null | grep -q idle; then up=1; break; fi
  sleep 1
done
if [ -z "$up" ]; then
  tail -5 "$W"/log/*.log
  skip "the single-node Slurm did not come up (logs above)"
fi
echo "slurm up on $host (ports $base, $((base + 1)))"

export SENSORPLAN=$CLI SEED=7
wait_for() {  # job id, seconds: until the job has left the queue
  for _ in $(seq 1 "$2"); do
    [ -z "$(squeue -h -j "$1" 2> /dev/null)" ] && return 0
    sleep 1
  done
  fail "job $1 still queued or running after $2 s: $(squeue -j "$1")"
}

# 1. The benchmark sweep: 4 array tasks, then the merge (ompl_benchmark_statistics).
read -r barray bmerge < <("$SRC/examples/slurm/submit.sh" benchmark 4 "$W/out/bench" 2link-boxes 8 OSP,PDFS,RRTConnect) ||
  fail "sbatch refused the benchmark sweep"
# 2. The reproduce sweep.
read -r rarray rmerge < <(FIGURES="7-10 7-19" "$SRC/examples/slurm/submit.sh" reproduce 4 "$W/out/repro" 40) ||
  fail "sbatch refused the reproduce sweep"
echo "submitted: benchmark array $barray, merge $bmerge; reproduce array $rarray, merge $rmerge"
wait_for "$bmerge" 600
wait_for "$rmerge" 600
[ -s "$W/out/bench/benchmark.db" ] || { cat "$W"/out/bench/*.out; fail "the benchmark merge job wrote no database"; }
[ -s "$W/out/repro/results.json" ] || { cat "$W"/out/repro/*.out; fail "the reproduce merge job wrote no results"; }

# The same sweeps unsharded, on this process.
"$CLI" benchmark --scene 2link-boxes --planners OSP,PDFS,RRTConnect --runs 8 --seed 7 --log "$W/whole.log" > /dev/null 2>&1 ||
  fail "the unsharded benchmark failed"
ompl_benchmark_statistics "$W/whole.log" -d "$W/whole.db" > /dev/null || fail "ompl_benchmark_statistics on the unsharded log"
"$CLI" reproduce --figure 7-10 --figure 7-19 --trials 40 --seed 7 --json > "$W/whole.json" 2> /dev/null ||
  fail "the unsharded reproduce failed"

python3 - "$W/whole.db" "$W/out/bench/benchmark.db" "$W/whole.json" "$W/out/repro/results.json" << 'PY' || fail "the merged results differ from the unsharded run"
import json, sqlite3, sys
def runs(db):
    cur = sqlite3.connect(db).cursor()
    cols = [r[1] for r in cur.execute("PRAGMA table_info(runs)")]
    out = {}
    for row in cur.execute("SELECT plannerConfigs.name, runs.* FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id"):
        d = dict(zip(["planner"] + cols, row))
        key = (d["planner"], d["run_index"])
        assert key not in out, f"run {key} twice in {db}"
        out[key] = tuple(d.get(c) for c in ("status", "solved", "solution_length", "state_checks", "motion_checks", "moves"))
    return out
whole, merged = runs(sys.argv[1]), runs(sys.argv[2])
assert len(whole) == 24, f"the unsharded database has {len(whole)} runs, not 3 planners x 8"
for key in sorted(whole):
    assert merged.get(key) == whole[key], f"run {key}: sharded {merged.get(key)} != unsharded {whole[key]}"
assert set(merged) == set(whole), f"the merged database has other runs: {sorted(set(merged) ^ set(whole))}"
lengths = {whole[k][2] for k in whole if k[0] == "geometric_RRTConnect"}
assert len(lengths) > 1, "every RRTConnect run has the same path: the runs are not seeded apart"
TIMING = {"seconds", "plan_seconds", "wall_seconds"}
strip = lambda rows: [{k: v for k, v in r.items() if k not in TIMING} for r in rows]
a, b = json.load(open(sys.argv[3])), json.load(open(sys.argv[4]))
assert len(a) > 0 and strip(a) == strip(b), "the merged reproduce rows differ from the unsharded run's"
print(f"benchmark: {len(whole)} runs equal run by run; reproduce: {len(a)} rows equal")
PY

# 3. A merge with a shard missing says which, and writes nothing.
rm "$W/out/repro/shard-2.json"
if "$CLI" reproduce --merge "$W"/out/repro/shard-*.json --csv "$W/out/missing.csv" 2> "$W/missing.err"; then
  fail "a merge with shard 2 missing succeeded"
fi
grep -q "missing shard 2 of 4" "$W/missing.err" || fail "the merge did not name the missing shard: $(cat "$W/missing.err")"
[ ! -e "$W/out/missing.csv" ] || fail "a merge with a shard missing wrote its CSV"
echo "PASSED"
