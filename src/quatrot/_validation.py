"""Input checks shared by every public function.

Each check converts its argument to a float64 array and raises a ``ValueError``
that names the argument, what was expected and what was given. The checks run
once at the boundary of a public function; the formulas behind them assume
valid input.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "as_array",
    "as_quaternion",
    "as_scalar",
    "as_vector",
    "broadcast_leading",
    "index_text",
    "require_nonzero",
]


def _shape_text(shape: tuple[int, ...]) -> str:
    return "(..., " + ", ".join(str(n) for n in shape) + ")" if shape else "(...)"


def _all_finite(arr: np.ndarray) -> bool:
    # A sum is NaN or infinite whenever any term is, so a finite sum proves that
    # every element is finite in one fast pass without a boolean temporary. A sum
    # can also overflow for finite input, so only a non-finite sum is re-checked
    # element by element.
    if arr.size == 0:
        return True
    with np.errstate(over="ignore", invalid="ignore"):
        total = np.add.reduce(arr, axis=None)
    return bool(np.isfinite(total)) or bool(np.isfinite(arr).all())


def as_array(x, name: str, trailing: tuple[int, ...], *, finite: bool = True) -> np.ndarray:
    """Return ``x`` as a finite float64 array whose shape ends with ``trailing``.

    ``finite=False`` leaves the finiteness check to the caller (which must do it).
    """
    expected = f"Expected `{name}` to be a real array of shape {_shape_text(trailing)}"
    try:
        # Converting without a dtype first shows a list of complex numbers as complex
        # (and a ragged list fails here, with a message that names the argument).
        arr = np.asarray(x)
    except (TypeError, ValueError, OverflowError) as exc:
        raise ValueError(f"{expected}: {exc}") from None
    if np.iscomplexobj(arr):
        raise ValueError(f"Expected `{name}` to be real, got a complex array")
    # Booleans and strings would convert silently (True -> 1.0, "1" -> 1.0): a
    # caller passing them has made a mistake that a number would hide.
    if arr.dtype.kind not in "iufO":
        raise ValueError(f"{expected}, got an array of dtype {arr.dtype}")
    try:
        arr = np.asarray(arr, dtype=np.float64)
    except (TypeError, ValueError, OverflowError) as exc:
        raise ValueError(f"{expected}: {exc}") from None
    k = len(trailing)
    if arr.ndim < k or arr.shape[arr.ndim - k :] != trailing:
        raise ValueError(
            f"Expected `{name}` to have shape {_shape_text(trailing)}, got {arr.shape}"
        )
    if finite and not _all_finite(arr):
        raise ValueError(f"Expected `{name}` to be finite, but it contains NaN or infinity")
    return arr


def broadcast_leading(**arrays: tuple[np.ndarray, int]) -> tuple[int, ...]:
    """The broadcast shape of the leading axes of named arrays.

    Each keyword is an argument's name and ``(array, k)``, where the last ``k`` axes
    of the array are its own (4 for a quaternion: ``k = 1``; a matrix: ``k = 2``;
    a batch of scalars: ``k = 0``). Shapes that do not broadcast raise a
    ``ValueError`` naming every argument and its shape.
    """
    leading = {name: arr.shape[: arr.ndim - k] for name, (arr, k) in arrays.items()}
    try:
        return np.broadcast_shapes(*leading.values())
    except ValueError:
        listed = ", ".join(f"`{name}` {shape}" for name, shape in leading.items())
        raise ValueError(
            f"Expected the leading shapes of {listed} to broadcast together"
        ) from None


def as_quaternion(q, name: str = "q") -> np.ndarray:
    """Return ``q`` as a finite float64 array of shape ``(..., 4)``."""
    return as_array(q, name, (4,))


def as_vector(v, name: str = "v") -> np.ndarray:
    """Return ``v`` as a finite float64 array of shape ``(..., 3)``."""
    return as_array(v, name, (3,))


def as_scalar(x, name: str) -> np.ndarray:
    """Return ``x`` as a finite float64 array of any shape (a batch of scalars)."""
    return as_array(x, name, ())


def require_nonzero(sq_norm: np.ndarray, name: str, what: str = "quaternion") -> None:
    """Raise if any entry of ``sq_norm`` (a squared norm) is zero.

    The squared norm is what the caller needs anyway, so passing it in avoids a
    second pass over the data.
    """
    zero = sq_norm == 0.0
    if zero.any():
        raise ValueError(
            f"Expected `{name}` to be a non-zero {what}, got a zero {what}{index_text(zero)}"
        )


def index_text(mask: np.ndarray) -> str:
    """`` at index (i, j)`` of the first true entry of ``mask``; empty for a scalar."""
    if np.ndim(mask) == 0:
        return ""
    return f" at index {tuple(int(i) for i in np.argwhere(mask)[0])}"
