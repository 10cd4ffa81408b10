#!/usr/bin/env bash
# One shard of a screening run, as a Slurm array task.
#
#   sbatch --array=1-N scripts/slurm/screen.sbatch MANIFEST OUTDIR [screen options...]
#   sbatch --dependency=afterok:JOBID scripts/slurm/merge.sbatch OUTDIR
#
# Each task screens its stable share of MANIFEST (demold screen takes the
# shard from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT) into
# OUTDIR/shard-ID.db, with as many workers as cores given to the task.
# Set DEMOLD to the demold executable if it is not on PATH.
#SBATCH --job-name=demold-screen
#SBATCH --cpus-per-task=1
#SBATCH --output=demold-screen-%A_%a.out
set -euo pipefail
manifest="$1"
outdir="$2"
shift 2
mkdir -p "$outdir"
exec "${DEMOLD:-demold}" screen "$manifest" \
  --out "$outdir/shard-${SLURM_ARRAY_TASK_ID}.db" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
