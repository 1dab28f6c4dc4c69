"""``skewwind.bridge``: the Bjørnafjord floating-bridge model (``skewwind bridge …``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _skewwind


@dataclass
class Modes:
    """The first ``n`` modes: ``frequencies_hz`` (n,), ``periods_s`` (n,), ``shapes``
    (n_dofs, n; mass-normalised, one column per mode, over the model's full DOFs) and
    ``report``, the structure ``skewwind bridge modes --format json`` prints (per mode the
    dominant DOF and the pairing with the reference model; the clusters)."""

    frequencies_hz: np.ndarray
    periods_s: np.ndarray
    shapes: np.ndarray
    report: dict


def modes(n: int = 100, added_mass=None, springs: bool = False, axial_force: float = 0.0) -> Modes:
    """Natural frequencies and mode shapes of the bridge model, as ``skewwind bridge modes``
    builds it: ``added_mass`` a JSON file (``None``: the calibrated one shipped),
    ``springs`` the thesis' end springs instead of eliminated end DOFs, ``axial_force``
    the girder's axial force (N, tension positive)."""
    report, freqs, shapes, dims = _skewwind.bridge_modes(
        int(n), None if added_mass is None else str(added_mass), bool(springs), float(axial_force)
    )
    f = np.asarray(freqs, dtype=np.float64)
    phi = np.frombuffer(shapes, dtype=np.float64).reshape(dims).copy()
    return Modes(frequencies_hz=f, periods_s=1.0 / f, shapes=phi, report=report)
