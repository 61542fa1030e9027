"""Rotating vectors with quaternions, and converting between quaternions and matrices.

Rotations are active and right-handed: a positive angle turns a vector
counter-clockwise when the axis points at the viewer, and ``v' = q v q*``.
"""

from __future__ import annotations

import numpy as np

from ._validation import as_array, as_quaternion, as_vector, index_text, require_nonzero
from .algebra import scaled

__all__ = ["from_matrix", "rotate", "to_matrix"]


def _matrix_of_scaled(q: np.ndarray, sq: np.ndarray) -> np.ndarray:
    # Theorem 11 for q/‖q‖: every quadratic term is divided by ‖q‖², which is
    # the same as replacing 2 by s = 2/‖q‖², with no square root.
    s = 2.0 / sq
    a, b, c, d = np.moveaxis(q, -1, 0)
    sb, sc, sd = s * b, s * c, s * d
    ab, ac, ad = a * sb, a * sc, a * sd
    bb, bc, bd = b * sb, b * sc, b * sd
    cc, cd, dd = c * sc, c * sd, d * sd
    out = np.empty(np.shape(a) + (3, 3), dtype=np.float64)
    out[..., 0, 0] = 1.0 - (cc + dd)
    out[..., 0, 1] = bc - ad
    out[..., 0, 2] = bd + ac
    out[..., 1, 0] = bc + ad
    out[..., 1, 1] = 1.0 - (bb + dd)
    out[..., 1, 2] = cd - ab
    out[..., 2, 0] = bd - ac
    out[..., 2, 1] = cd + ab
    out[..., 2, 2] = 1.0 - (bb + cc)
    return out


def to_matrix(q) -> np.ndarray:
    """Rotation matrix of a quaternion (Theorem 11, the notes' "q2R").

    For a unit quaternion ``q = [a, b, c, d]``::

        [[1 − 2c² − 2d²,   2bc − 2ad,      2ac + 2bd    ],
         [2bc + 2ad,       1 − 2b² − 2d²,  2cd − 2ab    ],
         [2bd − 2ac,       2ab + 2cd,      1 − 2b² − 2c²]]

    A non-unit ``q`` gives the matrix of ``q/‖q‖``, which rotates exactly as
    ``q v q⁻¹`` does, so ``to_matrix(q) @ v == rotate(q, v)`` for any non-zero ``q``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions ``[a, b, c, d]``.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Orthogonal matrices with determinant 1.

    Raises
    ------
    ValueError
        If ``q`` has the wrong shape, is not finite, or any quaternion is zero.

    Examples
    --------
    The notes' example, a quarter turn about x:

    >>> import numpy as np
    >>> q = [np.cos(np.pi / 4), np.sin(np.pi / 4), 0, 0]
    >>> np.round(to_matrix(q), 12) + 0.0
    array([[ 1.,  0.,  0.],
           [ 0.,  0., -1.],
           [ 0.,  1.,  0.]])
    """
    q = as_quaternion(q)
    qs, sq, _ = scaled(q)
    require_nonzero(sq, "q")
    return _matrix_of_scaled(qs, sq)


def rotate(q, v) -> np.ndarray:
    """Rotate vectors: ``v' = q v q⁻¹`` (Theorem 10).

    ``v`` is taken as the pure quaternion ``[0, v]``; for a unit ``q`` the
    inverse is the conjugate, ``v' = q v q*``. A non-zero ``q`` of any norm
    gives the rotation of ``q/‖q‖``, since ``q v q⁻¹`` does not depend on the norm.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions.
    v : array_like, shape (..., 3)
        Vectors; the leading axes of ``q`` and ``v`` broadcast.

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If the shapes are wrong, an input is not finite, or any quaternion is zero.

    Examples
    --------
    A quarter turn about x takes y to z:

    >>> import numpy as np
    >>> q = [np.cos(np.pi / 4), np.sin(np.pi / 4), 0, 0]
    >>> np.round(rotate(q, [0, 1, 0]), 12) + 0.0
    array([0., 0., 1.])
    """
    m = to_matrix(q)
    v = as_vector(v)
    if m.ndim == 2:
        # One rotation for many vectors: a single matrix product over contiguous rows.
        return v @ m.T
    # R v for each pair, written out so that it broadcasts without a Python loop.
    vb = v[..., None, :]
    return m[..., 0] * vb[..., 0] + m[..., 1] * vb[..., 1] + m[..., 2] * vb[..., 2]


def from_matrix(matrix, *, atol: float = 1e-6) -> np.ndarray:
    """Unit quaternion of a rotation matrix (the notes' "R2q"), with ``a ≥ 0``.

    The four quantities ``1 + tr R``, ``1 + 2R₀₀ − tr R``, ``1 + 2R₁₁ − tr R`` and
    ``1 + 2R₂₂ − tr R`` are ``4a², 4b², 4c², 4d²``. The largest of them (at least
    1) is used as the pivot, and the other components follow from sums and
    differences of off-diagonal entries divided by it (Shepperd 1978; Markley
    2008). Unlike the trace-only formula, this is accurate to float64 precision
    for every rotation, including rotations by 180°, where ``a = 0``.

    Parameters
    ----------
    matrix : array_like, shape (..., 3, 3)
        Rotation matrices: orthogonal (``‖RᵀR − I‖`` at most ``atol`` in every
        entry) with determinant > 0.
    atol : float, optional
        Tolerance of the orthogonality check, 1e-6 by default.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions ``q`` with ``q[..., 0] ≥ 0`` and ``to_matrix(q) ≈ matrix``.
        For a 180° rotation (``a = 0``) both ``q`` and ``−q`` have ``a = 0``; the one
        returned is the one the pivot gives a positive component.

    Raises
    ------
    ValueError
        If the shape is wrong, an entry is not finite, or a matrix is not a rotation.

    Examples
    --------
    >>> import numpy as np
    >>> half_turn_z = np.diag([-1.0, -1.0, 1.0])
    >>> from_matrix(half_turn_z)
    array([0., 0., 0., 1.])
    """
    r = as_array(matrix, "matrix", (3, 3))
    atol = _as_tolerance(atol)
    _check_rotation(r, atol)

    r00, r01, r02 = r[..., 0, 0], r[..., 0, 1], r[..., 0, 2]
    r10, r11, r12 = r[..., 1, 0], r[..., 1, 1], r[..., 1, 2]
    r20, r21, r22 = r[..., 2, 0], r[..., 2, 1], r[..., 2, 2]
    trace = r00 + r11 + r22
    # Rows 0..3 are 4a², 4b², 4c², 4d² and the candidate quaternions that pivot on them.
    diag = np.stack([trace, r00, r11, r22], axis=-1)
    pivot = np.argmax(diag, axis=-1)

    out = np.empty(r.shape[:-2] + (4,), dtype=np.float64)
    s12, d12 = r21 + r12, r21 - r12  # 4cd, 4ab
    s02, d02 = r02 + r20, r02 - r20  # 4bd, 4ac
    s01, d01 = r10 + r01, r10 - r01  # 4bc, 4ad
    cases = (
        (1.0 + trace, d12, d02, d01),  # pivot a: 4a², 4ab, 4ac, 4ad
        (d12, 1.0 + 2.0 * r00 - trace, s01, s02),  # pivot b: 4ab, 4b², 4bc, 4bd
        (d02, s01, 1.0 + 2.0 * r11 - trace, s12),  # pivot c: 4ac, 4bc, 4c², 4cd
        (d01, s02, s12, 1.0 + 2.0 * r22 - trace),  # pivot d: 4ad, 4bd, 4cd, 4d²
    )
    for k, comps in enumerate(cases):
        sel = pivot == k
        if not sel.any():
            continue
        for i, comp in enumerate(comps):
            out[..., i][sel] = comp[sel]
    # Each row is 4x·q for the pivot component x ≠ 0; normalising removes the factor
    # and its sign is fixed so that a ≥ 0.
    out /= np.sqrt(np.einsum("...i,...i->...", out, out))[..., None]
    np.negative(out, where=out[..., :1] < 0, out=out)
    return out


def _as_tolerance(atol) -> float:
    # A string, None, a complex number or an array is refused with the same message
    # as a negative or non-finite number, not with a TypeError from a comparison.
    try:
        ok = np.ndim(atol) == 0 and not np.iscomplexobj(atol) and not isinstance(atol, str)
        value = float(atol) if ok else np.nan
    except (TypeError, ValueError):
        value = np.nan
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"Expected `atol` to be a positive finite number, got {atol!r}")
    return value


def _check_rotation(r: np.ndarray, atol: float) -> None:
    # RᵀR − I entry by entry, written out for speed on large batches.
    c0, c1, c2 = r[..., :, 0], r[..., :, 1], r[..., :, 2]

    def dot(x, y):
        return x[..., 0] * y[..., 0] + x[..., 1] * y[..., 1] + x[..., 2] * y[..., 2]

    err = np.maximum.reduce(
        [
            np.abs(dot(c0, c0) - 1.0),
            np.abs(dot(c1, c1) - 1.0),
            np.abs(dot(c2, c2) - 1.0),
            np.abs(dot(c0, c1)),
            np.abs(dot(c0, c2)),
            np.abs(dot(c1, c2)),
        ]
    )
    bad = err > atol
    if bad.any():
        at = index_text(bad)
        raise ValueError(
            f"Expected `matrix` to be a rotation matrix: it is not orthogonal{at} "
            f"(max |RᵀR − I| = {float(np.max(err)):.3g} > atol = {atol:g})"
        )
    # det R = c0 · (c1 × c2)
    det = (
        c0[..., 0] * (c1[..., 1] * c2[..., 2] - c1[..., 2] * c2[..., 1])
        - c0[..., 1] * (c1[..., 0] * c2[..., 2] - c1[..., 2] * c2[..., 0])
        + c0[..., 2] * (c1[..., 0] * c2[..., 1] - c1[..., 1] * c2[..., 0])
    )
    bad = det <= 0
    if bad.any():
        at = index_text(bad)
        raise ValueError(
            f"Expected `matrix` to be a rotation matrix with determinant +1, got determinant "
            f"{float(np.min(det)):.3g}{at} (a reflection, not a rotation)"
        )

