"""formulations, load_model, fit, audit and bridge.modes return what the CLI says."""

from __future__ import annotations

import json

import numpy as np
import pytest

import skewwind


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
    assert cli("fit", "--approach", "2d", "--degree", 4, "--name", "mine") .startswith(res.summary)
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
    np.testing.assert_array_equal(m.frequencies_hz, [row["frequency_hz"] for row in js["modes"]])
    np.testing.assert_array_equal(m.periods_s, [row["period_s"] for row in js["modes"]])
    assert m.shapes.shape[1] == 6 and m.shapes.shape[0] > 100
    assert (np.abs(m.shapes).max(axis=0) > 0).all()
    with pytest.raises(skewwind.BridgeInputError):
        skewwind.bridge.modes(n=0)
