#!/usr/bin/env bash
# A campaign on a real single-node Slurm cluster, started here and stopped after: munged,
# slurmctld and slurmd on loopback, with their keys, state and sockets in a folder of this test.
# tools/slurm/submit runs 8 trials as 4 array tasks and merges them; the merged CSV must be the
# CSV of the same 8 trials run whole on this machine.
#   slurm_campaign_test.sh GPMPPI_BIN SOURCE_DIR
set -euo pipefail
gpmppi=$1 src=$2
work=$(mktemp -d /tmp/gpmppi-slurm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/log/*; do echo "== $f"; tail -20 "$f"; done >&2; exit 1; }

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
mkdir -p "$work"/{munge,state,spool,log,campaign}
chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
munged --foreground --force --socket="$socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" \
  --seed-file="$work/munge/munge.seed" > "$work/log/munged.out" 2>&1 &
pids+=($!)

cpus=$(nproc)
cat > "$work/slurm.conf" <<CONF
ClusterName=gpmppi-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool/%n
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=gpmppi-node NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=gpmppi-node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || fail "munged did not start"
slurmctld -D -i -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N gpmppi-node -f "$SLURM_CONF" > "$work/log/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -N -o %t 2>/dev/null | grep -q idle && break
  sleep 0.2
done
sinfo -h -N -o %t | grep -q idle || fail "the node did not come up: $(sinfo -N 2>&1)"

# The campaign: 4 tasks of 2 trials each, through the script users run.
bench=(table1 --trials 4 --missions maze1_mu1 --controllers gp_mppi_sm gp_mppi_rm)
GPMPPI=$gpmppi "$src/tools/slurm/submit" --shards 4 --output "$work/campaign" --wait -- "${bench[@]}" \
  > "$work/log/submit.log" 2>&1 || fail "the campaign failed: $(cat "$work/log/submit.log")"
for k in 1 2 3 4; do
  [ "$(python3 -c "import json; print(json.load(open('$work/campaign/shard_$k/shard.json'))['trials'])")" = 2 ] ||
    fail "shard $k did not run 2 trials"
done
[ -f "$work/campaign/trials.csv" ] || fail "no merged trials.csv: $(cat "$work/campaign/merge.out")"

# The same trials whole, on this machine.
"$gpmppi" bench "${bench[@]}" -j 2 -o "$work/whole" > "$work/log/whole.log" 2>&1 ||
  fail "the whole run failed"
[ "$(wc -l < "$work/whole/trials.csv")" = 9 ] || fail "the whole run has no 8 trials"
cmp "$work/whole/trials.csv" "$work/campaign/trials.csv" ||
  fail "merged CSV differs: $(diff "$work/whole/trials.csv" "$work/campaign/trials.csv")"
cmp "$work/whole/table1.md" "$work/campaign/table1.md" || fail "merged table differs"
echo "PASS: 8 trials in 4 Slurm array tasks, merged, equal the whole run"
