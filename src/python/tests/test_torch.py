"""The PyTorch stream: disjoint, deterministic clouds from DataLoader workers."""
import os
import subprocess
import sys

import numpy as np
import pytest

torch = pytest.importorskip("torch")
from torch.utils.data import DataLoader  # noqa: E402

import trellis  # noqa: E402
from trellis.torch import CloudStream, range_image  # noqa: E402
from conftest import SCENE, SENSOR, SOURCE_DIR  # noqa: E402


def test_workers_take_disjoint_indices():
    stream = CloudStream(SCENE, SENSOR, seed=3, count=10, start=100)
    parts = [list(stream.indices(k, 3)) for k in range(3)]
    assert sorted(sum(parts, [])) == list(range(100, 110))
    stream.set_epoch(2)
    assert list(stream.indices(0, 1)) == list(range(120, 130))


def test_dataloader_workers_stream_the_generator_clouds():
    stream = CloudStream(SCENE, SENSOR, seed=3, count=4)
    samples = list(DataLoader(stream, batch_size=None, num_workers=2))
    assert sorted(int(s["index"]) for s in samples) == [0, 1, 2, 3]
    generator = trellis.Generator(SCENE, SENSOR, 3)
    for sample in samples:
        cloud = generator[int(sample["index"])]
        assert sample["input"].shape == (4, 128, 512) and sample["input"].dtype == torch.float32
        np.testing.assert_array_equal(sample["input"].numpy(), range_image(cloud))
        np.testing.assert_array_equal(sample["label"].numpy(), cloud.labels.astype(np.int64))


def test_example_trains_and_prints_the_loss():
    example = os.path.join(SOURCE_DIR, "src", "python", "examples", "train_range_net.py")
    done = subprocess.run([sys.executable, example, "--scene", SCENE, "--sensor", SENSOR, "--steps", "3",
                           "--batch", "2", "--workers", "2"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    losses = [float(line.split("loss")[1]) for line in done.stdout.splitlines() if " loss " in line]
    assert len(losses) == 3 and all(np.isfinite(losses))
