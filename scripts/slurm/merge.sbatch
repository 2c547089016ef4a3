#!/usr/bin/env bash
# Joins the N shards that datagen.sbatch or predict.sbatch wrote (OUT.shards/shard-0 ...) into OUT
# with `tailor merge`; submitted with --dependency=afterok on the array, by scripts/slurm/submit.
#
#   sbatch --dependency=afterok:ARRAY_JOB scripts/slurm/merge.sbatch N OUT
#
# A shard that is missing or unfinished stops the merge with a message that names it. The shards
# are kept: remove OUT.shards once OUT is checked.
#SBATCH --job-name=pt-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=256M
#SBATCH --time=00:30:00
set -euo pipefail
shards=${1:?usage: merge.sbatch N OUT}
out=${2:?usage: merge.sbatch N OUT}
parts=()
for ((i = 0; i < shards; i++)); do
  parts+=("$out.shards/shard-$i")
done
exec "${TAILOR:-tailor}" merge --out "$out" "${parts[@]}"
