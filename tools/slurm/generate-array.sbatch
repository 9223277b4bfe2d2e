#!/usr/bin/env bash
# One shard of a Trellis dataset per array task. Submit from the repository root, e.g.
#   TRELLIS=$PWD/build/src/trellis SCENE=scenes/train_parallelepipeds.yaml COUNT=10000 SEED=1 \
#   OUT=$PWD/out/train-shards sbatch --array=0-31 --export=ALL tools/slurm/generate-array.sbatch
# then: build/src/trellis dataset merge --out out/train out/train-shards/shard-*
#SBATCH --job-name=trellis-generate
#SBATCH --cpus-per-task=1
#SBATCH --output=trellis-generate-%A_%a.log
set -euo pipefail
: "${TRELLIS:?path of the trellis binary}" "${SCENE:?scene YAML}" "${COUNT:?clouds in the whole dataset}"
: "${SEED:?seed}" "${OUT:?folder for the shard folders}"
# --resume makes a re-queued or pre-empted task finish what it started instead of starting over.
exec "$TRELLIS" generate --scene "$SCENE" ${SENSOR:+--sensor "$SENSOR"} --count "$COUNT" --seed "$SEED" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --resume --out "$OUT/shard-${SLURM_ARRAY_TASK_ID}"
