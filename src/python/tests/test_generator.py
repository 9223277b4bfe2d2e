"""Clouds made in-process equal what `trellis generate` writes for the same scene, sensor, seed."""
import hashlib
import os

import numpy as np
import pytest

import trellis
from conftest import COUNT, SCENE, SEED, SENSOR, SOURCE_DIR, run_cli


def assert_same_cloud(made, written):
    assert made.field_names == written.field_names
    for name in made.field_names:
        np.testing.assert_array_equal(made[name], written[name], err_msg=name)  # NaN equals NaN here
        assert made[name].dtype == written[name].dtype, name
    np.testing.assert_array_equal(made.labels, written.labels)


def sha256(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_generator_cloud_equals_the_cli_cloud(dataset_dir):
    generator = trellis.Generator(SCENE, SENSOR, SEED, count=COUNT)
    data = trellis.Dataset(dataset_dir)
    # Any order: cloud i depends on i alone.
    for i in reversed(range(COUNT)):
        made, written = generator[i], data[i]
        assert made.name == written.name and made.index == i
        assert_same_cloud(made, written)
        np.testing.assert_allclose(made.pose, written.pose, rtol=1e-8, atol=1e-9)  # the manifest keeps 9 digits
        assert made.draws.keys() == written.draws.keys()
        for key, value in made.draws.items():
            assert value == pytest.approx(written.draws[key], rel=1e-8) if isinstance(value, float) else value == written.draws[key]
        assert made.scan.rows == data.scan.rows and made.scan.elevations_deg == data.scan.elevations_deg
        assert made.scan.lidar_height == data.scan.lidar_height
    assert len(list(generator)) == COUNT


def test_written_cloud_is_byte_for_byte_the_cli_file(dataset_dir, tmp_path):
    generator = trellis.Generator(SCENE, SENSOR, SEED)
    for i in range(COUNT):
        generator.write(i, tmp_path / f"{i:06d}.pcd")
        assert sha256(tmp_path / f"{i:06d}.pcd") == sha256(dataset_dir / "clouds" / f"{i:06d}.pcd")


def test_generate_options_match_the_cli(tmp_path):
    out = tmp_path / "lidar-dense"
    run_cli("generate", "--scene", SCENE, "--sensor", SENSOR, "--count", "2", "--seed", "9", "--frame", "lidar",
            "--layout", "dense", "--out", str(out))
    generator = trellis.Generator(SCENE, SENSOR, 9, frame="lidar", layout="dense")
    data = trellis.Dataset(out)
    for i in range(2):
        made = generator[i]
        assert made.shape[0] == 1 and made.has_return.all()
        assert_same_cloud(made, data[i])
    assert generator.scan.lidar_height == 0 and data.scan.lidar_height == 0  # the lidar frame


def test_bad_input_raises_the_library_message(tmp_path):
    with pytest.raises(trellis.Error, match="frame: unknown value 'world' \\(sensor, lidar\\)"):
        trellis.Generator(SCENE, SENSOR, 1, frame="world")
    scene = tmp_path / "bad.yaml"
    scene.write_text("name: bad\nobjects:\n  - type: no_such_object\n")
    with pytest.raises(trellis.Error, match=f"^{scene}:3"):
        trellis.Generator(scene, SENSOR, 1)
    with pytest.raises(trellis.Error, match="missing.yaml"):
        trellis.Generator(tmp_path / "missing.yaml", SENSOR, 1)
    generator = trellis.Generator(SCENE, SENSOR, 1, count=2)
    with pytest.raises(IndexError):
        generator[2]
    with pytest.raises(trellis.Error, match="encoding: unknown value 'zip'"):
        generator.write(0, tmp_path / "x.pcd", "zip")
    with pytest.raises(trellis.Error, match="cannot write"):
        generator.write(0, tmp_path / "no" / "folder" / "x.pcd")


def test_ambiguous_instances_come_with_the_cloud(tmp_path):
    # The guy wires of this family are marked `ambiguous: true`: the generator and the written
    # dataset's manifest name the same instances, and (in this cloud) some of them are seen.
    scene = os.path.join(SOURCE_DIR, "scenes", "validation", "mast_triangular_warren.yaml")
    out = tmp_path / "mast"
    run_cli("generate", "--scene", scene, "--sensor", SENSOR, "--count", "1", "--seed", "3", "--out", str(out))
    made, written = trellis.Generator(scene, SENSOR, 3)[0], trellis.Dataset(out)[0]
    assert made.ambiguous_instances and made.ambiguous_instances == written.ambiguous_instances
    assert list(made.ambiguous_instances) == sorted(made.ambiguous_instances)
    assert 0 not in made.ambiguous_instances
    assert set(made.ambiguous_instances) & set(np.unique(made["instance"]).tolist())
    assert trellis.Generator(SCENE, SENSOR, SEED)[0].ambiguous_instances == ()
