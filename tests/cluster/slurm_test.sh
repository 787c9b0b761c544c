#!/usr/bin/env bash
# A corpus batch on a real single-node Slurm cluster (ctest slurm_array; README "Running a corpus
# on a cluster (Slurm)"):
#
#   tests/cluster/slurm_test.sh KOSEI_CLI DATA_DIR
#
# Starts munged, slurmctld and slurmd of its own, from the Debian packages slurm-wlm and munge,
# as root, with every key, socket, config, state, spool, pid and log file in one temporary
# folder and ports above 16000; it reads no system-wide Slurm or munge set-up and stops what it
# started on any exit. On that cluster:
#   1. a manifest of 7 analyses over DATA_DIR/bandai-styles (the walks' 3 pairs, a broken copy of
#      a walk against a walk, 3 waves against a reference wave) goes through
#      scripts/slurm/submit.sh --summary: one array task per manifest task, then the summary job.
#      Every good task is ok, the broken one failed with its error recorded, its array task
#      FAILED with exit code 1 and the others COMPLETED with 0, each array task has its log, and
#      the table has a row per task;
#   2. the broken input is repaired and the same manifest resubmitted as 2 shards: the failed
#      task runs, the others are skipped (their records unchanged);
#   3. every analysis.json is byte-identical to a single-process kosei-cli batch of the manifest.
#
# Exit code 0 on success, 1 on a failure, 77 (ctest SKIP_RETURN_CODE) when not root or Slurm or
# munge is not installed, unless CI=true: in CI a missing prerequisite is a failure.
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: slurm_test.sh KOSEI_CLI DATA_DIR" >&2
  exit 2
fi
cli="$(realpath "$1")"
export KOSEI_CLI="$cli"  # for submit.sh and, through sbatch's environment, the jobs
data="$2/bandai-styles"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
submit="$here/scripts/slurm/submit.sh"
test_start=$SECONDS

# Fails the test; once the cluster's folder exists, with the daemons' and jobs' logs first.
fail() {
  [ -z "${tmp:-}" ] || dump_logs
  echo "slurm_test: FAIL: $*" >&2
  exit 1
}

missing_prerequisite() {
  if [ "${CI:-}" = true ]; then fail "$* (CI=true: a missing prerequisite is a failure)"; fi
  echo "slurm_test: SKIP: $*" >&2
  exit 77
}

[ "$(id -u)" -eq 0 ] || missing_prerequisite "needs root (slurmd runs the jobs as SlurmUser root)"
for tool in munged slurmctld slurmd sbatch scontrol squeue sinfo scancel; do
  command -v "$tool" >/dev/null ||
    missing_prerequisite "$tool not found: apt-get install slurm-wlm munge (scripts/kosei.sh test)"
done
[ -x "$cli" ] || fail "$cli: no kosei-cli"
[ -d "$data/wave-both-hands" ] || fail "$data: the shared Bandai captures are missing"

tmp="$(mktemp -d /tmp/kosei-slurm.XXXXXX)"
chmod 755 "$tmp"  # munged refuses a socket in a folder that not everyone may enter
pids=()
# On any exit: cancel the jobs still on our cluster (after a failure, so that no job step
# outlives slurmd), stop the daemons this script started (by their pids, slurmd before
# slurmctld before munged), wait for them, remove the temporary folder.
cleanup() {
  local status=$?
  local i
  if [ -n "${SLURM_CONF:-}" ] && [ -n "$(squeue -h 2>/dev/null)" ]; then
    scancel --user="$(id -un)" 2>/dev/null || true
    for ((i = 0; i < 60; i++)); do queue_empty && break; sleep 0.5; done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT

dump_logs() {
  local log
  for log in "$tmp"/*.out "$tmp"/*.log "$tmp"/out/logs/*; do
    [ -f "$log" ] || continue
    echo "----- $log (last 40 lines)" >&2
    tail -n 40 "$log" >&2
  done
}

# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.5 s until it succeeds; after SECONDS,
# or as soon as a daemon of ours has died, fails naming WHAT (with the logs). Generous
# limits: the machines are slow and shared.
wait_for() {
  local limit="$1" what="$2"
  shift 2
  local deadline=$((SECONDS + limit)) pid
  until "$@" >/dev/null 2>&1; do
    for pid in "${pids[@]}"; do
      kill -0 "$pid" 2>/dev/null && continue
      fail "a daemon (pid $pid) exited while waiting for $what"
    done
    if [ "$SECONDS" -ge "$deadline" ]; then
      fail "timed out after $limit s waiting for $what"
    fi
    sleep 0.5
  done
}

# --- the cluster -------------------------------------------------------------------------------
start_munge() {
  if command -v mungekey >/dev/null; then
    mungekey --create --keyfile="$tmp/munge.key"
  else
    dd if=/dev/urandom of="$tmp/munge.key" bs=1 count=1024 status=none
  fi
  chmod 600 "$tmp/munge.key"
  munged --foreground --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" \
    --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge.seed" \
    >"$tmp/munged.out" 2>&1 &
  pids+=("$!")
  wait_for 30 "munged's socket" test -S "$tmp/munge.socket"
}

write_slurm_conf() {
  local host ctld_port cpus memory_mb
  host="$(hostname -s)"
  # Two consecutive ports in 16000-47999, random so that runs side by side rarely meet.
  ctld_port=$((16000 + RANDOM % 32000))
  cpus="$(nproc)"
  # 90% of the memory: slurmd drains a node that has less than RealMemory by its own count.
  memory_mb=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) * 9 / 10240))
  mkdir -p "$tmp/state" "$tmp/spool"
  # Addresses are given (127.0.0.1) so that the host name need not resolve.
  cat >"$tmp/slurm.conf" <<CONF
ClusterName=kosei-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$tmp/slurm.conf"
}

queue_empty() {
  [ -z "$(squeue -h)" ]
}

node_idle() {
  sinfo -h -o %T | grep -qx idle
}

start_slurm() {
  # In the foreground (-D), so that their pids are ours to stop; their stderr repeats their logs.
  slurmctld -D -c -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
  pids+=("$!")
  wait_for 60 "slurmctld to answer (scontrol ping)" scontrol ping
  slurmd -D -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
  pids+=("$!")
  wait_for 60 "the node to be idle (sinfo)" node_idle
}

# --- the batch ---------------------------------------------------------------------------------
walks=("$data"/dataset-2_walk_{feminine,masculine,normal}_001.bvh)
waves=("$data"/wave-both-hands/dataset-2_wave-both-hands_normal_02{0,1,2,3}.bvh)
broken="$tmp/data/dataset-2_walk_broken_001.bvh"

# The manifest, 7 tasks: the walks' pairs (0-2), the broken walk (3), the waves (4-6).
write_manifest() {
  mkdir -p "$tmp/data"
  head -c 3000 "${walks[2]}" >"$broken"  # cut in the middle of the hierarchy: a parse error
  "$cli" manifest pairs "${walks[@]}" -o "$tmp/walks.jsonl" 2>/dev/null
  "$cli" manifest pairs "$broken" "${walks[0]}" -o "$tmp/broken.jsonl" 2>/dev/null
  "$cli" manifest reference "${waves[@]}" -o "$tmp/waves.jsonl" 2>/dev/null
  cat "$tmp/walks.jsonl" "$tmp/broken.jsonl" "$tmp/waves.jsonl" >"$tmp/M.jsonl"
  mapfile -t ids < <(sed 's/^{"id":"\([^"]*\)".*/\1/' "$tmp/M.jsonl")
  [ "${#ids[@]}" -eq 7 ] || fail "the manifest has ${#ids[@]} tasks, not 7"
}

# The value of FIELD (JobState, ExitCode) of array task INDEX of job JOB, from scontrol.
array_field() {
  scontrol -o show job "$1" | grep "ArrayTaskId=$2 " | sed -n "s/.* $3=\([^ ]*\).*/\1/p"
}

# The wall time of array job JOB in seconds, from its first array task's start to its last one's
# end (scontrol's times, to the second).
array_wall_s() {
  local line start end first="" last=""
  while read -r line; do
    start="$(date -d "$(sed -n 's/.* StartTime=\([^ ]*\).*/\1/p' <<<"$line")" +%s)"
    end="$(date -d "$(sed -n 's/.* EndTime=\([^ ]*\).*/\1/p' <<<"$line")" +%s)"
    if [ -z "$first" ] || [ "$start" -lt "$first" ]; then first="$start"; fi
    if [ -z "$last" ] || [ "$end" -gt "$last" ]; then last="$end"; fi
  done < <(scontrol -o show job "$1")
  echo $((last - first))
}

# submit_and_wait TABLE [submit.sh options]: submits M.jsonl through submit.sh with --summary
# TABLE, waits for the table (written once every array task has ended), sets array_job.
submit_and_wait() {
  local table="$1" start
  shift
  start=$SECONDS
  local jobs
  jobs="$("$submit" "$tmp/M.jsonl" "$tmp/out" --summary "$table" "$@" -- --mem=256M --time=5)"
  array_job="$(sed -n 's/^array=//p' <<<"$jobs")"
  [ -n "$array_job" ] || fail "submit.sh printed no array job: $jobs"
  wait_for 180 "job $array_job's array and summary ($table)" test -s "$table"
  wait_for 60 "job $array_job to leave the queue" queue_empty
  echo "slurm_test: job $array_job ($(wc -l <"$table") lines in the table${*:+, $*}): submission" \
    "to an empty queue $((SECONDS - start)) s, the array's wall time $(array_wall_s "$array_job") s" >&2
}

status_of() {
  grep -o '"status": "[a-z]*"' "$tmp/out/$1/task.json" | cut -d'"' -f4
}

# 1. One array task per manifest task.
check_first_run() {
  local i
  submit_and_wait "$tmp/table1.csv"
  for i in "${!ids[@]}"; do
    local want_status=ok want_state=COMPLETED want_exit=0:0
    if [ "$i" -eq 3 ]; then want_status=failed want_state=FAILED want_exit=1:0; fi
    [ "$(status_of "${ids[i]}")" = "$want_status" ] ||
      fail "task $i (${ids[i]}): status $(status_of "${ids[i]}"), not $want_status"
    [ "$(array_field "$array_job" "$i" JobState)" = "$want_state" ] ||
      fail "array task $i: state $(array_field "$array_job" "$i" JobState), not $want_state"
    [ "$(array_field "$array_job" "$i" ExitCode)" = "$want_exit" ] ||
      fail "array task $i: exit code $(array_field "$array_job" "$i" ExitCode), not $want_exit"
    [ -s "$tmp/out/logs/${array_job}_$i.out" ] || fail "array task $i wrote no log"
  done
  grep -q "dataset-2_walk_broken_001.bvh:[0-9]*:" "$tmp/out/${ids[3]}/task.json" ||
    fail "the broken task's record names no FILE:LINE error"
  [ "$(wc -l <"$tmp/table1.csv")" -eq 8 ] || fail "table1.csv has not a header and 7 rows"
  mkdir -p "$tmp/records"
  for i in "${!ids[@]}"; do cp "$tmp/out/${ids[i]}/task.json" "$tmp/records/$i.json"; done
}

# 2. The broken input repaired, resubmitted as 2 shards: only the failed task runs.
check_resubmission() {
  local i
  cp "${walks[2]}" "$broken"
  submit_and_wait "$tmp/table2.csv" --shards 2
  for i in "${!ids[@]}"; do
    [ "$(status_of "${ids[i]}")" = ok ] || fail "resubmitted task $i (${ids[i]}) is not ok"
    [ "$i" -eq 3 ] && continue
    cmp -s "$tmp/records/$i.json" "$tmp/out/${ids[i]}/task.json" ||
      fail "task $i (${ids[i]}) ran again: its record changed"
  done
  cmp -s "$tmp/records/3.json" "$tmp/out/${ids[3]}/task.json" && fail "task 3 did not run again"
  for i in 0 1; do
    [ "$(array_field "$array_job" "$i" ExitCode)" = 0:0 ] || fail "shard $i/2 did not exit 0"
  done
  [ "$(grep -c 'finished earlier, skipped' "$tmp/out/logs/${array_job}"_*.out |
    awk -F: '{n += $2} END {print n}')" -eq 6 ] || fail "the shards did not skip 6 tasks"
}

# 3. The cluster's results are the bytes of a single-process batch.
check_against_one_process() {
  local i start=$SECONDS
  "$cli" batch "$tmp/M.jsonl" -o "$tmp/one" >/dev/null 2>"$tmp/one.log" ||
    fail "the single-process batch failed: $(cat "$tmp/one.log")"
  echo "slurm_test: the single-process batch took $((SECONDS - start)) s" >&2
  for i in "${!ids[@]}"; do
    cmp "$tmp/one/${ids[i]}/analysis.json" "$tmp/out/${ids[i]}/analysis.json" ||
      fail "task $i (${ids[i]}): analysis.json differs from the single-process batch's"
  done
}

start_munge
write_slurm_conf
start_slurm
cluster_up=$SECONDS
echo "slurm_test: cluster up in $((cluster_up - test_start)) s" >&2
write_manifest
check_first_run
check_resubmission
check_against_one_process
echo "slurm_test: ok: 7 tasks as an array, resubmitted as shards, equal to one process;" \
  "$((SECONDS - cluster_up)) s after the cluster was up, $((SECONDS - test_start)) s in all" >&2
