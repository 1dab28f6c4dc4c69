"""``skewwind.matrices``: the CLI's ``matrices`` records over numpy arrays."""

from __future__ import annotations

import numpy as np

from . import _errors, _skewwind

#: Keys given per point (an object array of dicts) because they may vary from point to
#: point: ``notes`` (why a null entry is null) and ``flags`` (the formulation's notes on
#: the point). Every other non-numeric key (labels, units, names) is given once when it is
#: the same at every point, else per point. (The native module stacks these two keys so.)
PER_POINT = ("notes", "flags")


class Matrices(dict):
    """The records of :func:`matrices`: a dict whose keys are the CLI's JSON keys.

    Numeric keys are float arrays with the broadcast axes first (``A_b_Gw_jacobian`` has
    shape ``(*shape, 6, 3)``; a JSON ``null`` inside is NaN; a key that is ``null`` at every
    point is ``None``); ``in_data_domain`` is a bool array (or ``None`` when the model
    carries no domain); ``flutter_derivatives`` is a dict by derivative of
    ``{"jacobian": array, "closed_form": array}``; ``K_labels`` / ``K_units`` are given
    once; ``notes`` and ``flags`` per point (see :data:`PER_POINT`). Keys are also
    attributes (``r.A_b_Gw_jacobian``).

    ``shape`` is the broadcast shape, ``mask`` a bool array that is True where a point
    failed (only possible with ``errors="mask"``; its entries are NaN there) and
    ``errors`` maps each failing point's index to its exception.
    """

    shape: tuple
    mask: np.ndarray
    errors: dict

    def __getattr__(self, key):
        try:
            return self[key]
        except KeyError:
            raise AttributeError(key) from None


def _as_float_array(name, value):
    try:
        return np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise _errors.InputError(f"matrices: {name} must be numbers or an array of numbers ({e})") from None


def _unpack(col, shape):
    if col is None:
        return None
    kind = col[0]
    if kind == "num":
        _, data, inner = col
        a = np.frombuffer(data, dtype=np.float64).reshape(shape + tuple(inner)).copy()
        return a[()] if a.ndim == 0 else a
    if kind == "bool":
        a = np.frombuffer(col[1], dtype=np.uint8).astype(bool).reshape(shape)
        return a[()] if a.ndim == 0 else a
    if kind == "map":
        return {k: _unpack(v, shape) for k, v in col[1].items()}
    if kind == "const":
        return col[1]
    if kind == "per_point":
        values = col[1]
        if shape == ():
            return values[0]
        out = np.empty(len(values), dtype=object)
        out[:] = values
        return out.reshape(shape)
    raise AssertionError(f"unknown column kind {kind!r}")


def matrices(
    beta,
    theta,
    U,
    model,
    formulation: str = "costa3d",
    rho=1.25,
    B=31.0,
    H=None,
    convention: str = "thesis",
    degrees: bool = True,
    errors: str = "raise",
) -> Matrices:
    """The ``matrices`` records of ``formulation`` on coefficient ``model`` at the mean
    winds (β, θ, U), broadcast together (with ρ, B, H): ``skewwind matrices`` point by
    point, bit-identical, computed in parallel with the GIL released.

    ``model`` is a :class:`skewwind.Model`, a shipped model's name or a coefficient-file
    path. ``H=None`` is the library's default section height. ``degrees=False`` takes β
    and θ in radians (converted with ``numpy.degrees``; the records report degrees).
    ``convention`` is the flutter derivatives' sign convention (``thesis``, ``scanlan``,
    ``scanlan-wind``).

    ``errors="raise"`` (default) raises the first failing point's error, naming its index
    (``e.index``); ``errors="mask"`` makes the failing points NaN and sets
    ``result.mask`` and ``result.errors``. Inputs whose shapes do not broadcast raise
    :class:`skewwind.ShapeError` whatever ``errors`` says.
    """
    if errors not in ("raise", "mask"):
        raise _errors.InputError(f'matrices: errors = {errors!r} must be "raise" or "mask"')
    if H is None:
        H = _skewwind.defaults()[2]
    names = ("beta", "theta", "U", "rho", "B", "H")
    arrays = [_as_float_array(n, v) for n, v in zip(names, (beta, theta, U, rho, B, H))]
    try:
        shape = np.broadcast_shapes(*(a.shape for a in arrays))
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(names, arrays))
        raise _errors.ShapeError(f"matrices: the input shapes do not broadcast together: {shapes}") from None
    if not degrees:
        arrays[0] = np.degrees(arrays[0])
        arrays[1] = np.degrees(arrays[1])
    flat = [np.broadcast_to(a, shape).ravel().tolist() for a in arrays]
    if not isinstance(model, _skewwind.Model):
        model = str(model)
    failures, columns = _skewwind.matrices_batch(
        str(formulation), model, *flat, str(convention), list(shape)
    )
    if failures and errors == "raise":
        i, kind, message, at_point = failures[0]
        cls = getattr(_errors, kind)
        if shape == ():
            raise cls(message)
        index = np.unravel_index(i, shape)
        index = int(index[0]) if len(shape) == 1 else tuple(int(k) for k in index)
        exc = cls(at_point + (f" ({len(failures) - 1} more failing points)" if len(failures) > 1 else ""))
        exc.index = index
        raise exc
    out = Matrices() if columns is None else Matrices(_unpack(columns, shape))
    mask = np.zeros(shape, dtype=bool)
    errs = {}
    for i, kind, message, _at in failures:
        index = np.unravel_index(i, shape)
        index = int(index[0]) if len(shape) == 1 else tuple(int(k) for k in index)
        mask[index] = True
        errs[index] = getattr(_errors, kind)(message)
    out.shape = shape
    out.mask = mask
    out.errors = errs
    return out
