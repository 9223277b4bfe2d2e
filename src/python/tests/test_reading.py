"""Clouds and dataset folders read into numpy in their organized shape."""
import json

import numpy as np
import pytest

import trellis
from conftest import COUNT, SEED

OUSTER_FIELDS = {"x": np.float32, "y": np.float32, "z": np.float32, "intensity": np.float32, "t": np.uint32,
                 "reflectivity": np.uint16, "ring": np.uint16, "ambient": np.uint16, "range": np.uint32,
                 "label": np.uint32, "instance": np.uint32}


def test_every_field_is_a_rows_by_columns_array(dataset_dir):
    cloud = trellis.read_cloud(dataset_dir / "clouds" / "000000.pcd")
    assert cloud.field_names == list(OUSTER_FIELDS)
    for name, dtype in OUSTER_FIELDS.items():
        assert cloud[name].shape == (128, 512), name
        assert cloud[name].dtype == dtype, name
    assert cloud.label_convention == "trellis"
    np.testing.assert_array_equal(cloud.labels, cloud["label"])
    assert cloud.points.shape == (128, 512, 3)
    # Row r is beam r (ring), so the shape is the sensor's, not a flattened list.
    hit = cloud.has_return
    assert 0.3 < hit.mean() < 1.0
    rows = np.broadcast_to(np.arange(128)[:, None], (128, 512))
    np.testing.assert_array_equal(cloud["ring"][hit], rows[hit])
    # The range field is the distance in mm from the lidar origin, not zero where there is a return.
    assert (cloud["range"][hit] > 0).all() and (cloud["range"][~hit] == 0).all()
    assert cloud.pose is None and cloud.scan is None  # a lone file knows neither


def test_dataset_gives_pose_draws_labels_and_class_map(dataset_dir):
    data = trellis.Dataset(dataset_dir)
    assert len(data) == COUNT
    assert data.info["seed"] == SEED and data.info["count"] == COUNT and data.info["frame"] == "sensor"
    assert data.class_map == {0: "none", 1: "ground", 2: "structure", 3: "parallelepiped", 4: "tree", 5: "robot",
                              6: "other"}
    assert data.positive_classes == ["structure"]
    assert data.scan.rows == 128 and data.scan.columns == 512 and len(data.scan.elevations_deg) == 128
    lines = [json.loads(line) for line in open(dataset_dir / "manifest.jsonl")]
    by_index = {line["index"]: line for line in lines}
    for i, cloud in enumerate(data):
        assert cloud.index == i and cloud.name == f"{i:06d}"
        assert cloud.pose.shape == (4, 4)
        record = by_index[i]
        # manifest.jsonl's sensor_pose: the row-major world-from-sensor matrix.
        np.testing.assert_allclose(cloud.pose, np.array(record["sensor_pose"]).reshape(4, 4), rtol=1e-8, atol=1e-9)
        assert cloud.scan is data.scan
        assert set(np.unique(cloud.labels)) <= set(data.class_map)
        counts = data.records[[r["index"] for r in data.records].index(i)]["points_per_class"]
        assert counts["structure"] == int((cloud.labels == 2).sum())
    assert [c.name for c in data[1:]] == ["000001", "000002"]


def test_authors_layout_labels_are_mapped(tmp_path):
    path = tmp_path / "authors.pcd"
    path.write_text("VERSION .7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 3\n"
                    "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n1 0 0 0\n2 0 0 7\n3 0 0 1\n")
    cloud = trellis.read_cloud(path)
    assert cloud.shape == (1, 3) and cloud.label_convention == "authors_label"
    np.testing.assert_array_equal(cloud.labels, [[1, 2, 2]])  # 0 -> ground, > 0 -> structure
    np.testing.assert_array_equal(cloud["label"], [[0, 7, 1]])


def test_bad_files_raise_the_library_message(tmp_path):
    missing = tmp_path / "missing.pcd"
    with pytest.raises(trellis.Error, match=f"^{missing}: no such cloud file$"):
        trellis.read_cloud(missing)
    broken = tmp_path / "broken.pcd"
    broken.write_bytes(b"VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100\nHEIGHT 1\n"
                       b"POINTS 100\nDATA binary\n\x00\x00")
    with pytest.raises(trellis.Error, match=f"^{broken}: "):
        trellis.read_cloud(broken)
    with pytest.raises(trellis.Error, match="no such folder"):
        trellis.Dataset(tmp_path / "nothing")
