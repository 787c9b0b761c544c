#!/usr/bin/env bash
# Submits a kosei corpus batch to Slurm as one job array (README "Running a corpus on a cluster
# (Slurm)"):
#
#   submit.sh MANIFEST OUTDIR [--shards N] [--summary TABLE.csv] [-- SBATCH_OPTION...]
#
# Without --shards, array task I runs manifest task I (--array=0-<T-1> for T tasks); with
# --shards N, array task I runs shard I/N (--array=0-<N-1>, N capped at T). --summary submits a
# second job that runs kosei-cli batch-summary OUTDIR -o TABLE.csv once every array task has
# ended, failed or not (--dependency=afterany). Options after -- go to both sbatch calls
# (--partition, --account, --time, --mem, ...). Each array task's log is
# OUTDIR/logs/<job>_<index>.out, the summary's OUTDIR/logs/summary_<job>.out.
#
# kosei-cli is $KOSEI_CLI or the one on PATH, resolved here to an absolute path and passed to the
# jobs in the environment (sbatch exports it). MANIFEST and OUTDIR are made absolute too, so the
# jobs do not depend on their working folder. Everything must be on a file system the compute
# nodes share.
#
# Prints "array=<job id>" (and "summary=<job id>") on stdout; exit code nonzero when a check or
# sbatch fails. Resubmitting the same command after a partial failure runs only the tasks not
# finished: kosei-cli batch skips the others.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

usage() {
  echo "usage: submit.sh MANIFEST OUTDIR [--shards N] [--summary TABLE.csv] [-- SBATCH_OPTION...]" >&2
  exit 2
}

[ $# -ge 2 ] || usage
manifest="$1"
outdir="$2"
shift 2
shards=""
summary=""
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) [ $# -ge 2 ] || usage; shards="$2"; shift 2 ;;
    --summary) [ $# -ge 2 ] || usage; summary="$2"; shift 2 ;;
    --) shift; break ;;
    *) usage ;;
  esac
done
sbatch_options=("$@")

fail() {
  echo "submit.sh: $*" >&2
  exit 1
}

[ -z "$shards" ] || [[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "--shards needs a count >= 1, got '$shards'"
command -v sbatch >/dev/null || fail "sbatch not found: run this on a Slurm login node"
cli="$(command -v "${KOSEI_CLI:-kosei-cli}")" || fail "kosei-cli not found: set KOSEI_CLI or PATH"
cli="$(realpath "$cli")"
[ -f "$manifest" ] || fail "$manifest: no such manifest"
manifest="$(realpath "$manifest")"

# The tasks: the manifest's lines other than blank ones (spaces, tabs, CR), as kosei-cli reads it.
tasks="$(grep -c $'[^ \t\r]' "$manifest" || true)"
[ "$tasks" -gt 0 ] || fail "$manifest has no tasks"
# The manifest checked here rather than by every array task: batch --task <one past the end>
# reads the whole manifest (exit 1 naming the line of an error), then refuses the index (exit 2,
# "... has T tasks") before it runs or creates anything.
check="$("$cli" batch "$manifest" -o "$outdir" --task "$tasks" 2>&1)" && fail "$cli ran task $tasks"
case "$check" in
  *" has $tasks tasks"*) ;;
  *) fail "$manifest is not a manifest of $tasks tasks: $(head -n 1 <<<"$check")" ;;
esac

mkdir -p "$outdir/logs"  # sbatch does not create the folder of --output: a job would fail
outdir="$(realpath "$outdir")"
if [ -n "$shards" ]; then
  [ "$shards" -le "$tasks" ] || shards="$tasks"  # a shard beyond the tasks would run none
  count="$shards"
  selection=(--shards "$shards")
else
  count="$tasks"
  selection=()
fi

export KOSEI_CLI="$cli"
# --parsable prints "<job id>" or "<job id>;<cluster>".
array_job="$(sbatch --parsable --array="0-$((count - 1))" --output="$outdir/logs/%A_%a.out" \
  "${sbatch_options[@]}" "$here/kosei-batch.sbatch" "$manifest" "$outdir" "${selection[@]}")"
array_job="${array_job%%;*}"
echo "submit.sh: $tasks tasks, $count array tasks, job $array_job; logs in $outdir/logs" >&2
echo "array=$array_job"

if [ -n "$summary" ]; then
  summary="$(realpath -m "$summary")"
  summary_job="$(sbatch --parsable --dependency="afterany:$array_job" \
    --output="$outdir/logs/summary_%j.out" "${sbatch_options[@]}" \
    "$here/kosei-summary.sbatch" "$outdir" "$summary")"
  summary_job="${summary_job%%;*}"
  echo "submit.sh: summary job $summary_job writes $summary after job $array_job" >&2
  echo "summary=$summary_job"
fi
