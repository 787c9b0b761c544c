#!/usr/bin/env bash
# One array task of a kosei corpus batch (README "Running a corpus on a cluster (Slurm)").
#
#   sbatch --array=0-<T-1> --output=OUTDIR/logs/%A_%a.out kosei-batch.sbatch MANIFEST OUTDIR
#       array task I runs manifest task I (kosei-cli batch --task I)
#   sbatch --array=0-<N-1> --output=... kosei-batch.sbatch MANIFEST OUTDIR --shards N
#       array task I runs shard I/N (the tasks whose index % N == I)
#
# scripts/slurm/submit.sh counts the tasks and writes these command lines. kosei-cli is
# $KOSEI_CLI (default: kosei-cli on PATH); sbatch passes the submitting shell's environment on,
# so KOSEI_CLI set at submission holds in the job. MANIFEST, OUTDIR and kosei-cli must be on a
# file system the compute nodes share.
#
# The shard count is an argument rather than $SLURM_ARRAY_TASK_COUNT so that resubmitting a few
# indices (--array=3,5) still means shards 3/N and 5/N.
#
# Exit code: kosei-cli batch's own: 0 when the selected tasks all finished (now or earlier), 1
# when one failed (its task.json records the error), 2 for a bad command line; Slurm marks the
# array task FAILED on nonzero. Every array task may share OUTDIR: each writes only its tasks'
# folders, atomically, so a resubmission skips the tasks already finished.
#
# The defaults below are generous: an analysis of two of the shared captures takes a fraction of
# a second and under 10 MB; long performances take longer. Override them on the sbatch command
# line (--time, --mem, --partition, ...).
#SBATCH --job-name=kosei-batch
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=01:00:00
set -euo pipefail

usage() {
  echo "usage: sbatch --array=... kosei-batch.sbatch MANIFEST OUTDIR [--shards N]" >&2
  exit 2
}

[ $# -eq 2 ] || [ $# -eq 4 ] || usage
manifest="$1"
outdir="$2"
shards=""
if [ $# -eq 4 ]; then
  [ "$3" = --shards ] || usage
  shards="$4"
fi
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "kosei-batch.sbatch: SLURM_ARRAY_TASK_ID is not set: submit with sbatch --array" >&2
  exit 2
fi
cli="${KOSEI_CLI:-kosei-cli}"

if [ -n "$shards" ]; then
  selection=(--shard "$SLURM_ARRAY_TASK_ID/$shards")
else
  selection=(--task "$SLURM_ARRAY_TASK_ID")
fi
# One line naming the job, host and selection heads the log, for reading logs/ after a failure.
echo "kosei-batch: job ${SLURM_ARRAY_JOB_ID:-?}_${SLURM_ARRAY_TASK_ID} on $(hostname -s):" \
  "$cli batch $manifest -o $outdir ${selection[*]}" >&2
exec "$cli" batch "$manifest" -o "$outdir" "${selection[@]}"
