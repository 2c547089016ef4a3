#!/usr/bin/env bash
# One shard of `tailor datagen` per task of a Slurm array: task I of N makes every N-th garment
# from the I-th, into OUT.shards/shard-I; merge.sbatch joins the N shards into OUT, the same
# dataset, byte for byte, as `tailor datagen` with the same flags in one process.
#
#   sbatch --array=0-(N-1) scripts/slurm/datagen.sbatch N OUT [datagen flags: --per-type, --seed, ...]
#
# `scripts/slurm/submit datagen N OUT ...` submits this and the merge after it. A task that failed
# is run again alone with --array=I (an unfinished shard resumes where it stopped). The defaults
# below are measured on a 2-core machine (README, "On a Slurm cluster"); sbatch's command line or
# its SBATCH_* variables replace them. `tailor` is $TAILOR, or the one on PATH.
#SBATCH --job-name=pt-datagen
#SBATCH --cpus-per-task=1
#SBATCH --mem=512M
#SBATCH --time=02:00:00
set -euo pipefail
shards=${1:?usage: datagen.sbatch N OUT [datagen flags]}
out=${2:?usage: datagen.sbatch N OUT [datagen flags]}
shift 2
task=${SLURM_ARRAY_TASK_ID:?submit this as an array: sbatch --array=0-$((shards - 1)) ...}
if [ "$task" -ge "$shards" ]; then
  echo "array task $task is beyond the $shards shards: use --array=0-$((shards - 1))" >&2
  exit 2
fi
# The garments of a shard are draped in parallel on the task's CPUs, and no more.
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
echo "datagen shard $task/$shards on $(hostname) with $RAYON_NUM_THREADS CPU(s)"
exec "${TAILOR:-tailor}" datagen --out "$out.shards/shard-$task" --shard "$task/$shards" --quiet "$@"
