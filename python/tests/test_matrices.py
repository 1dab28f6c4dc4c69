"""``skewwind.matrices`` equals ``skewwind matrices`` (the CLI's JSON) bit for bit, and
broadcasts with the broadcast axes first."""

from __future__ import annotations

import numpy as np
import pytest

import skewwind
from skewwind._records import PER_POINT


def _numeric(v):
    """Whether a JSON value is a number tree (numbers, nulls, nested lists)."""
    if v is None or isinstance(v, bool):
        return False
    if isinstance(v, (int, float)):
        return True
    if isinstance(v, list):
        return len(v) > 0 and all(x is None or _numeric(x) for x in v) and any(_numeric(x) for x in v)
    return False


def _as_array(v):
    def conv(x):
        if isinstance(x, list):
            return [conv(y) for y in x]
        return np.nan if x is None else float(x)

    return np.asarray(conv(v), dtype=np.float64)


def assert_bit_equal(a, b, what):
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    assert a.shape == b.shape, f"{what}: shape {a.shape} != {b.shape}"
    na, nb = np.isnan(a), np.isnan(b)
    assert (na == nb).all(), f"{what}: NaN positions differ"
    assert a[~na].tobytes() == b[~nb].tobytes(), f"{what}: {a[~na]} != {b[~nb]}"


def assert_record_equal(js, rec, idx, path=""):
    """Every key of the CLI record ``js`` equals point ``idx`` of the Python columns."""
    for key, jv in js.items():
        pv = rec[key]
        what = f"{path}{key}"
        if key in PER_POINT and path == "":
            got = pv if idx == () else pv[idx]
            assert got == jv, what
        elif isinstance(jv, dict) and isinstance(pv, dict) and any(
            _numeric(x) or isinstance(x, dict) for x in jv.values()
        ):
            assert set(pv) == set(jv), what
            assert_record_equal(jv, pv, idx, what + ".")
        elif _numeric(jv):
            assert_bit_equal(np.asarray(pv)[idx], _as_array(jv), what)
        elif jv is None and pv is not None and isinstance(pv, np.ndarray) and pv.dtype == np.float64:
            assert np.isnan(pv[idx]).all(), what
        elif isinstance(jv, bool):
            assert bool(np.asarray(pv)[idx]) == jv, what
        else:
            assert pv == jv, what


CASES = [
    # (formulation, model, beta, theta, U, extra CLI args / python kwargs)
    ("costa3d", "example", 30.0, 5.0, 20.0, {}),
    ("costa3d", "example-deck", 25.0, 3.0, 30.0, {"convention": "scanlan-wind"}),
    ("costa3d", "bjornafjord-constrained", -135.0, -3.0, 35.0, {"convention": "scanlan-wind"}),
    ("normal", "example", 0.0, 4.0, 25.0, {}),
    ("costa2d", "bjornafjord-2d", 60.0, 2.0, 30.0, {"convention": "scanlan"}),
    ("costa2d1d", "example", 88.0, 1.0, 30.0, {}),
    ("cosine", "bjornafjord-2d", 20.0, 0.0, 30.0, {}),
    ("zhu", "example", 40.0, 6.0, 30.0, {"rho": 1.2, "B": 30.0, "H": 4.0}),
    # beyond Zhu's own yaw range [-90°, 90°]: the library builds his axes (zhu_axes), no error
    ("zhu", "bjornafjord-constrained", 150.0, -2.0, 30.0, {"convention": "scanlan"}),
    ("consultancy", "example", 15.0, 0.0, 30.0, {}),
]

CLI_NAMES = {"rho": "--rho", "B": "--b", "H": "--h", "convention": "--convention"}


@pytest.mark.parametrize("f,model,beta,theta,u,kw", CASES, ids=[c[0] + "-" + c[1] for c in CASES])
def test_single_point_equals_cli(cli_json, f, model, beta, theta, u, kw):
    args = ["matrices", "--beta", beta, "--theta", theta, "--u", u, "--coefficients", model, "--formulation", f]
    for k, v in kw.items():
        args += [CLI_NAMES[k], v]
    js = cli_json(*args)
    rec = skewwind.matrices(beta, theta, u, model, formulation=f, **kw)
    assert rec.shape == ()
    assert set(rec) == set(js), set(rec) ^ set(js)
    assert_record_equal(js, rec, ())
    # the fixed keys the issue names, and real numbers in them
    assert rec["A_b_Gw_jacobian"].shape == (6, 3)
    assert rec["formulation"] == f
    assert rec["beta_deg"] == beta


def test_grid_equals_cli(cli_json):
    js = cli_json(
        "matrices", "--beta", "-60:61:30", "--theta", "0,10", "--u", 25, "--coefficients",
        "bjornafjord-constrained", "--formulation", "costa3d",
    )
    beta = np.arange(-60.0, 61.0, 30.0)
    theta = np.array([0.0, 10.0])
    rec = skewwind.matrices(beta[:, None], theta[None, :], 25.0, "bjornafjord-constrained")
    assert rec.shape == (5, 2)
    assert len(js) == 10
    for k, point in enumerate(js):
        idx = np.unravel_index(k, (5, 2))  # the CLI runs beta outer, theta inner
        assert set(rec) == set(point)
        assert_record_equal(point, rec, idx)
    # bjornafjord-constrained has a data domain: in_data_domain is a bool per point
    assert rec["in_data_domain"].dtype == bool and rec["in_data_domain"].shape == (5, 2)


def test_broadcast_shapes():
    beta = np.linspace(-90.0, 90.0, 4).reshape(4, 1)
    theta = np.array([-5.0, 0.0, 5.0])
    r = skewwind.matrices(beta, theta, 30.0, "example")
    assert r.shape == (4, 3)
    assert r["A_b_Gw_jacobian"].shape == (4, 3, 6, 3)
    assert r["A_delta_Gw_jacobian"].shape == (4, 3, 6, 6)
    assert r["C_Ls"].shape == (4, 3, 6)
    assert r["beta_deg"].shape == (4, 3)
    np.testing.assert_array_equal(r["beta_deg"], np.broadcast_to(beta, (4, 3)))
    np.testing.assert_array_equal(r["theta_deg"], np.broadcast_to(theta, (4, 3)))
    assert r["flutter_derivatives"]["P1"]["jacobian"].shape == (4, 3)
    assert r["notes"].shape == (4, 3) and isinstance(r["notes"][0, 0], dict)
    # labels and units once, as the CLI names them
    assert r["A_b_Gw_jacobian_labels"]["rows"] == ["Xu", "Yv", "Zw", "rXu", "rYv", "rZw"]
    assert np.asarray(r["A_b_Gw_jacobian_units"]).shape == (6, 3)
    assert not r.mask.any() and r.mask.shape == (4, 3)
    # a U array broadcasts too; each point equals its scalar call
    r2 = skewwind.matrices(10.0, 0.0, np.array([10.0, 20.0, 40.0]), "example")
    assert r2["A_b_Gw_jacobian"].shape == (3, 6, 3)
    single = skewwind.matrices(10.0, 0.0, 40.0, "example")
    assert_bit_equal(r2["A_b_Gw_jacobian"][2], single["A_b_Gw_jacobian"], "U broadcast")
    assert not np.allclose(r2["A_b_Gw_jacobian"][0], r2["A_b_Gw_jacobian"][2])


def test_radians():
    a = skewwind.matrices(np.radians(30.0), np.radians(5.0), 20.0, "example", degrees=False)
    b = skewwind.matrices(np.degrees(np.radians(30.0)), np.degrees(np.radians(5.0)), 20.0, "example")
    assert_bit_equal(a["A_b_Gw_jacobian"], b["A_b_Gw_jacobian"], "radians")
    assert abs(a["beta_deg"] - 30.0) < 1e-12


def test_defaults_match_library():
    assert (skewwind.DEFAULT_RHO, skewwind.DEFAULT_B) == (1.25, 31.0)
    r = skewwind.matrices(0.0, 0.0, 20.0, "example")
    assert r["H"] == skewwind.DEFAULT_H
    assert r["rho"] == 1.25 and r["B"] == 31.0


def test_model_object_and_file(tmp_path, cli_json):
    m = skewwind.load_model("bjornafjord-free")
    assert isinstance(m, skewwind.Model)
    a = skewwind.matrices(20.0, 3.0, 30.0, m)
    b = skewwind.matrices(20.0, 3.0, 30.0, "bjornafjord-free")
    assert_bit_equal(a["A_b_Gw_jacobian"], b["A_b_Gw_jacobian"], "model object")
