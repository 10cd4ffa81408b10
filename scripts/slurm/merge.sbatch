#!/usr/bin/env bash
# Merges the shard databases of a screening array into OUTDIR/results.db.
#   sbatch --dependency=afterok:JOBID scripts/slurm/merge.sbatch OUTDIR
#SBATCH --job-name=demold-merge
#SBATCH --output=demold-merge-%j.out
set -euo pipefail
outdir="$1"
exec "${DEMOLD:-demold}" merge "$outdir/results.db" "$outdir"/shard-*.db
