"""Trellis from Python: labelled LiDAR clouds of lattice structures as numpy arrays.

    import trellis
    cloud = trellis.read_cloud("out/eval/clouds/000000.pcd")     # one PCD, any layout
    data = trellis.Dataset("out/eval")                              # a folder trellis generate wrote
    gen = trellis.Generator("scenes/eval_reticular.yaml", seed=1)  # clouds made in-process
    cloud = gen[3]                          # equal to `trellis generate --seed 1`'s 000003.pcd
    cloud["range"], cloud.labels, cloud.pose                        # (128, 512) arrays, 4x4 pose
    pred = trellis.Segmenter("improved").segment(cloud)             # (128, 512) uint8, 1 = structure
    trellis.score([(cloud, pred)]).micro["f1"]

trellis.torch holds a PyTorch IterableDataset that streams fresh clouds (torch is optional).
Every function here calls Trellis's C++ libraries (the module trellis._trellis); their errors
arrive as trellis.Error with the library's one-line message.
"""
from trellis._trellis import Error, ScanGeometry, __version__
from trellis._paths import bundled_file
from trellis._cloud import CLASSES, Cloud, read_cloud
from trellis._dataset import Dataset
from trellis._generator import Generator
from trellis._segment import Evaluation, Segmentation, Segmenter, evaluate, score

__all__ = [
    "CLASSES", "Cloud", "Dataset", "Error", "Evaluation", "Generator", "ScanGeometry", "Segmentation",
    "Segmenter", "__version__", "bundled_file", "evaluate", "read_cloud", "score",
]
