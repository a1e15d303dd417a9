"""The result store: atomic HDF5 with units on every dataset, MCAP readable by the mcap reader."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest
import scipy.sparse as sp
from mcap.reader import make_reader

from flexarm.pipeline.store import result_schema as rs
from flexarm.pipeline.store.hdf5 import ResultData, read_csr, write_result
from flexarm.pipeline.store.mcap_writer import rotation_to_quaternion, write_mcap
from flexarm.pipeline.store.units import unit_strings


def test_hdf5_roundtrip_units_and_attrs(tmp_path):
    data = ResultData()
    data.add(rs.KIN_Q, np.arange(6.0).reshape(3, 2))
    data.add(rs.ROBOT_JOINT_TYPES, ["R", "R"])
    k = sp.random(5, 5, density=0.4, random_state=0, format="csr")
    data.add(rs.FE_K, k)
    data.set_attrs("/robot", name="r", n_joints=2)
    data.set_attrs("/timing", kinematics_s=0.5)
    path = write_result(tmp_path, data, "complete", root_attrs={"config_yaml": "a: 1"})
    assert path.name == "result.h5"
    assert [p.name for p in tmp_path.iterdir()] == ["result.h5"]  # no temporary left behind
    with h5py.File(path) as f:
        assert f.attrs["status"] == "complete" and f.attrs["config_yaml"] == "a: 1"
        assert f["/kinematics/q"].attrs["units"] == "rad"
        np.testing.assert_array_equal(f["/kinematics/q"][()], np.arange(6.0).reshape(3, 2))
        assert [s.decode() for s in f["/robot/joint_types"][()]] == ["R", "R"]
        assert unit_strings(f["/fe/K/data"].attrs["units"]) == ["N/m", "N", "N*m"]
        assert (read_csr(f["/fe/K"]) != k).nnz == 0
        assert f["/robot"].attrs["n_joints"] == 2
        assert f["/timing"].attrs["kinematics_s"] == 0.5
        for name, obj in f.items():
            def check(n, o):
                if isinstance(o, h5py.Dataset):
                    assert "units" in o.attrs, n
            obj.visititems(check) if isinstance(obj, h5py.Group) else None


def test_hdf5_write_failure_leaves_no_file(tmp_path):
    data = ResultData()
    data.add(rs.KIN_MESSAGES, np.array([object()], dtype=object))  # not storable
    with pytest.raises(Exception):
        write_result(tmp_path, data, "complete")
    assert list(tmp_path.iterdir()) == []


def test_only_declared_datasets_of_the_declared_shape_are_added():
    data = ResultData()
    with pytest.raises(KeyError, match="not a declared result dataset"):
        data.add("/kinematics/nothing", np.zeros(3))
    with pytest.raises(ValueError, match="declared float with dims"):
        data.add(rs.KIN_Q, np.zeros(3))
    with pytest.raises(ValueError, match="declared bool"):
        data.add(rs.KIN_SUCCESS, np.zeros(3))
    with pytest.raises(ValueError, match="fill the path"):
        data.add(rs.REDUCTION_N_RETAINED, np.array([3]))
    data.add(rs.REDUCTION_N_RETAINED.at("cms"), np.array([3]))
    data.add("/reduction/guyan/frequencies_hz", np.ones((1, 2)))
    assert set(data.datasets) == {"/reduction/cms/n_retained", "/reduction/guyan/frequencies_hz"}


def test_quaternion_of_known_rotations():
    np.testing.assert_allclose(rotation_to_quaternion(np.eye(3)), [0, 0, 0, 1])
    rz = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]])
    np.testing.assert_allclose(rotation_to_quaternion(rz), [0, 0, np.sqrt(0.5), np.sqrt(0.5)])
    rx180 = np.diag([1.0, -1, -1])
    np.testing.assert_allclose(np.abs(rotation_to_quaternion(rx180)), [1, 0, 0, 0], atol=1e-15)


def test_mcap_channels_are_readable(tmp_path):
    t = np.array([0.0, 0.1, 0.2])
    q = np.random.default_rng(0).normal(size=(3, 2))
    poses = np.tile(np.eye(4), (3, 1, 1))
    epoch = 1_700_000_000_000_000_000
    write_mcap(tmp_path, t, ["a", "b"], q=q, qd=q, qdd=q, poses=poses,
               t_tip=np.array([0.0, 0.05]), tip=np.zeros((2, 3)), start_ns=epoch)
    with open(tmp_path / "result.mcap", "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        topics = {c.topic: c for c in summary.channels.values()}
        assert set(topics) == {"/joint_states", "/end_effector", "/tip_deflection", "/tool_pose"}
        assert all(summary.schemas[topics[c].schema_id].encoding == "jsonschema"
                   for c in ("/joint_states", "/end_effector", "/tip_deflection"))
        msgs = [(ch.topic, m.log_time, json.loads(m.data)) for _, ch, m in reader.iter_messages()
                if ch.message_encoding == "json"]
    js = [m for m in msgs if m[0] == "/joint_states"]
    assert [m[1] - epoch for m in js] == [0, 100_000_000, 200_000_000]
    np.testing.assert_allclose(js[1][2]["position"], q[1])
    assert sum(m[0] == "/tip_deflection" for m in msgs) == 2
