#!/usr/bin/env bash
# Sweeps on real schedulers (issue 13.4): a one-node Slurm on localhost (munged,
# slurmctld, slurmd from Debian, run as this script's own processes with their
# configuration in a temporary directory) runs docs/cluster.md's array job as it is
# written there, and GNU parallel runs its command as written; each set of shards,
# merged with `gaplan merge`, must equal one unsharded `gaplan bench` (timings aside).
# Usage: run_sweep_test.sh GAPLAN DOCS_CLUSTER_MD. Exit 77 (skip, with the reason)
# when the packages are missing; every daemon started is stopped on any exit.
set -uo pipefail
gaplan=$(readlink -f "$1")
doc=$(readlink -f "$2")
runs=${SWEEP_RUNS:-2}   # runs per row and planner: table1's 3 rows x 2 runs = 6 runs per planner, over 3 shards
for c in munged slurmctld slurmd sbatch sinfo parallel; do
  command -v "$c" > /dev/null || { echo "SKIP: $c not installed (scripts/setup.sh installs munge, slurm-wlm, parallel)"; exit 77; }
done
tmp=$(mktemp -d /tmp/ros-sweep.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM -- "-$p" 2> /dev/null; done
  sleep 1
  for p in "${pids[@]}"; do kill -KILL -- "-$p" 2> /dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
# Each daemon in its own process group (setsid), under `timeout` as a last resort should
# this script be killed before its trap runs.
daemon() { local log=$1; shift; setsid timeout --signal=KILL 600 "$@" > "$log" 2>&1 & pids+=($!); }
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
fails=0
passes=0
check() { if eval "$2"; then echo "ok: $1"; passes=$((passes + 1)); else echo "FAIL: $1"; fails=$((fails + 1)); fi; }
# The block of docs/cluster.md that follows a heading, as written there.
block() { python3 - "$doc" "$1" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
sec = text[text.index(sys.argv[2]):]
print(re.search(r"```bash\n(.*?)```", sec, re.S).group(1), end="")
PY
}
strip='import json,sys
def s(o):
    if isinstance(o, dict): return {k: s(v) for k, v in o.items() if not k.endswith("_ms") and k not in ("jobs", "wall_s", "elapsed_s", "host", "date", "shard", "checksum")}
    if isinstance(o, list): return [s(v) for v in o]
    return o
print(json.dumps(s(json.load(open(sys.argv[1]))), sort_keys=True))'
export PATH="$(dirname "$gaplan"):$PATH" RUNS=$runs HOME="$tmp/home"
mkdir -p "$HOME/.parallel" && touch "$HOME/.parallel/will-cite"  # GNU parallel's citation notice, once read

# --- Slurm ---
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/job/logs" "$tmp/job/shards"
chmod 700 "$tmp/munge"
head -c 1024 /dev/urandom > "$tmp/munge/munge.key" && chmod 400 "$tmp/munge/munge.key"
daemon "$tmp/munged.out" munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.sock" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munge.seed"
cpus=$(nproc)
cat > "$tmp/slurm.conf" <<CONF
ClusterName=gaplantest
SlurmctldHost=localhost
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
for _ in $(seq 50); do [ -S "$tmp/munge/munge.sock" ] && break; sleep 0.1; done
daemon "$tmp/slurmctld.out" slurmctld -D -f "$SLURM_CONF"
daemon "$tmp/slurmd.out" slurmd -D -f "$SLURM_CONF" -N localhost
up=0
for _ in $(seq 100); do
  if sinfo -h -o %T 2> /dev/null | grep -qx idle; then up=1; break; fi
  sleep 0.2
done
if [ $up -eq 0 ]; then
  echo "FAIL: the one-node Slurm did not come up"; sinfo 2>&1 | tail -3
  tail -5 "$tmp"/*.out "$tmp/slurmctld.log" "$tmp/slurmd.log" 2> /dev/null
  exit 1
fi
block "## Slurm job array" > "$tmp/job/table1.sbatch"
# The array is the doc's; only its size is given on the command line (3 shards, not 16).
(cd "$tmp/job" && sbatch --wait --array=0-2 table1.sbatch > sbatch.out 2>&1); rc=$?
check "sbatch --wait: the array job of docs/cluster.md ran (exit $rc)" '[ $rc -eq 0 ]'
[ $rc -eq 0 ] || { cat "$tmp/job/sbatch.out"; tail -5 "$tmp/job/logs/"* "$tmp/slurmd.log" 2> /dev/null; }
check "slurm wrote 3 shards" '[ "$(ls "$tmp/job/shards" | wc -l)" -eq 3 ]'
(cd "$tmp/job" && gaplan merge shards/table1-*.json > table1-all.json)
# The unsharded sweep with the same arguments as the doc's job.
args=$(block "## Slurm job array" | sed -n 's/.*gaplan bench \(.*\) \\$/\1/p')
(cd "$tmp/job" && eval "gaplan bench $args --jobs 2 --quiet --json whole.json" > /dev/null)
check "slurm shards merge to the unsharded sweep ($args)" \
  '[ -s "$tmp/job/whole.json" ] && [ "$(python3 -c "$strip" "$tmp/job/table1-all.json")" = "$(python3 -c "$strip" "$tmp/job/whole.json")" ]'

# --- GNU parallel, its block run as written (nodes.txt ":" is this machine) ---
mkdir -p "$tmp/par" && echo ":" > "$tmp/par/nodes.txt"
block "## GNU parallel" > "$tmp/par/sweep.sh"
(cd "$tmp/par" && M=3 bash sweep.sh > out.txt 2> err.txt); rc=$?
check "GNU parallel: the block of docs/cluster.md ran (exit $rc)" '[ $rc -eq 0 ]'
[ $rc -eq 0 ] || tail -5 "$tmp/par/err.txt"
pargs=$(block "## GNU parallel" | sed -n 's/.*"gaplan bench \(.*\) --shard.*/\1/p')
(cd "$tmp/par" && eval "gaplan bench $pargs --json whole.json" > /dev/null)
check "parallel shards merge to the unsharded sweep" \
  '[ -s "$tmp/par/table1-all.json" ] && [ "$(python3 -c "$strip" "$tmp/par/table1-all.json")" = "$(python3 -c "$strip" "$tmp/par/whole.json")" ]'

cleanup
trap - EXIT
sleep 0.5
left=$(ps -eo pid,args | grep -F "$tmp" | grep -v grep || true)
check "no daemon left running" '[ -z "$left" ]'
[ -z "$left" ] || echo "$left"
echo "$passes passed, $fails failed"
[ $fails -eq 0 ]
