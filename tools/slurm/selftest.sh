#!/usr/bin/env bash
# Self-test of the Slurm path: starts a one-node Slurm cluster on this machine, generates a dataset
# as a 4-task array (generate-array.sbatch), merges the shards, and compares every file and the
# manifest byte for byte with a one-process run of the same seed. Needs root (munge, slurmd).
# Usage: tools/slurm/selftest.sh [COUNT]
set -euo pipefail
cd "$(dirname "$0")/../.."
count="${1:-12}"
for tool in munged slurmctld slurmd sbatch; do
  command -v "$tool" > /dev/null || { echo "selftest: $tool missing (tools/install-deps.sh installs slurm-wlm and munge)" >&2; exit 1; }
done
[ -x build/src/trellis ] || tools/build.sh
work="$(mktemp -d /tmp/trellis-slurm.XXXXXX)"
trap 'tools/slurm/local-cluster.sh stop "$work/cluster"' EXIT
tools/slurm/local-cluster.sh start "$work/cluster"
export SLURM_CONF="$work/cluster/slurm.conf"

export TRELLIS="$PWD/build/src/trellis" SCENE="$PWD/scenes/eval_reticular.yaml" COUNT="$count" SEED=5 OUT="$work/shards"
sbatch --wait --array=0-3 --export=ALL -o "$work/task-%a.log" tools/slurm/generate-array.sbatch > /dev/null \
  || { cat "$work"/task-*.log >&2; echo "selftest: the array job failed" >&2; exit 1; }
"$TRELLIS" dataset merge --out "$work/merged" "$work"/shards/shard-{0,1,2,3} > /dev/null
"$TRELLIS" generate --scene "$SCENE" --count "$count" --seed 5 --out "$work/single" > /dev/null
if diff -r "$work/single" "$work/merged" > "$work/diff.txt"; then
  echo "slurm selftest: 4-task array of $count clouds merged = one-process run, byte for byte ($(sha256sum < "$work/merged/manifest.jsonl" | cut -c1-16) manifest)"
  rm -rf "$work/shards" "$work/merged" "$work/single"
else
  cat "$work/diff.txt" >&2
  echo "slurm selftest: merged shards differ from the one-process run" >&2
  exit 1
fi
