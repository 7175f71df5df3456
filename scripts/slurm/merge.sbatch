#!/usr/bin/env bash
# Merges the parts of a split run once every array task has succeeded
# (submit it with --dependency=afterok:<array job id>; scripts/slurm/submit does).
#   sbatch --dependency=afterok:JOB merge.sbatch CANDELA OUTDIR N render|measure OUTPUT
#SBATCH --job-name=candela-merge
#SBATCH --output=slurm-%j.out
set -euo pipefail
candela=$1 outdir=$2 parts=$3 kind=$4 output=$5
files=()
for ((k = 0; k < parts; k++)); do
  if [ "$kind" = render ]; then files+=("$outdir/part-$k.exr"); else files+=("$outdir/part-$k.json"); fi
done
if [ "$kind" = render ]; then
  exec "$candela" merge "${files[@]}" -o "$output"
else
  exec "$candela" merge "${files[@]}" --json "$output"
fi
