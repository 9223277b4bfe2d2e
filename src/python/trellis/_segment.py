"""Segmenting and evaluating from Python with the C++ segmenter and evaluator."""
import json
import os

import numpy as np

from trellis import _trellis
from trellis._cloud import Cloud
from trellis._paths import bundled_file


def _config_path(config):
    """A path, or the name of a shipped config ("hybrid" -> segmenter/configs/hybrid.yaml), as
    `trellis segment --config` resolves it."""
    config = os.fspath(config)
    if "/" in config or os.path.exists(config):
        return config
    shipped = bundled_file("segmenter/configs/" + config + ("" if config.endswith(".yaml") else ".yaml"))
    return shipped if os.path.exists(shipped) else config


class Segmentation:
    """structure: (rows, columns) uint8, 1 = predicted structure (no return -> 0); stages_ms and
    total_ms: the segmenter's own clock; ground: the plane (nx, ny, nz, d) when one was found."""

    def __init__(self, structure, stages_ms, total_ms, ground):
        self.structure = structure
        self.stages_ms = stages_ms
        self.total_ms = total_ms
        self.ground = ground

    def __repr__(self):
        return f"Segmentation({int(self.structure.sum())} structure points, {self.total_ms:.1f} ms)"


class Segmenter:
    """The ICINCO 2023 segmenter with a config file or a shipped config's name (ratio, module,
    hybrid, without_coarse, without_fine, improved, improved_heavy); `implementation` overrides
    the config's (reference or fast). Thread-safe; segment() releases the GIL."""

    def __init__(self, config="hybrid", implementation=None):
        self._segmenter = _trellis.Segmenter(_config_path(config), implementation or "")

    name = property(lambda self: self._segmenter.name)
    implementation = property(lambda self: self._segmenter.implementation)
    config_yaml = property(lambda self: self._segmenter.config_yaml, doc="the resolved config as segment.yaml holds it")

    def segment(self, cloud, scan=None):
        """Segments a Cloud (with its scan geometry, when known, as `trellis segment` does for a
        dataset) or an array of points (rows, columns, 3) / (points, 3)."""
        if isinstance(cloud, Cloud):
            points, scan = cloud.points, scan if scan is not None else cloud.scan
            if cloud.shape[0] == 1:
                points = points[0]
        else:
            points = cloud
        result = self._segmenter.segment(np.asarray(points, dtype=np.float32), scan)
        structure = result["structure"]
        if isinstance(cloud, Cloud) and structure.ndim == 1:
            structure = structure.reshape(cloud.shape)
        return Segmentation(structure, result["stages_ms"], result["total_ms"], result["ground"])


class Evaluation:
    """summary: summary.json's content (micro and macro figures, confusion by class, range
    bands, ...); clouds: per-cloud confusion and figures. micro and macro are shortcuts."""

    def __init__(self, summary_json, clouds):
        self.summary = json.loads(summary_json)
        self.clouds = clouds

    micro = property(lambda self: self.summary["micro"])
    macro = property(lambda self: self.summary["macro"])

    def __repr__(self):
        return f"Evaluation({len(self.clouds)} clouds, micro F1 {self.micro['f1']})"


def _positive_text(positive):
    if positive is None or isinstance(positive, str):
        return positive
    return ",".join(str(p) for p in positive)


def evaluate(truth, pred, positive=None, range_band=5.0, out=None):
    """`trellis evaluate --truth truth --pred pred`: the same figures (positive classes from
    TRUTH/dataset.yaml unless given, e.g. ["structure", "parallelepiped"]); with `out`, also
    writes per_cloud.csv, summary.json, report.html and pictures/ there."""
    summary, clouds = _trellis.evaluate(os.fspath(truth), os.fspath(pred), _positive_text(positive),
                                        float(range_band), None if out is None else os.fspath(out))
    return Evaluation(summary, clouds)


def _predicted(prediction):
    if isinstance(prediction, Segmentation):
        return prediction.structure
    if isinstance(prediction, Cloud):  # a prediction PCD (x y z label, 1 = structure)
        return prediction.fields["label"]
    return np.asarray(prediction)


def score(pairs, positive=None, range_band=5.0):
    """Scores [(truth Cloud, prediction)] in memory with the evaluator's arithmetic; a prediction
    is a Segmentation, a prediction Cloud or an array (non-zero = structure). Positive classes:
    `positive`, else the truth clouds' dataset's, else structure."""
    clouds = []
    dataset_positive = set()
    for truth, prediction in pairs:
        if truth.labels is None:
            raise _trellis.Error(f"{truth.name}: truth cloud has no label field (only x y z), nothing to score")
        dataset_positive.add(tuple(truth.positive_classes or ("structure",)))
        clouds.append((truth.name, truth.points.reshape(-1, 3), truth.labels.reshape(-1),
                       _predicted(prediction).reshape(-1)))
    if positive is None and len(dataset_positive) == 1:
        positive = list(dataset_positive.pop())
    summary, per_cloud = _trellis.score(clouds, _positive_text(positive), float(range_band))
    return Evaluation(summary, per_cloud)
