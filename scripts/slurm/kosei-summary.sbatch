#!/usr/bin/env bash
# The table of a corpus batch, as a Slurm job that runs after its array (submit.sh --summary):
#
#   sbatch --dependency=afterany:ARRAYJOB kosei-summary.sbatch OUTDIR TABLE.csv
#
# afterany rather than afterok: a failed task is a row of the table (status failed, its error),
# not a reason to skip it. kosei-cli is $KOSEI_CLI (default: kosei-cli on PATH). Exit code:
# kosei-cli batch-summary's.
#SBATCH --job-name=kosei-summary
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=512M
#SBATCH --time=00:10:00
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: sbatch --dependency=afterany:JOB kosei-summary.sbatch OUTDIR TABLE.csv" >&2
  exit 2
fi
exec "${KOSEI_CLI:-kosei-cli}" batch-summary "$1" -o "$2"
