#!/usr/bin/env bash
# One shard of a batch `tailor predict` per task of a Slurm array: task I of N predicts every N-th
# scan (in path order) from the I-th, into OUT.shards/shard-I; merge.sbatch joins the shards into
# OUT: the patterns and one summary.csv, as one `tailor predict SCANS --out OUT` would write them.
#
#   sbatch --array=0-(N-1) scripts/slurm/predict.sbatch N OUT SCANS [predict flags: --svg, --prompt, ...]
#
# SCANS is a folder of .glb/.gltf or a manifest, one path a line. A scan that cannot be read gets
# its row with the error and the task still succeeds (tailor's exit code 1: the batch finished);
# any other failure fails the task, which is run again alone with --array=I (it skips the scans
# already done). Defaults as measured on a 2-core machine (README, "On a Slurm cluster").
#SBATCH --job-name=pt-predict
#SBATCH --cpus-per-task=1
#SBATCH --mem=256M
#SBATCH --time=01:00:00
set -euo pipefail
usage="usage: predict.sbatch N OUT SCANS [predict flags]"
shards=${1:?$usage}
out=${2:?$usage}
scans=${3:?$usage}
shift 3
task=${SLURM_ARRAY_TASK_ID:?submit this as an array: sbatch --array=0-$((shards - 1)) ...}
if [ "$task" -ge "$shards" ]; then
  echo "array task $task is beyond the $shards shards: use --array=0-$((shards - 1))" >&2
  exit 2
fi
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
echo "predict shard $task/$shards on $(hostname) with $RAYON_NUM_THREADS CPU(s)"
status=0
"${TAILOR:-tailor}" predict "$scans" --out "$out.shards/shard-$task" --shard "$task/$shards" "$@" || status=$?
# 1: finished, with some scans failed (their rows say why); the merge still joins this shard.
if [ "$status" -eq 1 ]; then
  echo "some scans of shard $task failed: see the error column of its summary.csv"
  exit 0
fi
exit "$status"
