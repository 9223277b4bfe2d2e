#!/usr/bin/python3
"""Trains a tiny range-image network for a few steps on clouds streamed from a scene, made on
the fly by DataLoader workers, and prints the loss. No dataset is written.

    PYTHONPATH=build/python /usr/bin/python3 src/python/examples/train_range_net.py \
        --scene scenes/train_parallelepipeds.yaml --steps 20 --batch 4 --workers 2
"""
import argparse
import itertools
import time

import torch
from torch.utils.data import DataLoader

import trellis
from trellis.torch import RANGE_CHANNELS, CloudStream


def tiny_net(channels, classes):
    """Three convolutions over the range image: per-pixel class scores."""
    return torch.nn.Sequential(
        torch.nn.Conv2d(channels, 16, 3, padding=1), torch.nn.ReLU(),
        torch.nn.Conv2d(16, 16, 3, padding=2, dilation=2), torch.nn.ReLU(),
        torch.nn.Conv2d(16, classes, 1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="scenes/train_parallelepipeds.yaml")
    parser.add_argument("--sensor", default=None, help="default: sensors/os1-128.yaml")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--batch", type=int, default=4)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()

    torch.manual_seed(args.seed)
    # Endless: every batch is fresh clouds; each worker fills whole batches from its own indices.
    stream = CloudStream(args.scene, args.sensor, seed=args.seed)
    loader = DataLoader(stream, batch_size=args.batch, num_workers=args.workers)
    net = tiny_net(len(RANGE_CHANNELS), len(trellis.CLASSES))
    optimizer = torch.optim.Adam(net.parameters(), lr=1e-2)
    # Class 0 marks pixels without a return: nothing to learn there.
    loss_of = torch.nn.CrossEntropyLoss(ignore_index=0)
    started = time.monotonic()
    for step, batch in enumerate(itertools.islice(loader, args.steps), 1):
        inputs = batch["input"]
        inputs = inputs / inputs.flatten(2).amax(dim=2).clamp(min=1.0)[:, :, None, None]  # each channel to [0, 1]
        loss = loss_of(net(inputs), batch["label"])
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        print(f"step {step:3d}  clouds {batch['index'].tolist()}  loss {loss.item():.4f}", flush=True)
    print(f"{args.steps} steps of {args.batch} fresh clouds in {time.monotonic() - started:.1f} s")


if __name__ == "__main__":
    main()
