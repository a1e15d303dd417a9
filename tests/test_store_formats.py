"""Result files open in users' tools: xarray (named dims), pint (every unit), Foxglove (schemas).

The HDF5 checks run a real (small) pipeline run of the Stanford arm — revolute and prismatic
joints, so joint-typed datasets carry per-column units — and of the T3R3 modal/reduction stages.
The MCAP checks decode the protobuf channels with the classes of ``foxglove-schemas-protobuf``
itself, so a schema that differs from the published one fails.
"""

from __future__ import annotations

import h5py
import numpy as np
import pytest

xr = pytest.importorskip("xarray")
pint = pytest.importorskip("pint")
pytest.importorskip("h5netcdf")
fg_pose = pytest.importorskip("foxglove_schemas_protobuf.PoseInFrame_pb2")

from foxglove_schemas_protobuf.FrameTransforms_pb2 import FrameTransforms  # noqa: E402
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate  # noqa: E402
from mcap.reader import make_reader  # noqa: E402

from flexarm.pipeline.reporting.runs import compose_config  # noqa: E402
from flexarm.pipeline.runner import run  # noqa: E402
from flexarm.pipeline.store.foxglove import rotation_to_quaternion  # noqa: E402
from flexarm.pipeline.store.mcap_writer import PROTOBUF_CHANNELS, write_mcap  # noqa: E402
from flexarm.pipeline.store.units import unit_attrs, unit_strings  # noqa: E402

UREG = pint.UnitRegistry()


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    out = {}
    for name, overrides in {
        # no rate limits: the Stanford arm's default limits make one shaft sample 'partial'
        "stanford": ["robot=stanford", "task=stepped_shaft", "stages=[task,kinematics]",
                     "rates.use_rate_limits=false"],
        "t3r3_modal": ["experiment=table_3_8", "reduction=cms", "reduction.n_retained=[8,10]",
                       "modal.frf={f_min: 0, n_frequencies: 20, damping_ratio: 0.02}",
                       "modal.node_modes=true"],
        "t3r3_transient": ["experiment=fig_3_4", "stages=[task,kinematics,transient,constrained]",
                           "constrained.constraints=[{target: tip, axis: z, lower: -1.0, upper: 1.0}]"],
    }.items():
        cfg = compose_config(overrides + ["progress=false"])
        out[name] = run(cfg, tmp_path_factory.mktemp(name))
    return out


def _datasets(path):
    """(name, attrs) of every dataset, and of every group that has a ``units`` attribute (CSR)."""
    found = []
    with h5py.File(path) as f:
        f.visititems(lambda n, o: found.append((n, dict(o.attrs)))
                     if isinstance(o, h5py.Dataset) or "units" in o.attrs else None)
    return found


@pytest.mark.parametrize("which", ["stanford", "t3r3_modal", "t3r3_transient"])
def test_every_unit_parses_with_pint(results, which):
    seen = set()
    for name, attrs in _datasets(results[which]):
        assert "units" in attrs, name
        for u in unit_strings(attrs["units"]):
            UREG.parse_units(u)  # raises on "rad|m (per joint type)" and the like
            seen.add(u)
    assert {"rad", "s", "m"} <= seen


def test_mixed_joint_units_are_per_column(results):
    with h5py.File(results["stanford"]) as f:
        types = [t.decode() for t in f["/robot/joint_types"][()]]
        for path, unit_r, unit_p in (("/kinematics/q", "rad", "m"), ("/kinematics/qd", "rad/s", "m/s")):
            units = unit_strings(f[path].attrs["units"])
            assert units == [unit_p if t == "P" else unit_r for t in types]
            assert f[path].attrs["units_axis"] == "joint"
    assert "P" in types


def test_xarray_opens_groups_with_named_dims(results):
    kin = xr.open_dataset(results["stanford"], group="kinematics", engine="h5netcdf")
    assert kin["q"].dims == ("sample", "joint")
    assert kin["tool_pose"].dims == ("sample", "row", "col")
    with h5py.File(results["stanford"]) as f:
        names = [n.decode() for n in f["/robot/joint_names"][()]]
        np.testing.assert_array_equal(kin["time"].values, f["/task/t"][()])
        np.testing.assert_array_equal(kin["q"].values, f["/kinematics/q"][()])
    assert list(kin["joint"].values) == names
    task = xr.open_dataset(results["stanford"], group="task", engine="h5netcdf")
    assert task["position"].dims == ("sample", "axis") and list(task["axis"].values) == ["x", "y", "z"]
    modal = xr.open_dataset(results["t3r3_modal"], group="modal", engine="h5netcdf")
    assert modal["frequencies_hz"].dims == ("config", "mode")
    assert list(modal["mode"].values) == list(range(1, 7))
    assert modal["compliance"].dims == ("config", "response", "load")
    assert modal["frf"].dims == ("config", "frf_hz", "response", "load") and modal.sizes["frf_hz"] == 20
    with h5py.File(results["t3r3_modal"]) as f:
        grid = np.array(unit_strings(f["/modal/compliance"].attrs["units"])).reshape(6, 6)
    # compliance blocks: translation per force, rotation per moment, and the two mixed blocks
    for (i, j), unit in {(0, 0): "m/N", (4, 4): "rad/(N*m)", (1, 5): "m/(N*m)", (5, 1): "rad/N"}.items():
        assert UREG.parse_units(grid[i, j]) == UREG.parse_units(unit), (i, j, grid[i, j])
    red = xr.open_dataset(results["t3r3_modal"], group="reduction/cms", engine="h5netcdf")
    assert red["frequencies_hz"].dims == ("n_retained", "mode")
    assert list(red["n_retained"].values) == [8, 10]
    tr = xr.open_dataset(results["t3r3_transient"], group="transient", engine="h5netcdf")
    assert tr["tip_displacement"].dims == ("time", "axis") and tr["q"].dims == ("time", "joint")
    np.testing.assert_allclose(np.diff(tr["time"].values), 0.01495)
    con = xr.open_dataset(results["t3r3_transient"], group="constrained", engine="h5netcdf")
    assert con["tip_displacement"].dims == ("time", "axis") and con["active"].dims[0] == "time"
    fe = xr.open_dataset(results["t3r3_modal"], group="fe", engine="h5netcdf")
    assert fe["free_dofs"].dims == ("dof",) and fe.sizes["dof"] == 66
    # pandas: one call from a dataset to a frame with the dims as index
    frame = kin["q"].to_pandas()
    assert list(frame.columns) == names and frame.index.name == "sample"


def test_provenance_next_to_timings(results):
    with h5py.File(results["t3r3_modal"]) as f:
        assert f.attrs["git_dirty"] in (True, False)
        assert len(f.attrs["fingerprint"]) == 40
        timing = f["/timing"].attrs
        assert timing["machine_cores"] >= 1 and timing["machine_cpu"]
        assert "modal_s" in timing


@pytest.mark.parametrize("units, shape, types, axis, expected", [
    ("rad|m", (5, 3), ["R", "P", "R"], "", {"units": ["rad", "m", "rad"], "units_axis": "joint"}),
    ("rad/s|m/s", (5, 2), ["R", "R"], "", {"units": "rad/s"}),
    ("m/s (rows 0-2), rad/s (rows 3-5)", (5, 6), None, "",
     {"units": ["m/s"] * 3 + ["rad/s"] * 3, "units_axis": "twist"}),
    ("m/s (rows 0-2), rad/s (rows 3-5)", (5, 3), None, "", {"units": "m/s"}),
    ("rad,m,m,rad", (6, 4), None, "dh_param", {"units": ["rad", "m", "m", "rad"],
                                               "units_axis": "dh_param"}),
    ("m/s^2", (4,), None, "", {"units": "m/s^2"}),
])
def test_unit_translation(units, shape, types, axis, expected):
    assert unit_attrs(units, shape, types, axis) == expected


def test_every_declared_unit_parses():
    """Each declaration's unit spec gives units pint parses, for its own number of axes."""
    from flexarm.pipeline.store.result_schema import DATASETS

    for ds in DATASETS:
        shape = tuple(6 if d in ("axis|twist", "response", "load", "component") else 4
                      if d == "dh_param" else 3 for d in ds.dims)
        attrs = unit_attrs(ds.units, shape, None, ds.units_axis)
        for u in unit_strings(attrs["units"]):
            if u:
                UREG.parse_units(u)


def _frames(n_samples, rng):
    """Random rigid frames (n_samples, 3, 4, 4)."""
    out = np.tile(np.eye(4), (n_samples, 3, 1, 1))
    for k in range(n_samples):
        for i in range(3):
            a = rng.normal(size=(3, 3))
            qm, r = np.linalg.qr(a)
            out[k, i, :3, :3] = qm * np.sign(np.linalg.det(qm))
            out[k, i, :3, 3] = rng.normal(size=3)
    return out


def _quat_to_matrix(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def test_mcap_foxglove_channels_decode_with_the_published_schemas(tmp_path):
    rng = np.random.default_rng(1)
    frames = _frames(4, rng)
    tool = frames[:, -1] @ np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1.0]])
    t = np.array([0.0, 0.1, 0.2, 0.3])
    epoch = 1_765_000_000_000_000_000
    write_mcap(tmp_path, t, ["a", "b"], q=rng.normal(size=(4, 2)), poses=tool, link_frames=frames,
               start_ns=epoch)
    decoded: dict[str, list] = {}
    with open(tmp_path / "result.mcap", "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        for ch in summary.channels.values():
            schema = summary.schemas[ch.schema_id]
            if ch.topic in PROTOBUF_CHANNELS:
                assert schema.encoding == "protobuf" and ch.message_encoding == "protobuf"
                assert schema.name == PROTOBUF_CHANNELS[ch.topic].DESCRIPTOR.full_name
        assert {"/tool_pose", "/tf", "/arm"} <= {c.topic for c in summary.channels.values()}
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
        assert int(meta["flexarm"]["start_ns"]) == epoch
        cls = {"/tool_pose": fg_pose.PoseInFrame, "/tf": FrameTransforms, "/arm": SceneUpdate}
        for _, ch, m in reader.iter_messages(topics=list(cls)):
            decoded.setdefault(ch.topic, []).append((m.log_time, cls[ch.topic].FromString(m.data)))
    assert [lt - epoch for lt, _ in decoded["/tool_pose"]] == [0, 100_000_000, 200_000_000, 300_000_000]
    for k, (lt, msg) in enumerate(decoded["/tool_pose"]):
        assert msg.frame_id == "world"
        assert msg.timestamp.seconds * 10**9 + msg.timestamp.nanos == lt
        p = msg.pose.position
        np.testing.assert_allclose([p.x, p.y, p.z], tool[k, :3, 3])
        o = msg.pose.orientation
        np.testing.assert_allclose(_quat_to_matrix([o.x, o.y, o.z, o.w]), tool[k, :3, :3], atol=1e-12)
    # the frame tree composes back to the world poses (an independent product of the transforms)
    for k, (_, msg) in enumerate(decoded["/tf"]):
        chain = [(tr.parent_frame_id, tr.child_frame_id) for tr in msg.transforms]
        assert chain == [("world", "link0"), ("link0", "link1"), ("link1", "link2"), ("link2", "tool")]
        T = np.eye(4)
        for i, tr in enumerate(msg.transforms):
            rel = np.eye(4)
            rel[:3, :3] = _quat_to_matrix([tr.rotation.x, tr.rotation.y, tr.rotation.z, tr.rotation.w])
            rel[:3, 3] = [tr.translation.x, tr.translation.y, tr.translation.z]
            T = T @ rel
            np.testing.assert_allclose(T, frames[k, i] if i < 3 else tool[k], atol=1e-9)
    line = decoded["/arm"][0][1].entities[0].lines[0]
    np.testing.assert_allclose([[p.x, p.y, p.z] for p in line.points],
                               np.vstack([frames[0, :, :3, 3], tool[0, :3, 3]]))


def test_quaternion_roundtrip_random_rotations():
    rng = np.random.default_rng(2)
    for _ in range(50):
        qm, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        qm *= np.sign(np.linalg.det(qm))
        np.testing.assert_allclose(_quat_to_matrix(rotation_to_quaternion(qm)), qm, atol=1e-12)


def test_pipeline_run_mcap_has_the_link_frame_tree(results):
    """A real run: /tf holds world → link0 … link_n → tool, composing to the stored tool pose."""
    run_dir = results["stanford"].parent
    with h5py.File(results["stanford"]) as f:
        tool = f["/kinematics/tool_pose"][()]
        n = int(f["/robot"].attrs["n_joints"])
    with open(run_dir / "result.mcap", "rb") as fh:
        msgs = [FrameTransforms.FromString(m.data)
                for _, _, m in make_reader(fh).iter_messages(topics=["/tf"])]
    assert len(msgs) == len(tool)
    for k in (0, len(tool) // 2, len(tool) - 1):
        T = np.eye(4)
        for tr in msgs[k].transforms:
            rel = np.eye(4)
            rel[:3, :3] = _quat_to_matrix([tr.rotation.x, tr.rotation.y, tr.rotation.z, tr.rotation.w])
            rel[:3, 3] = [tr.translation.x, tr.translation.y, tr.translation.z]
            T = T @ rel
        assert len(msgs[k].transforms) == n + 2 and msgs[k].transforms[-1].child_frame_id == "tool"
        np.testing.assert_allclose(T, tool[k], atol=1e-9)


@pytest.mark.parametrize("which", ["stanford", "t3r3_modal", "t3r3_transient"])
def test_every_dataset_is_declared_with_its_dims(results, which):
    """Each dataset of a real run is declared in the schema, with the dims xarray reads."""
    from flexarm.pipeline.store.result_schema import DIMS, lookup

    checked = 0
    with h5py.File(results[which]) as f:
        datasets = []
        f.visititems(lambda n, o: datasets.append(o) if isinstance(o, h5py.Dataset) else None)
        for ds in datasets:
            name = ds.name.rsplit("/", 1)[1]
            if ds.is_scale or (name in DIMS and ds.ndim == 1) or ds.parent.attrs.get("format") \
                    == "csr" or name.endswith(tuple(f"_dim{i}" for i in range(4))):
                continue
            declared = lookup(ds.name)
            dims = tuple(d[0].name.rsplit("/", 1)[1] if len(d) else "" for d in ds.dims)
            want = tuple(("twist" if n == 6 else "axis") if d == "axis|twist" else d
                         for d, n in zip(declared.dims, ds.shape))
            assert dims == want or ds.name == "/constrained/reaction", (ds.name, dims, want)
            checked += 1
    assert checked >= 10
