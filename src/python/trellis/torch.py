"""PyTorch streaming of fresh clouds (needs torch: Debian's python3-torch).

    from torch.utils.data import DataLoader
    from trellis.torch import CloudStream
    stream = CloudStream("scenes/train_parallelepipeds.yaml", seed=1, count=10000)
    for batch in DataLoader(stream, batch_size=8, num_workers=2):
        batch["input"]   # (8, 4, 128, 512) float32: range (m), intensity, reflectivity, ambient
        batch["label"]   # (8, 128, 512) int64 class ids (trellis.CLASSES; 0 = no return)

Each DataLoader worker makes its own clouds in-process (a Generator per worker), from a disjoint
set of indices: worker k of n takes start + k, start + k + n, ... Cloud i is a pure function of
(scene, sensor, seed, i), so a stream is the same whatever the worker count, up to order.
"""
import itertools

try:
    import torch
    from torch.utils.data import IterableDataset, get_worker_info
except ImportError as error:  # torch is optional for the rest of the package
    raise ImportError("trellis.torch needs PyTorch (Debian 12: apt-get install python3-torch)") from error

import numpy as np

from trellis._generator import Generator

RANGE_CHANNELS = ("range", "intensity", "reflectivity", "ambient")


def range_image(cloud, channels=RANGE_CHANNELS):
    """(channels, rows, columns) float32 of an organized cloud's fields; range in metres."""
    planes = [cloud.fields[name].astype(np.float32) * (0.001 if name == "range" else 1.0) for name in channels]
    return np.stack(planes)


def range_sample(cloud, channels=RANGE_CHANNELS):
    """The default sample: {"input": (C, H, W) float32 tensor, "label": (H, W) int64, "index"}."""
    return {
        "input": torch.from_numpy(range_image(cloud, channels)),
        "label": torch.from_numpy(cloud.labels.astype(np.int64)),
        "index": cloud.index,
    }


class CloudStream(IterableDataset):
    """Clouds start .. start + count - 1 of (scene, sensor, seed), made on the fly in each
    DataLoader worker; count None streams without end. set_epoch(e) moves to the e-th next block
    of `count` indices, so every epoch sees fresh clouds. `transform(cloud)` makes the sample
    (default range_sample); generate's frame and order options pass through."""

    def __init__(self, scene, sensor=None, seed=0, count=None, start=0, *, channels=RANGE_CHANNELS,
                 transform=None, frame="sensor", order="destaggered"):
        super().__init__()
        self.scene, self.sensor, self.seed = scene, sensor, seed
        self.count, self.start, self.epoch = count, start, 0
        self.channels = tuple(channels)
        self.transform = transform
        self.frame, self.order = frame, order

    def set_epoch(self, epoch):
        if self.count is None:
            raise ValueError("set_epoch needs a count (an endless stream is always fresh)")
        self.epoch = epoch

    def indices(self, worker=0, workers=1):
        """The cloud indices worker `worker` of `workers` makes, in order."""
        first = self.start + self.epoch * (self.count or 0) + worker
        if self.count is None:
            return itertools.count(first, workers)
        return range(first, self.start + (self.epoch + 1) * self.count, workers)

    def __iter__(self):
        info = get_worker_info()
        worker, workers = (info.id, info.num_workers) if info is not None else (0, 1)
        # Made here, in the worker process: the C++ generator is not shared across processes.
        generator = Generator(self.scene, self.sensor, self.seed, frame=self.frame, order=self.order)
        for i in self.indices(worker, workers):
            cloud = generator[i]
            yield self.transform(cloud) if self.transform is not None else range_sample(cloud, self.channels)
