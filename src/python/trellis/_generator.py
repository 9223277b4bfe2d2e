"""Clouds made in-process from a scene and a sensor file."""
import itertools
import os

from trellis import _trellis
from trellis._cloud import Cloud
from trellis._paths import bundled_file


class Generator:
    """Generator(scene, sensor, seed)[i] is cloud i of `trellis generate --scene scene --sensor
    sensor --seed seed`: the same fields, values, pose and draws, made without touching the disk.
    Any index can be asked for in any order (cloud i is a pure function of (scene, sensor, seed,
    i)); `count` only bounds len() and iteration. frame, layout and order are generate's options.
    """

    def __init__(self, scene, sensor=None, seed=0, *, count=None, frame="sensor", layout="organized",
                 order="destaggered"):
        self.scene = os.fspath(scene)
        self.sensor = os.fspath(sensor) if sensor is not None else bundled_file("sensors/os1-128.yaml")
        self.seed = seed
        self.count = count
        self._generator = _trellis.Generator(self.scene, self.sensor, seed, frame, layout, order)

    @property
    def scan(self):
        """The sensor's ScanGeometry in the clouds' frame."""
        return self._generator.scan

    @property
    def scene_name(self):
        return self._generator.scene_name

    @property
    def sensor_name(self):
        return self._generator.sensor_name

    def _index(self, i):
        if i < 0 and self.count is not None:
            i += self.count
        if i < 0 or (self.count is not None and i >= self.count):
            raise IndexError(f"cloud index {i} out of range (count {self.count})")
        return i

    def __getitem__(self, i):
        if isinstance(i, slice):
            if self.count is None and i.stop is None:
                raise ValueError("a slice of an unbounded Generator needs a stop")
            return [self[j] for j in range(*i.indices(self.count if self.count is not None else i.stop))]
        return Cloud(**self._generator.cloud(self._index(i)))

    def write(self, i, path, encoding="binary"):
        """Writes cloud i as a PCD file, byte for byte as `trellis generate` writes it."""
        self._generator.write(self._index(i), os.fspath(path), encoding)

    def __len__(self):
        if self.count is None:
            raise TypeError("Generator without count has no length")
        return self.count

    def __iter__(self):
        indices = range(self.count) if self.count is not None else itertools.count()
        return (self[i] for i in indices)

    def __repr__(self):
        return f"Generator({self.scene!r}, {self.sensor!r}, seed={self.seed})"
