"""Undamped modal analysis: natural frequencies and mode shapes (Tables 4 and 5)."""

from __future__ import annotations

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


def check_symmetric(name, matrix, size=None):
    """Return `matrix` as a float array after checking it is square, finite and symmetric."""
    matrix = np.asarray(matrix, dtype=float)
    if matrix.ndim != 2 or matrix.shape[0] != matrix.shape[1]:
        raise ValueError(f"{name} must be a square matrix, got shape {matrix.shape}")
    if size is not None and matrix.shape[0] != size:
        raise ValueError(f"{name} must have shape ({size}, {size}) like M, got {matrix.shape}")
    if not np.all(np.isfinite(matrix)):
        raise ValueError(f"{name} must be finite")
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
    eigenvalues, vectors = scipy.linalg.eigh(K, M)
    frequencies = np.sqrt(np.clip(eigenvalues, 0.0, None)) / (2.0 * np.pi)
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
    u0, v0 = (np.asarray(x, dtype=float) for x in (u0, v0))
    if u0.shape != (n,) or v0.shape != (n,):
        raise ValueError(f"u0 and v0 must have shape ({n},)")
    t = np.atleast_1d(np.asarray(t, dtype=float))
    eigenvalues, phi = scipy.linalg.eigh(K, M)  # phi^T M phi = I
    omega = np.sqrt(eigenvalues)
    q, p = phi.T @ M @ u0, phi.T @ M @ v0
    modal = q * np.cos(np.outer(t, omega)) + p / omega * np.sin(np.outer(t, omega))
    return modal @ phi.T
