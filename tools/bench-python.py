"""The measurement behind tools/bench-python.sh (run that, it sets PYTHONPATH)."""
import argparse
import os
import shutil
import statistics
import subprocess
import tempfile
import time

import trellis


def cli_rate(binary, scene, count, seed, out):
    shutil.rmtree(out, ignore_errors=True)
    started = time.monotonic()
    subprocess.run([binary, "generate", "--scene", scene, "--count", str(count), "--seed", str(seed), "--out", out],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return count / (time.monotonic() - started)


def generator_rate(scene, count, seed):
    started = time.monotonic()
    generator = trellis.Generator(scene, seed=seed)  # reading the scene counts, as for the CLI
    for i in range(count):
        generator[i]
    return count / (time.monotonic() - started)


def stream_rate(scene, count, seed, workers):
    from torch.utils.data import DataLoader
    from trellis.torch import CloudStream
    started = time.monotonic()
    for _ in DataLoader(CloudStream(scene, seed=seed, count=count), batch_size=None, num_workers=workers):
        pass
    return count / (time.monotonic() - started)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--trellis", required=True)
    parser.add_argument("--scene", default="scenes/eval_reticular.yaml")
    parser.add_argument("--count", type=int, default=50)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    try:
        import torch  # noqa: F401
        with_torch = True
    except ImportError:
        with_torch = False

    rates = {"cli": [], "generator": [], "stream": []}
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        for _ in range(args.repeats):  # interleaved, so load changes hit every variant alike
            rates["cli"].append(cli_rate(args.trellis, args.scene, args.count, args.seed, out))
            rates["generator"].append(generator_rate(args.scene, args.count, args.seed))
            if with_torch:
                rates["stream"].append(stream_rate(args.scene, args.count, args.seed, args.workers))

    median = {k: statistics.median(v) for k, v in rates.items() if v}
    print(f"scene {os.path.basename(args.scene)}: {args.count} clouds per run, seed {args.seed}, "
          f"medians of {args.repeats} interleaved runs (each includes reading the scene)")
    print(f"  trellis generate (CLI, all cores, PCD + manifest) : {median['cli']:7.1f} clouds/s")
    print(f"  trellis.Generator[i] in-process (numpy fields)    : {median['generator']:7.1f} clouds/s"
          f"  ({median['generator'] / median['cli']:.2f} x CLI)")
    if with_torch:
        print(f"  trellis.torch.CloudStream, {args.workers} DataLoader workers  : {median['stream']:7.1f} clouds/s"
              f"  ({median['stream'] / median['cli']:.2f} x CLI)")
    else:
        print("  trellis.torch.CloudStream: skipped (no torch)")


if __name__ == "__main__":
    main()
