"""Undamped modal analysis: natural frequencies and mode shapes (Tables 4 and 5)."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import scipy.linalg


class Modes(NamedTuple):
    """Result of :func:`modal_analysis`; unpacks as ``frequencies, shapes``.

    Attributes
    ----------
    frequencies : ndarray, shape (n,)
        Undamped natural frequencies in Hz, ascending.
    shapes : ndarray, shape (n, n)
        Mode shapes as columns of unit 2-norm, in the order of `frequencies`
        (the paper's normalisation, Table 5). Each column's sign is chosen so its
        largest-magnitude entry is positive.
    """

    frequencies: np.ndarray
    shapes: np.ndarray


# Argument checks. The same short block sits in each core module (road, fullcar, modal,
# integration, comfort), so that each one can be copied alone; keep the copies alike.


def _real(name, value, low=-math.inf, high=math.inf, above=False, unit=""):
    """`value` as a float, if it is a finite real number (Python or numpy; not a bool, complex
    or str) with low <= value <= high (low < value if `above`); else TypeError/ValueError."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(
        value, (int, float, np.integer, np.floating)
    ):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__} {value!r:.50}")
    try:
        value = float(value)
    except OverflowError:
        value = math.inf
    if not (math.isfinite(value) and (value > low if above else value >= low) and value <= high):
        bounds = [f"{'>' if above else '>='} {low:g}"] if low > -math.inf else []
        bounds += [f"<= {high:g}"] if high < math.inf else []
        limits = "".join(f" and {bound}" for bound in bounds) + (f" {unit}" if unit else "")
        raise ValueError(f"{name} must be finite{limits}, got {value!r}")
    return value


def _array(name, value, shape=None, low=-math.inf, above=False):
    """`value` as a float ndarray, if it holds real numbers (not bools, complex or str), all
    finite and >= low (> low if `above`), with `shape` (a str entry is any length: ("T", 4))."""
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be an array of real numbers ({error})") from None
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{name} must hold real numbers, got an array of dtype {array.dtype}")
    if shape is not None and (
        array.ndim != len(shape)
        or any(isinstance(s, int) and s != n for s, n in zip(shape, array.shape, strict=False))
    ):
        wanted = "(" + ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
        raise ValueError(f"{name} must have shape {wanted}, got {array.shape}")
    array = array.astype(float, copy=False)
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite (it holds NaN or inf)")
    if np.any(array <= low if above else array < low):
        raise ValueError(f"{name} must be {'>' if above else '>='} {low:g}, got {array.min()!r}")
    return array


def check_symmetric(name, matrix, size=None):
    """Return `matrix` as a float array after checking it is square, finite and symmetric."""
    matrix = _array(name, matrix)
    if matrix.ndim != 2 or matrix.shape[0] != matrix.shape[1] or matrix.size == 0:
        raise ValueError(f"{name} must be a square matrix, got shape {matrix.shape}")
    if size is not None and matrix.shape[0] != size:
        raise ValueError(f"{name} must have shape ({size}, {size}) like M, got {matrix.shape}")
    scale = max(np.abs(matrix).max(), np.finfo(float).tiny)
    if np.abs(matrix - matrix.T).max() > 1e-10 * scale:
        raise ValueError(f"{name} must be symmetric")
    return matrix


def check_definite(name, matrix, semi=False):
    """Raise ValueError unless the symmetric `matrix` is positive (semi-)definite."""
    eigenvalues = np.linalg.eigvalsh(matrix)
    tolerance = 1e-12 * max(np.abs(eigenvalues).max(), np.finfo(float).tiny)
    if semi and eigenvalues.min() < -tolerance:
        raise ValueError(
            f"{name} must be positive semi-definite (lowest eigenvalue {eigenvalues.min():.3g})"
        )
    if not semi and eigenvalues.min() <= tolerance:
        raise ValueError(
            f"{name} must be positive definite (lowest eigenvalue {eigenvalues.min():.3g})"
        )


def _scaled_eigh(M, K):
    """eigh(K, M) on matrices scaled to unit size, so that extreme magnitudes do not overflow.

    Returns eigenvalues, M-orthonormal vectors of the scaled problem and the ratio by which the
    eigenvalues are to be multiplied (a float that may be inf or 0).
    """
    mass_scale = np.abs(M).max()
    stiffness_scale = max(np.abs(K).max(), np.finfo(float).tiny)
    eigenvalues, vectors = scipy.linalg.eigh(K / stiffness_scale, M / mass_scale)
    with np.errstate(over="ignore"):
        return eigenvalues, vectors, float(np.float64(stiffness_scale) / mass_scale)


def modal_analysis(M, K):
    """Natural frequencies and mode shapes of M x'' + K x = 0.

    Solves the generalised symmetric eigenproblem K phi = omega^2 M phi
    (``scipy.linalg.eigh``) and returns f = omega / (2 pi).

    Parameters
    ----------
    M : ndarray, shape (n, n)
        Mass matrix, symmetric positive definite (kg, kg m^2).
    K : ndarray, shape (n, n)
        Stiffness matrix, symmetric positive semi-definite (N/m, N m/rad).

    Returns
    -------
    Modes
        ``frequencies`` in Hz, shape (n,), ascending, and ``shapes``, shape (n, n),
        unit 2-norm columns in the same order.

    Examples
    --------
    Two equal masses m on springs k (wall-mass-mass): f = sqrt(k/m)(sqrt(5) -+ 1)/2 / (2 pi).

    >>> m, k = 1.0, (2 * np.pi) ** 2
    >>> f, shapes = modal_analysis(np.eye(2) * m, np.array([[2 * k, -k], [-k, k]]))
    >>> np.round(f, 6).tolist()
    [0.618034, 1.618034]
    >>> np.round(np.linalg.norm(shapes, axis=0), 12).tolist()
    [1.0, 1.0]
    """
    M = check_symmetric("M", M)
    K = check_symmetric("K", K, M.shape[0])
    check_definite("M", M)
    check_definite("K", K, semi=True)
    eigenvalues, vectors, scale = _scaled_eigh(M, K)
    frequencies = np.sqrt(np.clip(eigenvalues, 0.0, None)) * math.sqrt(scale) / (2.0 * np.pi)
    if not np.all(np.isfinite(frequencies)):
        raise ValueError("K / M is too large: the natural frequencies overflow")
    shapes = vectors / np.linalg.norm(vectors, axis=0)
    largest = shapes[np.argmax(np.abs(shapes), axis=0), np.arange(shapes.shape[1])]
    shapes = shapes * np.sign(largest)
    return Modes(frequencies, shapes)


def free_vibration(M, K, u0, v0, t):
    """Closed-form free vibration of M x'' + K x = 0 by modal superposition.

    With mass-normalised modes phi_i (phi_i^T M phi_i = 1) and omega_i > 0,
    x(t) = sum_i phi_i [q_i cos(omega_i t) + p_i / omega_i sin(omega_i t)],
    q_i = phi_i^T M u0, p_i = phi_i^T M v0 (Rao, Mechanical Vibrations, Sec. 6.14).
    It is the analytical reference of the paper's Table 3.

    Parameters
    ----------
    M : ndarray, shape (n, n)
        Mass matrix, symmetric positive definite.
    K : ndarray, shape (n, n)
        Stiffness matrix, symmetric positive definite.
    u0, v0 : ndarray, shape (n,)
        Initial displacement and velocity.
    t : array_like, shape (T,)
        Times in s.

    Returns
    -------
    ndarray, shape (T, n)
        Displacement at each time.

    Examples
    --------
    >>> x = free_vibration(np.eye(1), 4 * np.pi**2 * np.eye(1), [1.0], [0.0], [0.0, 0.25, 0.5])
    >>> np.round(x[:, 0], 12).tolist()  # cos(2 pi t)
    [1.0, 0.0, -1.0]
    """
    M = check_symmetric("M", M)
    K = check_symmetric("K", K, M.shape[0])
    check_definite("M", M)
    check_definite("K", K)
    n = M.shape[0]
    u0, v0 = _array("u0", u0, shape=(n,)), _array("v0", v0, shape=(n,))
    t = np.atleast_1d(_array("t", t))
    if t.ndim != 1:
        raise ValueError(f"t must be 1-D, got shape {t.shape}")
    eigenvalues, phi, scale = _scaled_eigh(M, K)
    phi = phi / math.sqrt(np.abs(M).max())  # phi^T M phi = I
    omega = np.sqrt(eigenvalues * scale)
    if not np.all(np.isfinite(omega)) or not np.all(omega > 0):
        raise ValueError("K / M gives natural frequencies that are not finite and > 0")
    q, p = phi.T @ M @ u0, phi.T @ M @ v0
    with np.errstate(all="ignore"):
        phase = np.outer(t, omega)
        response = (q * np.cos(phase) + p / omega * np.sin(phase)) @ phi.T
    if not np.all(np.isfinite(response)):
        raise ValueError("t, u0 or v0 is too large: omega t or the response overflows")
    return response
