"""Every error maps as the issue says: a ``skewwind.Error`` subclass with the library's
message, a ``ValueError`` for bad input; a vectorised call names the first failing index or
masks; a panic is a ``PanicException`` that ``except skewwind.Error`` does not catch."""

from __future__ import annotations

import numpy as np
import pytest

import skewwind


def cli_error(cli, *args):
    p = cli(*args, ok=False)
    assert p.returncode != 0
    return p.stderr


def test_theta_90_single_point_same_message_as_cli(cli):
    with pytest.raises(skewwind.InputError) as e:
        skewwind.matrices(0.0, 90.0, 20.0, "example")
    assert isinstance(e.value, ValueError) and isinstance(e.value, skewwind.Error)
    msg = str(e.value)
    assert "inclination θ = 90° is outside ]-90°, 90°[" in msg
    assert msg in cli_error(cli, "matrices", "--beta", 0, "--theta", 90, "--u", 20, "--coefficients", "example")


def test_first_failing_index_named_like_the_cli(cli):
    # the CLI's list --theta 0,90,-90 runs points 0, 1, 2; point 1 fails first
    with pytest.raises(skewwind.InputError) as e:
        skewwind.matrices(10.0, [0.0, 90.0, -90.0], 20.0, "example")
    assert e.value.index == 1
    msg = str(e.value)
    assert msg.startswith("point 1 (beta = 10 deg, theta = 90 deg, U = 20 m/s): inclination")
    assert "(1 more failing points)" in msg
    cli_msg = cli_error(cli, "matrices", "--beta", 10, "--theta", "0,90,-90", "--u", 20, "--coefficients", "example")
    assert msg.split(" (1 more")[0] in cli_msg


def test_multi_index_named():
    theta = np.zeros((2, 3))
    theta[1, 2] = 90.0
    with pytest.raises(skewwind.InputError) as e:
        skewwind.matrices(0.0, theta, 20.0, "example")
    assert e.value.index == (1, 2)
    assert str(e.value).startswith("point (1, 2) (beta = 0 deg, theta = 90 deg")


def test_mask_mode():
    theta = np.array([0.0, 90.0, 5.0, -90.0])
    r = skewwind.matrices(10.0, theta, 20.0, "example", errors="mask")
    np.testing.assert_array_equal(r.mask, [False, True, False, True])
    assert np.isnan(r["A_b_Gw_jacobian"][1]).all() and np.isnan(r["A_b_Gw_jacobian"][3]).all()
    assert np.isnan(r["flutter_derivatives"]["P1"]["jacobian"][[1, 3]]).all()
    assert r["notes"][1] is None
    assert set(r.errors) == {1, 3} and isinstance(r.errors[1], skewwind.InputError)
    ok = skewwind.matrices(10.0, theta[[0, 2]], 20.0, "example")
    np.testing.assert_array_equal(r["A_b_Gw_jacobian"][[0, 2]], ok["A_b_Gw_jacobian"])


def test_normal_away_from_beta_0():
    with pytest.raises(skewwind.OutsideDomainError) as e:
        skewwind.matrices([0.0, 30.0], 0.0, 20.0, "example", formulation="normal")
    assert isinstance(e.value, ValueError)
    assert e.value.index == 1
    assert "normal" in str(e.value)
    r = skewwind.matrices([0.0, 30.0, 180.0], 0.0, 20.0, "example", formulation="normal", errors="mask")
    np.testing.assert_array_equal(r.mask, [False, True, False])
    assert np.isfinite(r["A_b_Gw_jacobian"][0]).all()


def test_costa2d_band_is_flagged_per_point():
    # inside the ±90° band cos θ |cos β| < 0.25 costa2d applies its band rule and says so
    r = skewwind.matrices([0.0, 89.0], 0.0, 30.0, "example", formulation="costa2d")
    assert r["flags"][0] == {}
    assert len(r["flags"][1]) >= 1
    assert np.isfinite(r["A_b_Gw_jacobian"]).all()


def test_nan_input():
    with pytest.raises(skewwind.InputError) as e:
        skewwind.matrices([0.0, np.nan], 0.0, 20.0, "example")
    assert e.value.index == 1 and "not a finite number" in str(e.value)
    with pytest.raises(skewwind.InputError):
        skewwind.matrices(0.0, 0.0, np.nan, "example")
    r = skewwind.matrices([0.0, np.nan], 0.0, 20.0, "example", errors="mask")
    np.testing.assert_array_equal(r.mask, [False, True])


def test_bad_values():
    with pytest.raises(skewwind.InputError, match="must be positive"):
        skewwind.matrices(0.0, 0.0, -1.0, "example")
    with pytest.raises(skewwind.InputError, match="must be positive"):
        skewwind.matrices(0.0, 0.0, 20.0, "example", B=0.0)
    with pytest.raises(skewwind.InputError, match="must be numbers"):
        skewwind.matrices("north", 0.0, 20.0, "example")
    with pytest.raises(skewwind.InputError, match="errors"):
        skewwind.matrices(0.0, 0.0, 20.0, "example", errors="ignore")
    with pytest.raises(skewwind.InputError, match="unknown convention"):
        skewwind.matrices(0.0, 0.0, 20.0, "example", convention="wawi")


def test_mismatched_shapes():
    with pytest.raises(skewwind.ShapeError) as e:
        skewwind.matrices(np.zeros(3), np.zeros(2), 20.0, "example")
    assert isinstance(e.value, ValueError) and isinstance(e.value, skewwind.Error)
    assert "beta (3,)" in str(e.value) and "theta (2,)" in str(e.value)
    with pytest.raises(skewwind.ShapeError):
        skewwind.matrices(np.zeros((2, 3)), 0.0, np.ones(2), "example")


def test_unknown_formulation(cli):
    with pytest.raises(skewwind.UnknownFormulationError) as e:
        skewwind.matrices(0.0, 0.0, 20.0, "example", formulation="costa4d")
    assert isinstance(e.value, ValueError) and isinstance(e.value, LookupError)
    assert str(e.value).startswith('unknown formulation "costa4d" (valid: costa3d')
    assert str(e.value) in cli_error(
        cli, "matrices", "--beta", 0, "--theta", 0, "--u", 20, "--coefficients", "example", "--formulation", "costa4d"
    )


def test_unknown_model(tmp_path, cli):
    # neither a built-in name nor a file: a ValueError (not an OSError), naming the model
    # and the built-in names, with the CLI's message
    with pytest.raises(skewwind.UnknownModelError) as e:
        skewwind.load_model("no-such-model")
    assert isinstance(e.value, ValueError) and isinstance(e.value, skewwind.ModelError)
    assert isinstance(e.value, LookupError) and not isinstance(e.value, OSError)
    msg = str(e.value)
    assert msg.startswith('unknown coefficient model "no-such-model": not a built-in model (valid: example,')
    assert "example-deck" in msg
    assert msg in cli_error(cli, "matrices", "--beta", 0, "--theta", 0, "--u", 20, "--coefficients", "no-such-model")
    with pytest.raises(ValueError, match="no-such-model"):
        skewwind.matrices(0.0, 0.0, 20.0, "no-such-model")
    with pytest.raises(skewwind.UnknownModelError):
        skewwind.matrices([0.0, 1.0], 0.0, 20.0, tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{ not json")
    with pytest.raises(skewwind.ModelError) as e:
        skewwind.load_model(bad)
    assert isinstance(e.value, ValueError) and str(bad) in str(e.value)
    assert not isinstance(e.value, skewwind.UnknownModelError)
    # an existing path that is not a readable file stays an I/O error
    with pytest.raises(skewwind.IoError):
        skewwind.load_model(tmp_path)


def test_panic_is_panic_exception_not_error():
    caught = None
    try:
        try:
            skewwind._skewwind._panic_for_tests()
        except skewwind.Error:  # must not catch a panic
            pytest.fail("a panic was caught as skewwind.Error")
    except skewwind.PanicException as e:
        caught = e
    assert caught is not None and "deliberate panic" in str(caught)
    assert not isinstance(caught, skewwind.Error)
    # the interpreter and the library still work
    r = skewwind.matrices(0.0, 0.0, 20.0, "example")
    assert r["A_b_Gw_jacobian"].shape == (6, 3)
