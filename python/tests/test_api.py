"""formulations, load_model, fit, audit and bridge.modes return what the CLI says."""

from __future__ import annotations

import json
import pathlib

import numpy as np
import pytest

import skewwind

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_formulations_are_the_cli_list(cli):
    text = cli("formulations")
    ids = [line for line in text.splitlines() if line and not line.startswith(" ")]
    fs = skewwind.formulations()
    assert [f["id"] for f in fs] == ids
    by = {f["id"]: f for f in fs}
    assert by["costa3d"]["models_self_excited"] is True
    assert by["normal"]["domain"].startswith("beta = 0 or 180 deg only")
    assert by["zhu-p5fix"]["variant_of"] == "zhu"
    for f in fs:
        assert f"  domain: {f['domain']}\n" in text


def test_fit_default_equals_cli(cli, tmp_path):
    out = tmp_path / "fit.json"
    text = cli("fit", "--out", out)
    res = skewwind.fit()
    assert text.startswith(res.summary)
    assert out.read_text() == res.file_text
    assert set(res.r2) == {"Cx", "Cy", "Cz", "Crx", "Cry", "Crz"}
    assert all(0.0 < v <= 1.0 for v in res.r2.values())
    # the fitted model evaluates like the shipped constrained fit it reproduces
    a = skewwind.matrices(20.0, 2.0, 30.0, res.model)
    b = skewwind.matrices(20.0, 2.0, 30.0, "bjornafjord-constrained")
    np.testing.assert_allclose(a["C_Ls"], b["C_Ls"], rtol=1e-9, atol=1e-12)


def test_fit_options_and_bad_csv(tmp_path, cli):
    res = skewwind.fit(approach="2d", degree=4, name="mine")
    assert res.model.name == "mine"
    assert cli("fit", "--model", "2d", "--degree", 4, "--name", "mine") .startswith(res.summary)
    with pytest.raises(skewwind.InputError, match="table20"):
        skewwind.fit(approach="cosine", constraints="table20")
    with pytest.raises(skewwind.InputError, match="approach"):
        skewwind.fit(approach="3d")
    bad = tmp_path / "bad.csv"
    bad.write_text("beta_deg,theta_deg,Cx\n0,0,zero\n")
    with pytest.raises(skewwind.DataFileError) as e:
        skewwind.fit(data=bad)
    assert isinstance(e.value, ValueError) and str(bad) in str(e.value)


def test_audit_equals_cli_json(cli):
    js = json.loads(cli("audit", "--points", 40, "--seed", 3, "--format", "json"))
    py = skewwind.audit(points=40, seed=3)
    assert py == js


def test_bridge_modes_equal_cli(cli):
    js = json.loads(cli("bridge", "modes", "--n", 6, "--format", "json"))
    m = skewwind.bridge.modes(n=6)
    assert m.report == js
    # the labelled report of the CLI: legend, units, thresholds, per-row flags, clusters
    assert js["reference"] is True and len(js["legend"]) >= 4
    assert js["units"]["frequency_hz"] == "Hz" and js["flag_thresholds"]["mac"] == 0.8
    assert all("flags" in row and "mac" in row for row in m.report["modes"])
    np.testing.assert_array_equal(m.frequencies_hz, [row["frequency_hz"] for row in js["modes"]])
    np.testing.assert_array_equal(m.periods_s, [row["period_s"] for row in js["modes"]])
    assert m.shapes.shape[1] == 6 and m.shapes.shape[0] > 100
    assert (np.abs(m.shapes).max(axis=0) > 0).all()
    assert 0.0 < m.frequencies_hz[0] < m.frequencies_hz[5]
    with pytest.raises(skewwind.BridgeInputError):
        skewwind.bridge.modes(n=0)


def test_bridge_model_file_and_shapes_equal_cli(cli):
    # a second model file (no reference: no comparison columns), with the girder shapes
    path = ROOT / "data" / "bridge" / "examples" / "short-arc.json"
    js = json.loads(cli("bridge", "modes", "--model", path, "--n", 4, "--format", "json", "--shapes"))
    m = skewwind.bridge.modes(n=4, model=path, shapes=True)
    assert m.report == js
    assert js["reference"] is False and "mac" not in js["modes"][0]
    assert set(js["shapes"]["dofs"]) == {"x", "y", "z", "rx", "ry", "rz"}
    assert len(js["shapes"]["modes"]) == 4
    np.testing.assert_array_equal(m.frequencies_hz, [row["frequency_hz"] for row in js["modes"]])
    # a different model from the shipped one
    assert m.frequencies_hz[0] != skewwind.bridge.modes(n=1).frequencies_hz[0]
    with pytest.raises(skewwind.IoError, match="no-such-bridge.json"):
        skewwind.bridge.modes(n=4, model="no-such-bridge.json")


def _classic_quasisteady(cd, dcd, cl, dcl, cm, dcm):
    """The nine non-zero quasi-steady forms as wawi's ``quasisteady_ads`` states them (k-free:
    times v or v² there), coded here from their statement on the book page "From Python"."""
    out = {f"{g}{i}": 0.0 for g in "PHA" for i in range(1, 7)}
    out.update(P1=-2 * cd, P3=dcd, P5=cl - dcd, H1=-(dcl + cd), H3=dcl, H5=-2 * cl, A1=-dcm, A3=dcm, A5=-2 * cm)
    return out


@pytest.mark.parametrize("model", ["example", "bjornafjord-constrained"])
def test_wawi_map(model):
    r = skewwind.matrices(0.0, 0.0, 30.0, model, convention="scanlan")
    c = dict(zip(r["components"], r["C_Ls"]))
    d = dict(zip(r["components"], r["C_Ls_dtheta"]))
    want = _classic_quasisteady(
        cd=c["Cy"], dcd=d["Cy"] + c["Cz"], cl=c["Cz"], dcl=d["Cz"] - c["Cy"], cm=-c["Crx"], dcm=-d["Crx"]
    )
    fd = r["flutter_derivatives"]
    got = {n: float(fd[n]["jacobian"]) for n in want}
    for n in want:
        assert abs(got[n] - want[n]) <= 1e-12 * (1 + abs(want[n])), (n, got[n], want[n])
    assert abs(got["H1"]) > 1.0  # real numbers, not an all-zero record
    # the three lines of the book page give wawi's functions of the reduced velocity v
    ads = {n: (lambda v, x=float(fd[n]["jacobian"]), p=1 + (n[1] in "346"): x * v**p) for n in fd}
    v = 2.5
    assert ads["H1"](v) == got["H1"] * v and ads["H3"](v) == got["H3"] * v**2
