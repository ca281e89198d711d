"""Wheel hop: tires that can only push, and bump stops, by Newmark with Newton-Raphson.

Displacements are measured from the static equilibrium of the car under gravity
(:func:`bajanb.fullcar.static_wheel_loads`), as in the linear model. A tire then
carries

    F = max(0, F_static + k_t (z_road - z_wheel) + c_t (dz_road/dt - dz_wheel/dt)),

so it never pulls, and its damper cannot glue the wheel to the road as it lifts
off. A bump stop is a stiff spring k_b on a suspension link that engages when the
link's stretch s passes +extension or -compression.

With the set of touching tires and engaged stops fixed, every force is linear, so
the residual of a Newmark step is piecewise linear in u[j+1]. Newton-Raphson with
its exact tangent (the effective stiffness of the current set) then moves from set
to set until the residual and the increment are below tolerance; the effective
stiffness of each set is factorised once and cached.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .modal import check_definite, check_symmetric


@dataclass(frozen=True)
class BumpStops:
    """Bump stops on the suspension links.

    Attributes
    ----------
    compression : float
        Suspension compression at which the stop engages, m (> 0).
    extension : float
        Suspension extension at which the droop stop engages, m (> 0).
    stiffness : float
        Stop stiffness, N/m (>= 0).
    """

    compression: float = 0.10
    extension: float = 0.10
    stiffness: float = 2.0e5

    def __post_init__(self):
        for name in ("compression", "extension"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be finite and > 0 m, got {value!r}")
        if not (math.isfinite(self.stiffness) and self.stiffness >= 0):
            raise ValueError(f"stiffness must be finite and >= 0 N/m, got {self.stiffness!r}")


class ConvergenceError(RuntimeError):
    """Newton-Raphson did not converge within a Newmark step."""


def newmark_contact(
    M,
    C,
    K,
    dt,
    tire_dof,
    tire_stiffness,
    tire_damping,
    static_load,
    z,
    z_rate,
    u0=None,
    v0=None,
    stop_rows=None,
    stops=None,
    beta=0.25,
    gamma=0.5,
    tolerance=1e-10,
    max_iterations=30,
):
    """Newmark integration with unilateral tires and optional bump stops.

    Solves M a + C v + K u = f_tire(u, v, t) + f_stop(u), u from static equilibrium,
    with Newton-Raphson at each step (see the module docstring).

    Parameters
    ----------
    M, C, K : ndarray, shape (n, n)
        Mass, damping and stiffness **without** the tires (the suspended structure).
    dt : float
        Time step in s.
    tire_dof : sequence of int, shape (w,)
        The DoF each tire acts on.
    tire_stiffness, tire_damping : ndarray, shape (w,)
        k_t in N/m and c_t in N s/m.
    static_load : ndarray, shape (w,)
        Static tire loads in N (what gravity puts on each tire at u = 0).
    z, z_rate : ndarray, shape (T, w)
        Road height and rate under each tire, m and m/s.
    u0, v0 : ndarray, shape (n,), optional
        Initial state, zero (static equilibrium) by default.
    stop_rows : ndarray, shape (s, n), optional
        Rows mapping u to each suspension link's stretch (extension positive).
    stops : BumpStops, optional
        Bump-stop limits and stiffness, used with `stop_rows`.
    beta, gamma : float, optional
        Newmark parameters, as in :func:`bajanb.newmark.newmark`.
    tolerance : float, optional
        Relative tolerance on the residual (to the largest force of the step's
        effective equation, at least the largest static load) and on the Newton
        increment (to the largest displacement).
    max_iterations : int, optional

    Returns
    -------
    u, v, a : ndarray, shape (T, n)
    tire_force : ndarray, shape (T, w)
        Total tire forces in N, static load included, >= 0.

    Raises
    ------
    ConvergenceError
        Naming the step and time at which Newton-Raphson failed.

    Examples
    --------
    A 10 kg wheel on a 40 kN/m tire, dropped 5 cm: it flies for sqrt(2 h / g) = 0.101 s.

    >>> g, m, k = 9.81, 10.0, 4.0e4
    >>> steps = 400
    >>> u, v, a, force = newmark_contact(
    ...     np.eye(1) * m, np.zeros((1, 1)), np.zeros((1, 1)), 1e-3, [0], [k], [0.0], [m * g],
    ...     np.zeros((steps, 1)), np.zeros((steps, 1)), u0=[m * g / k + 0.05])
    >>> round(float(np.argmax(force[:, 0] > 0) * 1e-3), 3)
    0.101
    """
    M = check_symmetric("M", M)
    n = M.shape[0]
    C = check_symmetric("C", C, n)
    K = check_symmetric("K", K, n)
    check_definite("M", M)
    if not (math.isfinite(dt) and dt > 0):
        raise ValueError(f"dt must be finite and > 0 s, got {dt!r}")
    if not (beta > 0 and gamma >= 0.5):
        raise ValueError("beta must be > 0 and gamma >= 1/2")
    tire_dof = np.asarray(tire_dof, dtype=int)
    kt = np.asarray(tire_stiffness, dtype=float)
    ct = np.asarray(tire_damping, dtype=float)
    preload = np.asarray(static_load, dtype=float)
    z, z_rate = np.asarray(z, dtype=float), np.asarray(z_rate, dtype=float)
    w = tire_dof.size
    if kt.shape != (w,) or ct.shape != (w,) or preload.shape != (w,):
        raise ValueError(f"tire_stiffness, tire_damping and static_load must have shape ({w},)")
    if z.ndim != 2 or z.shape[1] != w or z_rate.shape != z.shape:
        raise ValueError(f"z and z_rate must have shape (T, {w})")
    if not (np.all(np.isfinite(z)) and np.all(np.isfinite(z_rate))):
        raise ValueError("z and z_rate must be finite")
    rows = np.zeros((0, n)) if stop_rows is None or stops is None else np.asarray(stop_rows, float)
    steps = z.shape[0]
    u = np.zeros((steps, n))
    v = np.zeros((steps, n))
    a = np.zeros((steps, n))
    force = np.zeros((steps, w))
    for name, value, row in (("u0", u0, u), ("v0", v0, v)):
        value = np.zeros(n) if value is None else np.asarray(value, dtype=float)
        if value.shape != (n,) or not np.all(np.isfinite(value)):
            raise ValueError(f"{name} must be finite with shape ({n},), got shape {value.shape}")
        row[0] = value

    # Newmark constants (Rao, Sec. 11.7): a[j+1] = c0 (u[j+1] - u[j]) - c2 v[j] - c3 a[j]
    c0, c1 = 1 / (beta * dt**2), gamma / (beta * dt)
    c2, c3 = 1 / (beta * dt), 1 / (2 * beta) - 1
    c4, c5 = gamma / beta - 1, dt / 2 * (gamma / beta - 2)
    # effective load of the structure from the state at t_j: one product with [u; v; a]
    history = np.hstack([c0 * M + c1 * C, c2 * M + c4 * C, c3 * M + c5 * C])
    structure = np.hstack([M, C, K])  # residual: [M C K] [a; v; u] - load
    stop_k = 0.0 if stops is None else stops.stiffness
    low = -stops.compression if stops is not None else 0.0
    high = stops.extension if stops is not None else 0.0
    cache = {}

    def inverse(contact, state):
        """Inverse effective stiffness (the exact Newton tangent) of one contact/stop set."""
        key = (contact.tobytes(), state.tobytes())
        if key not in cache:
            effective = K + c0 * M + c1 * C
            effective[tire_dof, tire_dof] += contact * (kt + c1 * ct)
            engaged = rows[state != 0]
            effective += stop_k * engaged.T @ engaged
            cache[key] = np.linalg.inv(effective)
        return cache[key]

    def forces(j, uu, vv):
        """Tire forces (>= 0), contact set, stop load and stop set at t_j."""
        raw = preload + kt * (z[j] - uu[tire_dof]) + ct * (z_rate[j] - vv[tire_dof])
        load = np.zeros(n)
        load[tire_dof] = np.maximum(raw, 0.0) - preload
        state = np.zeros(rows.shape[0], dtype=np.int8)
        if rows.shape[0]:
            stretch = rows @ uu
            state[stretch > high] = 1
            state[stretch < low] = -1
            excess = np.where(state > 0, stretch - high, 0.0) + np.where(
                state < 0, stretch - low, 0.0
            )
            load -= stop_k * (rows.T @ excess)
        return np.maximum(raw, 0.0), (raw > 0).astype(float), load, state

    force[0], contact, load, state = forces(0, u[0], v[0])
    a[0] = np.linalg.solve(M, load - C @ v[0] - K @ u[0])  # equilibrium at t = 0
    load_scale = max(float(np.abs(preload).max()), 1.0)
    for j in range(steps - 1):
        un, vn, an = u[j], v[j], a[j]
        base = history @ np.concatenate([un, vn, an])
        # v[j+1] = c1 u[j+1] - moving, with `moving` known from step j
        moving = (c1 * un + c4 * vn + c5 * an)[tire_dof]
        road = preload + kt * z[j + 1] + ct * (z_rate[j + 1] + moving)
        # Newton-Raphson from the last step's contact/stop set; the residual is piecewise
        # linear, so a step that keeps its set lands on a zero residual
        for _ in range(max_iterations):
            constant = np.zeros(n)  # the set's tire and stop loads that do not depend on u[j+1]
            constant[tire_dof] = contact * road - preload
            if rows.shape[0]:
                engaged = state != 0
                offsets = np.where(state > 0, high, np.where(state < 0, low, 0.0))
                constant += stop_k * rows[engaged].T @ offsets[engaged]
            guess = inverse(contact, state) @ (base + constant)
            acc = c0 * (guess - un) - c2 * vn - c3 * an
            vel = vn + dt * ((1 - gamma) * an + gamma * acc)
            tires, new_contact, load, new_state = forces(j + 1, guess, vel)
            residual = structure @ np.concatenate([acc, vel, guess]) - load
            increment = inverse(new_contact, new_state) @ residual
            contact, state = new_contact, new_state
            # the residual against the largest force of the step's equation (its rounding
            # floor), the increment against the largest displacement
            force_scale = max(load_scale, float(np.abs(base).max()))
            small_residual = np.abs(residual).max() < tolerance * force_scale
            small_increment = np.abs(increment).max() < tolerance * max(np.abs(guess).max(), 1e-6)
            if small_residual and small_increment:
                break
        else:
            raise ConvergenceError(
                f"Newton-Raphson did not converge at step {j + 1} (t = {(j + 1) * dt:.6g} s) "
                f"after {max_iterations} iterations: residual {np.abs(residual).max():.3g} N"
            )
        u[j + 1], v[j + 1], a[j + 1], force[j + 1] = guess, vel, acc, tires
    return u, v, a, force
