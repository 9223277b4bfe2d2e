#!/usr/bin/python3
"""Which objects a segmenter's false positives are: per (cloud, instance) of one class, the points
called structure, the instance's returns, and the box they span in the scene's frame (the cloud's
`sensor_pose` from manifest.jsonl), largest first, then the totals per instance id over all
clouds (an object drawn once per cloud keeps its id when the draws before it do not change
count). Match a box against the scene YAML to name the object.

Usage: tools/fp-instances.py DATA PRED [--class 6] [--top 25]
  DATA: a dataset folder (trellis generate: dataset.yaml, manifest.jsonl, clouds/);
  PRED: trellis segment's output for it (clouds/ with the same names).
Example (after tools/segment-scenes.sh --suite final):
  tools/fp-instances.py out/segment-scenes/validation__final__billboard-50-99 \\
                        out/segment-scenes/pred-validation__final__billboard
Class ids are the dataset's (dataset.yaml `classes`: 4 tree, 6 other). Needs numpy."""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pcd_fields import read_pcd  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data")
    parser.add_argument("pred")
    parser.add_argument("--class", dest="cls", type=int, default=6)
    parser.add_argument("--top", type=int, default=25)
    a = parser.parse_args()
    manifest = os.path.join(a.data, "manifest.jsonl")
    if not os.path.isfile(manifest):
        sys.exit(f"fp-instances.py: {manifest}: no such file (DATA must be a trellis dataset folder)")
    rows, by_id = [], {}
    with open(manifest) as lines:
        for line in lines:
            record = json.loads(line)
            name = next(iter(record["files"]))
            pred_path = os.path.join(a.pred, name)
            if not os.path.isfile(pred_path):
                sys.exit(f"fp-instances.py: {pred_path}: no such file (PRED must be trellis segment's output for DATA)")
            truth, said = read_pcd(os.path.join(a.data, name)), read_pcd(pred_path)["label"] != 0
            pose = np.array(record["sensor_pose"], dtype=float).reshape(4, 4)
            xyz = np.stack([truth["x"], truth["y"], truth["z"]], 1).astype(float)
            world = xyz @ pose[:3, :3].T + pose[:3, 3]
            wrong = (truth["label"] == a.cls) & said
            for inst in np.unique(truth["instance"][wrong]):
                mine = truth["instance"] == inst
                sel = wrong & mine
                returns = int((mine & (truth["range"] > 0)).sum())
                near = float(np.linalg.norm(xyz[sel], axis=1).min())
                rows.append((int(sel.sum()), record["index"], int(inst), returns, world[sel].min(0), world[sel].max(0), near))
                by_id[int(inst)] = by_id.get(int(inst), 0) + int(sel.sum())
    rows.sort(key=lambda r: -r[0])
    print(f"class {a.cls} points called structure: {sum(r[0] for r in rows)}")
    print("    fp cloud inst returns  box in the scene frame (min .. max, m)                 nearest m")
    for fp, cloud, inst, returns, lo, hi, near in rows[:a.top]:
        box = " ".join(f"{v:7.2f}" for v in lo) + " .. " + " ".join(f"{v:7.2f}" for v in hi)
        print(f"{fp:6d} {cloud:5d} {inst:4d} {returns:7d}  {box}  {near:6.1f}")
    print("per instance id over all clouds: " +
          ", ".join(f"{i}: {n}" for i, n in sorted(by_id.items(), key=lambda kv: -kv[1])[:a.top]))


if __name__ == "__main__":
    main()
