#!/usr/bin/env bash
# One shard of a gpmppi campaign per array task; tools/slurm/submit sends it and the merge after.
#   sbatch --array=1-N tools/slurm/campaign.sbatch OUT BENCH [ARGS...]
# runs `gpmppi bench BENCH ARGS --shard K/N -o OUT/shard_K`, K = the task's index, with as many
# trials at once as the task has CPUs.
#SBATCH --job-name=gpmppi-campaign
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
out=$1
shift
: "${SLURM_ARRAY_TASK_ID:?run this as an array job (sbatch --array=1-N)}"
gpmppi=${GPMPPI:-gpmppi}
exec "$gpmppi" bench "$@" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  -o "$out/shard_$SLURM_ARRAY_TASK_ID" -j "${SLURM_CPUS_PER_TASK:-1}"
