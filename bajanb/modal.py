"""Modal analysis: undamped natural frequencies and mode shapes (Tables 4 and 5), and the
damped modes of the state-space form (damping ratios, overdamped wheel modes).

References
----------
.. [1] S. S. Rao, *Mechanical Vibrations*, 5th ed., 2004, Secs. 6.10-6.16 (the
   eigenvalue problem, modal analysis, complex eigenvalues of damped systems).
.. [P] "Dynamic analysis of Baja-type vehicle subjected to excitation by irregular road
   profile", Section 3.2, Tables 4 and 5.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike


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


def modal_analysis(M: ArrayLike, K: ArrayLike) -> Modes:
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


def free_vibration(
    M: ArrayLike, K: ArrayLike, u0: ArrayLike, v0: ArrayLike, t: ArrayLike
) -> np.ndarray:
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


class DampedModes(NamedTuple):
    """Result of :func:`damped_modes`, one entry per mode (n modes for n DoF).

    Attributes
    ----------
    natural_frequencies : ndarray, shape (n,)
        |lambda| / (2 pi) in Hz (for an overdamped pair sqrt(lambda_1 lambda_2) / (2 pi)),
        ascending: the order of the rows below.
    damped_frequencies : ndarray, shape (n,)
        Im(lambda) / (2 pi) in Hz; 0 where the mode is overdamped.
    damping_ratios : ndarray, shape (n,)
        zeta = -Re(lambda) / |lambda| (for an overdamped pair
        -(lambda_1 + lambda_2) / (2 sqrt(lambda_1 lambda_2)), > 1), dimensionless.
    overdamped : ndarray of bool, shape (n,)
        True where the mode's two eigenvalues are real: it decays without oscillating.
    shapes : ndarray of complex, shape (n, n)
        Displacement part of each mode's eigenvector as a column (for an overdamped mode,
        that of its slower root, ``eigenvalues[:, 0]``), unit 2-norm, phased so that its
        largest-magnitude entry is real and positive.
    eigenvalues : ndarray of complex, shape (n, 2)
        The two state-space eigenvalues of each mode in 1/s: a conjugate pair with the
        positive imaginary part first, or two real roots, the slower (less negative) first.
    """

    natural_frequencies: np.ndarray
    damped_frequencies: np.ndarray
    damping_ratios: np.ndarray
    overdamped: np.ndarray
    shapes: np.ndarray
    eigenvalues: np.ndarray


def _pair_real_roots(values, vectors):
    """Pair real eigenvalues whose displacement vectors are most nearly parallel."""
    unit = vectors / np.maximum(np.linalg.norm(vectors, axis=0), np.finfo(float).tiny)
    similarity = np.abs(unit.T @ unit)
    np.fill_diagonal(similarity, -1.0)
    left, pairs = set(range(len(values))), []
    for flat in np.argsort(similarity, axis=None)[::-1]:
        i, j = divmod(int(flat), len(values))
        if i in left and j in left and i != j:
            pairs.append((i, j))
            left -= {i, j}
    return pairs


def damped_modes(M: ArrayLike, C: ArrayLike, K: ArrayLike) -> DampedModes:
    """Damped modes of M x'' + C x' + K x = 0 from the state-space eigenvalues.

    The first-order form y' = A y with y = (x, x'),
    A = [[0, I], [-M^-1 K, -M^-1 C]], has 2n eigenvalues lambda (Rao, Mechanical
    Vibrations, Sec. 6.16, complex eigenvalue analysis). An underdamped mode is a conjugate
    pair lambda = -zeta omega_n +- i omega_n sqrt(1 - zeta^2); an overdamped mode is two
    real roots whose product is omega_n^2. Real roots are paired by the most nearly
    parallel displacement vectors: exact when the damping is proportional, a convention
    otherwise (then f_n and zeta of an overdamped pair depend on it; the roots do not).

    Parameters
    ----------
    M : ndarray, shape (n, n)
        Mass matrix, symmetric positive definite (kg, kg m^2).
    C : ndarray, shape (n, n)
        Damping matrix, symmetric positive semi-definite (N s/m, N m s/rad).
    K : ndarray, shape (n, n)
        Stiffness matrix, symmetric positive semi-definite (N/m, N m/rad).

    Returns
    -------
    DampedModes
        Natural and damped frequencies in Hz, damping ratios, overdamped flags, complex
        shapes, and the eigenvalues in 1/s, sorted by natural frequency.

    Examples
    --------
    One mass on a spring and dashpot, zeta = c / (2 sqrt(k m)):

    >>> m, k = 2.0, 800.0
    >>> for zeta in (0.1, 2.0):
    ...     modes = damped_modes([[m]], [[2 * zeta * np.sqrt(k * m)]], [[k]])
    ...     print(round(float(modes.natural_frequencies[0] * 2 * np.pi), 9),
    ...           round(float(modes.damping_ratios[0]), 9), bool(modes.overdamped[0]))
    20.0 0.1 False
    20.0 2.0 True

    With no damping the natural frequencies are those of :func:`modal_analysis`:

    >>> K2 = np.array([[2.0, -1.0], [-1.0, 1.0]]) * 100.0
    >>> bool(np.allclose(damped_modes(np.eye(2), np.zeros((2, 2)), K2).natural_frequencies,
    ...                  modal_analysis(np.eye(2), K2).frequencies, rtol=1e-10))
    True
    """
    M = check_symmetric("M", M)
    C = check_symmetric("C", C, M.shape[0])
    K = check_symmetric("K", K, M.shape[0])
    check_definite("M", M)
    check_definite("C", C, semi=True)
    check_definite("K", K, semi=True)
    n = M.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    values, vectors = scipy.linalg.eig(A)
    scale = max(np.abs(values).max(), 1.0)
    real = np.abs(values.imag) <= 1e-9 * scale
    roots, shapes = [], []
    for i in np.flatnonzero(~real & (values.imag > 0)):
        roots.append((values[i], np.conj(values[i])))  # positive imaginary part first
        shapes.append(vectors[:n, i])
    real_index = np.flatnonzero(real)
    for pair in _pair_real_roots(values[real_index].real, vectors[:n, real_index].real):
        slow, fast = sorted(real_index[list(pair)], key=lambda k: -values[k].real)
        roots.append((complex(values[slow].real), complex(values[fast].real)))
        shapes.append(vectors[:n, slow].real.astype(complex))  # the slower root's vector
    if len(roots) != n:
        raise ValueError("could not pair the state-space eigenvalues into n modes")
    roots = np.array(roots)
    overdamped = np.abs(roots[:, 0].imag) <= 1e-9 * scale
    omega_n = np.sqrt(np.abs(roots[:, 0] * roots[:, 1]))
    zeta = np.where(
        omega_n > 0, -(roots[:, 0] + roots[:, 1]).real / (2 * np.maximum(omega_n, 1e-300)), 0.0
    )
    omega_d = np.where(overdamped, 0.0, np.abs(roots[:, 0].imag))
    shapes = np.array(shapes).T
    shapes = shapes / np.linalg.norm(shapes, axis=0)
    largest = shapes[np.argmax(np.abs(shapes), axis=0), np.arange(n)]
    shapes = shapes * (np.abs(largest) / largest)
    order = np.argsort(omega_n, kind="stable")
    return DampedModes(
        omega_n[order] / (2 * np.pi),
        omega_d[order] / (2 * np.pi),
        zeta[order],
        overdamped[order],
        shapes[:, order],
        roots[order],
    )
