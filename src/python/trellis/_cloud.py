"""One cloud as numpy arrays in its organized shape."""
import os

import numpy as np

from trellis import _trellis

# Trellis's class ids, as every dataset.yaml writes them (0 none, 1 ground, 2 structure, ...).
CLASSES = _trellis.class_names()


class Cloud:
    """One cloud: every PCD field as an array of shape (rows, columns) (a dense cloud is
    (1, points)), in the file's dtype, plus what is known about it.

    fields            {"x": float32, ..., "range": uint32 mm, "label": uint32, "instance": uint32}
    labels            semantic class ids (rows, columns) uint32 (CLASSES); the authors' layouts
                      mapped (label > 0 -> structure, else ground); None for an unlabelled cloud
    label_convention  "trellis", "authors_label", "authors_intensity" or "unlabelled"
    pose              4x4 float64 world from the cloud's frame (the manifest pose, README "Pose"),
                      when known (dataset, generator)
    draws             what the scene drew for this cloud ({"objects[0].count": 20.0, ...})
    ambiguous_instances
                      instance ids of the objects the scene marks `ambiguous: true`, ascending
                      (scenes/README.md, "Labels"; the evaluator scores them apart); () when none
                      or unknown
    scan              ScanGeometry of the sensor, when known; the segmenter uses it
    positive_classes  the dataset's classes that count as structure, when known
    name, path, index the file's stem ("000042"), its path (None if made in-process), cloud index
    """

    def __init__(self, name, fields, labels=None, label_convention="unlabelled", scan=None, pose=None,
                 draws=None, index=None, positive_classes=None, path=None, ambiguous_instances=()):
        self.name = name
        self.path = path
        self.fields = fields
        self.labels = labels
        self.label_convention = label_convention
        self.scan = scan
        self.pose = pose
        self.draws = draws if draws is not None else {}
        self.ambiguous_instances = tuple(ambiguous_instances)
        self.index = index
        self.positive_classes = positive_classes

    @property
    def shape(self):
        """(rows, columns)."""
        return self.fields["x"].shape[:2]

    @property
    def field_names(self):
        return list(self.fields)

    def __getitem__(self, field):
        return self.fields[field]

    @property
    def points(self):
        """xyz as (rows, columns, 3) float32; NaN where there is no return."""
        return np.stack([self.fields["x"], self.fields["y"], self.fields["z"]], axis=-1)

    @property
    def has_return(self):
        """(rows, columns) bool: the pixels with a return (finite xyz)."""
        return np.isfinite(self.fields["x"]) & np.isfinite(self.fields["y"]) & np.isfinite(self.fields["z"])

    @property
    def class_map(self):
        return CLASSES

    def __repr__(self):
        rows, columns = self.shape
        return f"Cloud({self.name!r}, {rows} x {columns}, fields {' '.join(self.fields)})"


def read_cloud(path):
    """Reads a PCD file: Trellis's own layout, the ICINCO 2023 authors' (PointXYZL,
    PointXYZLNormal, PointXYZI) or plain x y z. Raises trellis.Error naming the file."""
    return Cloud(**_read_parts(os.fspath(path)))


def _read_parts(path):
    """read_cloud's keyword arguments of trellis.Cloud, named by the file's stem."""
    parts = _trellis.read_cloud(path)
    parts.update(name=os.path.splitext(os.path.basename(path))[0], path=path)
    return parts
