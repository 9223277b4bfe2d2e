#!/usr/bin/env bash
# Rewrites every generated validation scene (scenes/validation/*.yaml, holdout/*.yaml, final/*.yaml,
# blind/*.yaml, unseen/*.yaml and fresh/*.yaml) from its generator in tools/validation/ (gen_*.py),
# tools/validation/holdout/, final/, blind/, unseen/ and fresh/ (gen_*.py), with Debian's Python and its
# standard library only.
# spaceframe_thin.yaml and eval_crates.yaml are hand-written.
# Usage: tools/validation/make-all.sh        then: tools/validation/check-scenes.sh scenes/validation/*.yaml ...
set -euo pipefail
cd "$(dirname "$0")"
for g in gen_*.py holdout/gen_*.py final/gen_*.py blind/gen_*.py unseen/gen_*.py fresh/gen_*.py; do
  /usr/bin/python3 "$g" > /dev/null
  echo "ran tools/validation/$g"
done
