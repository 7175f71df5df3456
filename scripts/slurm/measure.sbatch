#!/usr/bin/env bash
# One task of a split measurement: part SLURM_ARRAY_TASK_ID of N.
#   sbatch --array=0-(N-1) measure.sbatch CANDELA OUTDIR N SCENE [candela measure options]
# Writes OUTDIR/part-<k>.json. SIGINT 120 s before the time limit stops the
# part with what it has ("stopped_early").
#SBATCH --job-name=candela-measure
#SBATCH --signal=B:INT@120
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
candela=$1 outdir=$2 parts=$3 scene=$4
shift 4
k=${SLURM_ARRAY_TASK_ID:?"measure.sbatch: run as a job array (sbatch --array=0-$((parts - 1)))"}
exec "$candela" measure "$scene" --part "$k/$parts" --json "$outdir/part-$k.json" "$@"
