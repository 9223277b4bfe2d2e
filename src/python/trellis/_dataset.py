"""A dataset folder as `trellis generate` writes it, cloud by cloud."""
import collections.abc
import os

from trellis import _trellis
from trellis._cloud import CLASSES, Cloud, _read_parts


class Dataset(collections.abc.Sequence):
    """The clouds of a folder in name order (DIR/clouds/*.pcd, else DIR/*.pcd), each with its
    manifest record's pose and draws and the sensor's scan geometry from DIR/dataset.yaml.

    info              DIR/dataset.yaml as a dict (scene, sensor, seed, frame, ...), None without it
    records           DIR/manifest.jsonl's records (index, files and sha256, pose, draws, counts)
    class_map         {id: name} (dataset.yaml's `classes`, checked against Trellis's)
    positive_classes  the classes counted as structure in this dataset's binary task
    scan              ScanGeometry of the recorded sensor in the recorded frame, or None
    """

    def __init__(self, folder):
        self.folder = os.fspath(folder)
        self.info = _trellis.dataset_info(self.folder)
        self.paths = _trellis.list_clouds(self.folder)
        self.records = _trellis.manifest_records(self.folder)
        self.scan = _trellis.dataset_scan_geometry(self.folder)
        self.class_map = CLASSES
        self.positive_classes = self.info["positive_classes"] if self.info else None
        self._record_of = {file: record for record in self.records for file in record["files"]}

    def __len__(self):
        return len(self.paths)

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        path = self.paths[i]
        parts = _read_parts(path)
        if self.scan is not None:
            parts["scan"] = self.scan
        record = self._record_of.get(os.path.relpath(path, self.folder).replace(os.sep, "/"))
        if record is not None:
            parts.update(pose=record["pose"], draws=record["draws"], index=record["index"],
                         ambiguous_instances=record["ambiguous_instances"])
        return Cloud(**parts, positive_classes=self.positive_classes)

    def __repr__(self):
        return f"Dataset({self.folder!r}, {len(self)} clouds)"
