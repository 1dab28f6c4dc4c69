"""``skewwind.bridge``: the Bjørnafjord floating-bridge model (``skewwind bridge …``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _skewwind


@dataclass
class Modes:
    """The first ``n`` modes: ``frequencies_hz`` (n,), ``periods_s`` (n,), ``shapes``
    (n_dofs, n; mass-normalised, one column per mode, over the model's full DOFs) and
    ``report``, the structure ``skewwind bridge modes --format json`` prints, built by the
    same library function: ``reference``, the column ``legend``, ``units``,
    ``flag_thresholds``, per mode its frequency, period, dominant DOF and, when the model
    file carries a reference, the paired reference mode, error, MAC and ``flags``; the
    ``clusters``; with ``shapes=True`` the labelled girder shapes (``--shapes``)."""

    frequencies_hz: np.ndarray
    periods_s: np.ndarray
    shapes: np.ndarray
    report: dict


def modes(
    n: int = 100,
    model=None,
    added_mass=None,
    springs: bool = False,
    axial_force: float = 0.0,
    shapes: bool = False,
) -> Modes:
    """Natural frequencies and mode shapes of a bridge model, as ``skewwind bridge modes``
    builds them: ``model`` a bridge model file (JSON, schema skewwind-bridge-model v1, as
    ``--model``; ``None``: the shipped Bjørnafjord model), ``added_mass`` a JSON file
    replacing the model file's ``hydro`` (``--added-mass``), ``springs`` the thesis' end
    springs instead of eliminated end DOFs, ``axial_force`` the girder's axial force (N,
    tension positive), ``shapes`` adds the girder shapes to ``report`` as ``--shapes``."""
    report, freqs, phi, dims = _skewwind.bridge_modes(
        int(n),
        None if model is None else str(model),
        None if added_mass is None else str(added_mass),
        bool(springs),
        float(axial_force),
        bool(shapes),
    )
    f = np.asarray(freqs, dtype=np.float64)
    phi = np.frombuffer(phi, dtype=np.float64).reshape(dims).copy()
    periods = np.asarray([row["period_s"] for row in report["modes"]], dtype=np.float64)
    return Modes(frequencies_hz=f, periods_s=periods, shapes=phi, report=report)
