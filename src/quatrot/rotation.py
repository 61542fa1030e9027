"""Rotating vectors with quaternions, and converting between quaternions and matrices.

Rotations are active and right-handed: a positive angle turns a vector
counter-clockwise when the axis points at the viewer, and ``v' = q v q*``.
"""

from __future__ import annotations

import numpy as np

from ._validation import (
    _all_finite,
    as_array,
    as_quaternion,
    as_vector,
    broadcast_leading,
    index_text,
    require_nonzero,
)
from .algebra import _HUGE, _TINY, scaled

__all__ = ["from_matrix", "rotate", "to_matrix"]


# Large batches are processed in blocks of rows, so that the dozen temporaries of
# a formula stay in the CPU cache instead of each making a trip through memory;
# within a block every operation is one vectorised numpy call. Blocks change the
# speed only: each row is computed with the same operations in the same order.
_BLOCK = 4096
# Rows of vectors per matrix product when one rotation turns many vectors (fewer
# temporaries, so a larger block; measured best on the development machine).
_VECTOR_BLOCK = 8192


def _components(rows: np.ndarray) -> np.ndarray:
    """The columns of ``rows`` (shape (n, k)) as k contiguous arrays, shape (k, n)."""
    return np.ascontiguousarray(rows.T)


def _scaled_components(rows: np.ndarray, q: np.ndarray, name: str):
    """``a, b, c, d, ‖q'‖²`` of a block of quaternions, rescaled as ``algebra.scaled`` does.

    ``q`` is the whole argument, used only to name the index of a zero quaternion.
    """
    a, b, c, d = _components(rows)
    # The order of einsum's sum of products, so that the bits are those of scaled();
    # an overflow here (huge q) is expected and handled by the rescaling below.
    with np.errstate(over="ignore"):
        sq = (a * a + c * c) + (b * b + d * d)
    if not (sq.min() >= _TINY and sq.max() <= _HUGE):
        qs, sq, _ = scaled(rows)
        if (sq == 0).any():
            # The largest component, not ‖q‖², which underflows for a tiny q.
            require_nonzero(np.max(np.abs(q), axis=-1), name)
        a, b, c, d = _components(qs)
    return a, b, c, d, sq


def _matrix_rows(a, b, c, d, sq) -> np.ndarray:
    """Theorem 11 for q/‖q‖ as nine rows ``R00, R01, …, R22`` of shape (9, n)."""
    # Every quadratic term is divided by ‖q‖², which is the same as replacing 2 by
    # s = 2/‖q‖², with no square root.
    s = 2.0 / sq
    sb, sc, sd = s * b, s * c, s * d
    ab, ac, ad = a * sb, a * sc, a * sd
    bc, bd, cd = b * sc, b * sd, c * sd
    m = np.empty((9, a.shape[0]))
    np.subtract(bc, ad, out=m[1])
    np.add(bd, ac, out=m[2])
    np.add(bc, ad, out=m[3])
    np.subtract(cd, ab, out=m[5])
    np.subtract(bd, ac, out=m[6])
    np.add(cd, ab, out=m[7])
    # The squares last, in place of sb, sc, sd: fewer temporaries.
    bb, cc, dd = np.multiply(b, sb, out=sb), np.multiply(c, sc, out=sc), np.multiply(d, sd, out=sd)
    np.subtract(1.0, np.add(cc, dd, out=m[0]), out=m[0])
    np.subtract(1.0, np.add(bb, dd, out=m[4]), out=m[4])
    np.subtract(1.0, np.add(bb, cc, out=m[8]), out=m[8])
    return m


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
    rows = q.reshape(-1, 4)
    out = np.empty((rows.shape[0], 9))
    for i in range(0, rows.shape[0], _BLOCK):
        out[i : i + _BLOCK] = _matrix_rows(*_scaled_components(rows[i : i + _BLOCK], q, "q")).T
    return out.reshape(q.shape[:-1] + (3, 3))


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
    q = as_quaternion(q)
    v = as_array(v, "v", (3,), finite=False)  # checked below, block by block
    shape = (*broadcast_leading(q=(q, 1), v=(v, 1)), 3)
    if q.ndim == 1:
        # One rotation for many vectors: matrix products over contiguous rows. With R
        # finite and orthogonal, R v is finite exactly when v is (or when v is so large
        # that R v overflows), so checking each block just written, still in the
        # cache, replaces a separate pass over v; the warnings of a non-finite v are
        # silenced, since it is reported as an error.
        m = to_matrix(q)
        with np.errstate(invalid="ignore", over="ignore"):
            if v.size <= 3 * _VECTOR_BLOCK:
                out = v @ m.T
                if not _all_finite(out):
                    as_vector(v)  # raises, naming `v`, if v is not finite
                return out
            m_t = np.ascontiguousarray(m.T)  # BLAS is faster on it than on the view
            rows = v.reshape(-1, 3)
            out = np.empty(rows.shape)
            for i in range(0, rows.shape[0], _VECTOR_BLOCK):
                block = out[i : i + _VECTOR_BLOCK]
                np.matmul(rows[i : i + _VECTOR_BLOCK], m_t, out=block)
                # _all_finite without its errstate, which is already set here.
                if not np.isfinite(np.add.reduce(block, axis=None)) and not _all_finite(block):
                    as_vector(v)
        return out.reshape(shape)
    # One rotation per vector: R is made block by block and used at once, never stored.
    qrows = np.broadcast_to(q, shape[:-1] + (4,)).reshape(-1, 4)
    vrows = np.broadcast_to(v, shape).reshape(-1, 3)
    out = np.empty(vrows.shape)
    for i in range(0, vrows.shape[0], _BLOCK):
        m = _matrix_rows(*_scaled_components(qrows[i : i + _BLOCK], q, "q"))
        x, y, z = _components(vrows[i : i + _BLOCK])
        # The rows of R v, as ((R_i0 x + R_i1 y) + R_i2 z); v is checked as above.
        with np.errstate(invalid="ignore", over="ignore"):
            w = m[0::3] * x
            w += m[1::3] * y
            w += m[2::3] * z
        if not _all_finite(w):
            as_vector(v)
        out[i : i + _BLOCK] = w.T
    return out.reshape(shape)


def from_matrix(matrix, *, atol: float = 1e-6) -> np.ndarray:
    """Unit quaternion of a rotation matrix (the notes' "R2q"), with ``a ≥ 0``.

    The four quantities ``1 + tr R``, ``1 + 2R₀₀ − tr R``, ``1 + 2R₁₁ − tr R`` and
    ``1 + 2R₂₂ − tr R`` are ``4a², 4b², 4c², 4d²``. The largest of them (at least
    1) is the pivot ``4x²``: with sums and differences of off-diagonal entries,
    which are ``4x`` times the other components, it gives the vector ``4x q``,
    which is normalised (Shepperd 1978; Markley 2008). Unlike the trace-only
    formula, this is accurate to float64 precision for every rotation, including
    rotations by 180°, where ``a = 0``.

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
    rows = r.reshape(-1, 9)
    out = np.empty((rows.shape[0], 4))
    for i in range(0, rows.shape[0], _BLOCK):
        out[i : i + _BLOCK] = _quaternion_rows(_components(rows[i : i + _BLOCK]), r, atol).T
    return out.reshape(r.shape[:-2] + (4,))


def _quaternion_rows(entries: np.ndarray, r: np.ndarray, atol: float) -> np.ndarray:
    """Shepperd's method on a block: ``entries`` (9, n) are R00, R01, …, R22; rows of q (4, n).

    ``r`` is the whole argument, used only for the error message of a non-rotation.
    """
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = entries
    # On a failure the check is run on the whole argument, to report the index.
    err, det = _rotation_defects(entries)
    # Written so that a NaN (an overflow in a matrix far from a rotation) fails too.
    if not ((err <= atol).all() and (det > 0).all()):
        _check_rotation(r, atol)

    trace = r00 + r11 + r22
    # 4a², 4b², 4c², 4d² are 1 + tr R and 1 + 2Rᵢᵢ − tr R: the largest (at least 1) is
    # the pivot, and the other components come from sums and differences of
    # off-diagonal entries, without division.
    pivot = np.argmax(np.stack([trace, r00, r11, r22]), axis=0)
    s12, d12 = r21 + r12, r21 - r12  # 4cd, 4ab
    s02, d02 = r02 + r20, r02 - r20  # 4bd, 4ac
    s01, d01 = r10 + r01, r10 - r01  # 4bc, 4ad
    x = np.empty((4, pivot.shape[0]))
    # Columns: pivot a (4a², 4ab, 4ac, 4ad), b (4ab, 4b², 4bc, 4bd), c, d.
    np.choose(pivot, (1.0 + trace, d12, d02, d01), out=x[0])
    np.choose(pivot, (d12, 1.0 + 2.0 * r00 - trace, s01, s02), out=x[1])
    np.choose(pivot, (d02, s01, 1.0 + 2.0 * r11 - trace, s12), out=x[2])
    np.choose(pivot, (d01, s02, s12, 1.0 + 2.0 * r22 - trace), out=x[3])
    # Each column is 4x·q for the pivot component x ≠ 0; normalising removes the
    # factor, and its sign is fixed so that a ≥ 0.
    x /= np.sqrt((x[0] * x[0] + x[2] * x[2]) + (x[1] * x[1] + x[3] * x[3]))
    np.negative(x, where=x[0] < 0, out=x)
    return x


def _as_tolerance(atol) -> float:
    # A string, None, a complex number or an array is refused with the same message
    # as a negative or non-finite number, not with a TypeError from a comparison.
    try:
        ok = (
            np.ndim(atol) == 0
            and not np.iscomplexobj(atol)
            and not isinstance(atol, (str, bool, np.bool_))
        )
        value = float(atol) if ok else np.nan
    except (TypeError, ValueError):
        value = np.nan
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"Expected `atol` to be a positive finite number, got {atol!r}")
    return value


def _rotation_defects(entries) -> tuple[np.ndarray, np.ndarray]:
    """``max |RᵀR − I|`` and ``det R`` from the nine entries R00, R01, …, R22."""
    with np.errstate(over="ignore", invalid="ignore"):
        # Entries of a matrix far from a rotation may overflow here; the result is
        # then inf or nan, which fails the check and is reported as not orthogonal.
        return _defects(*entries)


def _defects(r00, r01, r02, r10, r11, r12, r20, r21, r22):
    c0, c1, c2 = (r00, r10, r20), (r01, r11, r21), (r02, r12, r22)

    def dot(x, y):
        return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]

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
    det = (
        r00 * (r11 * r22 - r21 * r12)
        - r10 * (r01 * r22 - r21 * r02)
        + r20 * (r01 * r12 - r11 * r02)
    )
    return err, det


def _check_rotation(r: np.ndarray, atol: float) -> None:
    """Raise, naming the first offending index, unless every matrix is a rotation."""
    err, det = _rotation_defects([r[..., i, j] for i in range(3) for j in range(3)])
    bad = ~(err <= atol)
    if bad.any():
        at = index_text(bad)
        raise ValueError(
            f"Expected `matrix` to be a rotation matrix: it is not orthogonal{at} "
            f"(max |RᵀR − I| = {float(np.max(err)):.3g} > atol = {atol:g})"
        )
    bad = ~(det > 0)
    if bad.any():
        at = index_text(bad)
        raise ValueError(
            f"Expected `matrix` to be a rotation matrix with determinant +1, got determinant "
            f"{float(np.min(det)):.3g}{at} (a reflection, not a rotation)"
        )

