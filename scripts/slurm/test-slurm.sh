#!/usr/bin/env bash
# Test: a real one-node Slurm on localhost screens a small catalogue as an
# array job, a dependent job merges the shards, and every part appears
# exactly once. Exits 77 (skipped) where Slurm cannot be started.
#   test-slurm.sh DEMOLD_EXE DATASETS_EXE
set -uo pipefail
demold="$(realpath "$1")"
datasets="$(realpath "$2")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
skip() { echo "SKIP: $*"; exit 77; }
for tool in slurmctld slurmd munged sbatch sinfo squeue; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (slurm-wlm, munge)"
done
[ "$(id -u)" -eq 0 ] || skip "starting slurmd needs root"
id munge >/dev/null 2>&1 || skip "no munge user"

tmp="$(mktemp -d /tmp/demold-slurm.XXXXXX)"
chmod 755 "$tmp"
cleanup() {
  [ -f "$tmp/slurmd.pid" ] && kill "$(cat "$tmp/slurmd.pid")" 2>/dev/null
  [ -f "$tmp/slurmctld.pid" ] && kill "$(cat "$tmp/slurmctld.pid")" 2>/dev/null
  [ -f "$tmp/munge/munged.pid" ] && kill "$(cat "$tmp/munge/munged.pid")" 2>/dev/null
  sleep 1
  rm -rf "$tmp"
}
trap cleanup EXIT

# munge, as the munge user, with a fresh key and its own socket.
mkdir -p "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$tmp/munge"
chmod 700 "$tmp/munge"
chmod 400 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
runuser -u munge -- munged --force --key-file="$tmp/munge/munge.key" \
  --socket="$socket" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" \
  || skip "munged does not start: $(tail -n 3 "$tmp/munge/munged.log" 2>/dev/null)"

host="$(hostname -s)"
port=$((20000 + RANDOM % 20000))
node_line="$(slurmd -C 2>/dev/null | head -n 1)"
[ -n "$node_line" ] || node_line="NodeName=$host CPUs=$(nproc)"
# RealMemory from slurmd -C is the whole machine; keep it, it is what we have.
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/out"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=demoldtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldPort=$port
SlurmdPort=$((port + 1))
$node_line State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld || skip "slurmctld does not start: $(tail -n 3 "$tmp/slurmctld.log")"
slurmd || skip "slurmd does not start: $(tail -n 3 "$tmp/slurmd.log")"
for _ in $(seq 60); do
  sinfo -h -o '%t' 2>/dev/null | grep -qE 'idle|mix' && break
  sleep 1
done
sinfo -h -o '%t' 2>/dev/null | grep -qE 'idle|mix' ||
  skip "the node never came up: $(tail -n 3 "$tmp/slurmd.log")"

# A small catalogue from datasets/, as a manifest.
"$datasets" "$tmp/parts" 2>/dev/null || { echo "FAIL: demold-datasets"; exit 1; }
find "$tmp/parts" -name '*.step' | sort > "$tmp/manifest.txt"
n=$(wc -l < "$tmp/manifest.txt")

export DEMOLD="$demold"
jid=$(sbatch --parsable --array=1-3 --chdir="$tmp/out" \
  "$here/screen.sbatch" "$tmp/manifest.txt" "$tmp/out") ||
  { echo "FAIL: sbatch"; exit 1; }
mid=$(sbatch --parsable --dependency=afterok:"$jid" --kill-on-invalid-dep=yes \
  --chdir="$tmp/out" \
  "$here/merge.sbatch" "$tmp/out") || { echo "FAIL: sbatch merge"; exit 1; }
for _ in $(seq 300); do
  [ -z "$(squeue -h -j "$jid,$mid" 2>/dev/null)" ] && break
  sleep 1
done
cat "$tmp"/out/*.out 2>/dev/null | tail -n 20
[ -f "$tmp/out/results.db" ] || { echo "FAIL: no merged database"; exit 1; }
rows=$(sqlite3 "$tmp/out/results.db" "SELECT COUNT(*) FROM part")
distinct=$(sqlite3 "$tmp/out/results.db" "SELECT COUNT(DISTINCT path) FROM part")
ok=$(sqlite3 "$tmp/out/results.db" "SELECT COUNT(*) FROM part WHERE status='ok'")
shards=$(ls "$tmp"/out/shard-*.db | wc -l)
# Each shard worked on node-local scratch and published snapshots: rollback
# journals beside the shards, no WAL files on the (network) output folder.
journals=$(for db in "$tmp"/out/shard-*.db; do sqlite3 "$db" "PRAGMA journal_mode"; done | sort -u | tr '\n' ' ')
wal=$(ls "$tmp"/out/*-wal 2>/dev/null | wc -l)
echo "parts $n, shards $shards, rows $rows, distinct $distinct, ok $ok, journals $journals, wal files $wal"
if [ "$journals" != "delete " ] || [ "$wal" -ne 0 ]; then
  echo "FAIL: shards must publish snapshots from scratch"
  exit 1
fi
if [ "$shards" -eq 3 ] && [ "$rows" -eq "$n" ] && [ "$distinct" -eq "$n" ] &&
   [ "$ok" -eq "$n" ]; then
  echo "OK: every part appears exactly once"
  exit 0
fi
echo "FAIL: every part must appear exactly once"
exit 1
