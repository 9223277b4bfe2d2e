"""Segmenting and evaluating from Python give the CLI's labels and figures."""
import json

import numpy as np
import pytest

import trellis
from conftest import SCENE, SENSOR, SEED, run_cli


def test_segment_equals_trellis_segment(dataset_dir, prediction_dir):
    segmenter = trellis.Segmenter("hybrid")
    assert segmenter.name == "hybrid" and segmenter.implementation == "fast"
    predictions = trellis.Dataset(prediction_dir)
    for truth, written in zip(trellis.Dataset(dataset_dir), predictions):
        result = segmenter.segment(truth)
        assert result.structure.shape == (128, 512) and result.structure.dtype == np.uint8
        np.testing.assert_array_equal(result.structure, written["label"])
        assert result.structure.sum() > 0 and "total" not in result.stages_ms and result.total_ms > 0


def test_segment_a_generated_cloud_like_its_file(dataset_dir):
    segmenter = trellis.Segmenter("improved")
    made = trellis.Generator(SCENE, SENSOR, SEED)[1]
    read = trellis.Dataset(dataset_dir)[1]
    np.testing.assert_array_equal(segmenter.segment(made).structure, segmenter.segment(read).structure)


def test_evaluate_equals_trellis_evaluate(dataset_dir, prediction_dir, tmp_path):
    cli_out, py_out = tmp_path / "cli", tmp_path / "py"
    run_cli("evaluate", "--truth", str(dataset_dir), "--pred", str(prediction_dir), "--out", str(cli_out))
    result = trellis.evaluate(dataset_dir, prediction_dir, out=py_out)
    written = json.loads((cli_out / "summary.json").read_text())
    assert result.summary == written
    assert (py_out / "summary.json").read_bytes() == (cli_out / "summary.json").read_bytes()
    assert 0 < result.micro["f1"] <= 1 and result.micro["tp"] > 0
    assert [c["name"] for c in result.clouds] == ["000000", "000001", "000002"]
    assert sum(c["tp"] for c in result.clouds) == result.micro["tp"]


def test_score_in_memory_equals_evaluate(dataset_dir, prediction_dir):
    data = trellis.Dataset(dataset_dir)
    segmenter = trellis.Segmenter("hybrid")
    in_memory = trellis.score([(cloud, segmenter.segment(cloud)) for cloud in data])
    from_files = trellis.evaluate(dataset_dir, prediction_dir)
    for key in ("tp", "fp", "tn", "fn", "precision", "recall", "f1", "iou", "accuracy"):
        assert in_memory.micro[key] == from_files.micro[key], key
    assert in_memory.macro == from_files.macro
    # Prediction clouds read back score the same.
    read_back = trellis.score(zip(data, trellis.Dataset(prediction_dir)))
    assert read_back.micro == in_memory.micro
    # Everything predicted structure: recall 1.
    everything = trellis.score([(data[0], np.ones(data[0].shape, np.uint8))])
    assert everything.micro["recall"] == 1.0 and everything.micro["fn"] == 0


def test_segment_and_evaluate_errors(dataset_dir, tmp_path):
    with pytest.raises(trellis.Error, match="no_such_config"):
        trellis.Segmenter("no_such_config")
    with pytest.raises(trellis.Error, match="points must be an array of shape"):
        trellis.Segmenter("hybrid").segment(np.zeros((4, 2), np.float32))
    with pytest.raises(trellis.Error, match="prediction"):
        trellis.evaluate(dataset_dir, tmp_path)
    cloud = trellis.Dataset(dataset_dir)[0]
    with pytest.raises(trellis.Error, match="000000"):
        trellis.score([(cloud, np.zeros(10, np.uint8))])
