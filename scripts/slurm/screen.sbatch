#!/usr/bin/env bash
# One shard of a screening run, as a Slurm array task.
#
#   sbatch --array=1-N scripts/slurm/screen.sbatch MANIFEST OUTDIR [screen options...]
#   sbatch --dependency=afterok:JOBID scripts/slurm/merge.sbatch OUTDIR
#
# Each task screens its stable share of MANIFEST (demold screen takes the
# shard from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT) into
# OUTDIR/shard-ID.db, with as many workers as cores given to the task.
# The shard's database lives on node-local scratch ($TMPDIR, or --scratch
# DIR) and is published to OUTDIR as a consistent snapshot every
# --snapshot-every parts and at the end: SQLite's WAL is unsafe on the
# network filesystems OUTDIR usually sits on. A killed or requeued task loses
# at most one batch and resumes from the last snapshot.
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
