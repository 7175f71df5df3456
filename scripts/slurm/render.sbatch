#!/usr/bin/env bash
# One task of a split render: part SLURM_ARRAY_TASK_ID of N (submit it with
# --array=0-(N-1); scripts/slurm/submit does).
#   sbatch --array=0-(N-1) render.sbatch CANDELA OUTDIR N SCENE [candela render options]
# Writes OUTDIR/part-<k>.exr. SIGINT 120 s before the time limit makes candela
# stop and write the samples it has (candela.stoppedEarly), which merge weighs
# by their true counts.
#SBATCH --job-name=candela-render
#SBATCH --signal=B:INT@120
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
candela=$1 outdir=$2 parts=$3 scene=$4
shift 4
k=${SLURM_ARRAY_TASK_ID:?"render.sbatch: run as a job array (sbatch --array=0-$((parts - 1)))"}
scene_args=()
[ "$scene" != "-" ] && scene_args=("$scene")
exec "$candela" render "${scene_args[@]}" --part "$k/$parts" -o "$outdir/part-$k.exr" "$@"
