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

Nonlinear springs and dampers (:mod:`bajanb.shocks`, passed as ``shocks``) are
piecewise linear too: on each segment of their tables the link force is linear,
so a segment is one more regime, and the same Newton-Raphson moves from regime to
regime with the exact tangent (each link adds (MR^2 k + c1 MR^2 c) r r^T, k and c
its segment's slopes). The fast path below treats a segment the same way: one more
part of the set, whose change ends a block; a link may pass a table point by
``TABLE_MARGIN`` (1e-9 m or m/s: a shaft at rest to rounding) before it changes
segment there, which moves its force by at most 1e-9 times the change of slope.

Two implementations give the same steps (to rounding):

- ``method="textbook"``: that Newton-Raphson loop, one step at a time.
- ``method="fast"``: event-driven. While the set does not change, a converged
  Newmark step is an affine map of the state, x[j+1] = A x[j] + B r[j+1] with
  x = (u, v, a) and r = (z, dz/dt, 1). A block of steps under the current set is
  then one prefix scan with the powers A, A^2, A^4, ... (a few matrix products,
  no Python loop over steps). The block is accepted up to the first step whose
  forces contradict the set: that step is where Newton-Raphson would change set,
  and the next block starts there with the set its forces point to, exactly the
  iterate Newton-Raphson moves to. Every accepted step passes the textbook's
  residual and increment tests, checked afterwards on the whole block. A step
  that fails them, or whose set the first two tries do not settle, is left to
  the textbook loop, and the blocks resume after it.

A hopping car is sensitive to small differences: on class H at 10 m/s a change of
one part in 1e12 (or the rounding of another summation order) grows e-fold about
every second, so two correct runs agree step for step over a second or two and in
their statistics (airborne share, a_w) over any length, not digit for digit over
twenty seconds (notebook 10).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .integration import _check_scheme
from .modal import check_definite, check_symmetric
from .road import _array, _real, _whole
from .shocks import Damper, ShockLinks, Spring


@dataclass(frozen=True)
class BumpStops:
    """Bump stops on the suspension links.

    Attributes
    ----------
    compression : float
        Suspension compression at which the stop engages, m (> 0, at most 10).
    extension : float
        Suspension extension at which the droop stop engages, m (> 0, at most 10).
    stiffness : float
        Stop stiffness, N/m (>= 0, at most 1e12).

    Python and numpy real numbers are accepted (stored as float); bools, complex
    values and strings are refused with a TypeError.
    """

    compression: float = 0.10
    extension: float = 0.10
    stiffness: float = 2.0e5

    def __post_init__(self):
        for name in ("compression", "extension"):
            value = _real(name, getattr(self, name), 0.0, 10.0, above=True, unit="m")
            object.__setattr__(self, name, value)
        stiffness = _real("stiffness", self.stiffness, 0.0, 1e12, unit="N/m")
        object.__setattr__(self, "stiffness", stiffness)


class ConvergenceError(RuntimeError):
    """Newton-Raphson did not converge within a Newmark step."""


class _Problem(NamedTuple):
    """Everything a contact step needs (internal; all SI)."""

    M: np.ndarray  # (n, n) structure without the tires
    C: np.ndarray
    K: np.ndarray
    dt: float
    beta: float
    gamma: float
    tire_dof: np.ndarray  # (w,)
    kt: np.ndarray  # (w,) N/m
    ct: np.ndarray  # (w,) N s/m
    preload: np.ndarray  # (w,) static tire loads, N
    z: np.ndarray  # (T, w) road under each tire, m
    z_rate: np.ndarray  # (T, w) m/s
    rows: np.ndarray  # (s, n) link stretches from u (s = 0 without stops)
    stop_k: float  # N/m
    low: float | np.ndarray  # -compression (from the stop reference), m
    high: float | np.ndarray  # extension, m
    tolerance: float
    max_iterations: int
    external: np.ndarray  # (n,) constant load (gravity in a drop test), N
    penetration: bool  # contact="penetration": a tire pushes only while compressed
    tables: object  # _Tables of `shocks`, or None
    shocks: ShockLinks | None  # nonlinear springs and dampers on links, or None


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
    method="fast",
    shocks=None,
    external_load=None,
    stop_reference=None,
    contact="force",
):
    """Newmark integration with unilateral tires and optional bump stops.

    Solves M a + C v + K u = f_tire(u, v, t) + f_stop(u) + f_shock(u, v) + f_ext,
    u from static equilibrium, with Newton-Raphson at each step (see the module
    docstring).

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
        Newmark parameters, as in :func:`bajanb.integration.newmark`.
    tolerance : float, optional
        Relative tolerance on the residual (to the largest force of the step's
        effective equation, at least the largest static load) and on the Newton
        increment (to the largest displacement).
    max_iterations : int, optional
        Newton iterations (contact/stop sets tried) per step before giving up.
    method : {"fast", "textbook"}, optional
        "fast" is the event-driven block solver, "textbook" the step-by-step
        Newton-Raphson loop (module docstring). They take the same steps to
        rounding: 1e-11 relative over half a second of class H, 1e-11 over 10 s of
        class E. Over longer rough runs the two part, as any two roundings do
        (module docstring). With `shocks` the table segments are part of the set in
        both; the two agree to 1e-11 over 3 s of class E with a digressive damper and
        a progressive spring.
    shocks : ShockLinks, optional
        Nonlinear springs and dampers on links (their linear parts must not be in
        `K` and `C`); each table segment is one more regime of the Newton iteration.
    external_load : ndarray, shape (n,), optional
        A constant load in N (gravity in a drop test); zero by default.
    stop_reference : ndarray, shape (s,), optional
        Link stretch in m from which each stop's compression and extension are
        counted (the static ride position when u = 0 is not it); zero by default.
    contact : {"force", "penetration"}, optional
        "force" (the module's law): a tire touches while its spring and damper
        force is positive, so a wheel coming down fast meets the ground c_t abs(v) / k_t
        early. "penetration": also only while the tire is compressed, F_static +
        k_t (z - u) > 0 (a tire in the air never pushes), as a drop test needs.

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

    In flight, average-acceleration Newmark is exact, u = u0 - g t^2 / 2:

    >>> t = np.arange(100) * 1e-3
    >>> bool(np.abs(u[:100, 0] - (m * g / k + 0.05 - g * t**2 / 2)).max() < 1e-15)
    True

    and the textbook loop takes the same steps through the landing and the bounce
    (to its own rounding, 2e-11 here: it forms a = c0 (u[j+1] - u[j]) - ..., c0 = 4e6):

    >>> book = newmark_contact(
    ...     np.eye(1) * m, np.zeros((1, 1)), np.zeros((1, 1)), 1e-3, [0], [k], [0.0], [m * g],
    ...     np.zeros((steps, 1)), np.zeros((steps, 1)), u0=[m * g / k + 0.05], method="textbook")
    >>> bool(np.abs(book[0] - u).max() < 1e-10 * np.abs(u).max())
    True
    """
    if method not in ("fast", "textbook"):
        raise ValueError(f"method must be 'fast' or 'textbook', got {method!r}")
    if contact not in ("force", "penetration"):
        raise ValueError(f"contact must be 'force' or 'penetration', got {contact!r}")
    M = check_symmetric("M", M)
    n = M.shape[0]
    C = check_symmetric("C", C, n)
    K = check_symmetric("K", K, n)
    check_definite("M", M)
    dt, beta, gamma = _check_scheme(M, dt, beta, gamma)
    # a relative tolerance above 1 accepts anything; one below rounding raises ConvergenceError
    tolerance = _real("tolerance", tolerance, 0.0, 1.0)
    max_iterations = _whole("max_iterations", max_iterations, 1)
    tire_dof = _dofs("tire_dof", tire_dof, n)
    w = tire_dof.size
    kt = _array("tire_stiffness", tire_stiffness, shape=(w,), low=0.0)
    ct = _array("tire_damping", tire_damping, shape=(w,), low=0.0)
    preload = _array("static_load", static_load, shape=(w,))
    z = _array("z", z, shape=("T", w))
    z_rate = _array("z_rate", z_rate, shape=(z.shape[0], w))
    if z.shape[0] < 1:
        raise ValueError(f"z must have shape (T, {w}) with T >= 1, got {z.shape}")
    rows = np.zeros((0, n))
    if stop_rows is not None and stops is not None:
        rows = _array("stop_rows", stop_rows, shape=("s", n))
    if stops is not None and not isinstance(stops, BumpStops):
        raise TypeError(f"stops must be a BumpStops or None, got {type(stops).__name__}")
    external = np.zeros(n) if external_load is None else _array("external_load", external_load)
    if external.shape != (n,):
        raise ValueError(f"external_load must have shape ({n},), got {external.shape}")
    if shocks is not None:
        shocks = _check_shocks(shocks, n)
    reference = 0.0
    if stop_reference is not None:
        reference = _array("stop_reference", stop_reference, shape=(rows.shape[0],))
    initial = []
    for name, value in (("u0", u0), ("v0", v0)):
        initial.append(np.zeros(n) if value is None else _array(name, value, shape=(n,)))
    problem = _Problem(
        M=M,
        C=C,
        K=K,
        dt=float(dt),
        beta=beta,
        gamma=gamma,
        tire_dof=tire_dof,
        kt=kt,
        ct=ct,
        preload=preload,
        z=z,
        z_rate=z_rate,
        rows=rows,
        stop_k=0.0 if stops is None else float(stops.stiffness),
        low=0.0 if stops is None else reference - stops.compression,
        high=0.0 if stops is None else reference + stops.extension,
        tolerance=tolerance,
        max_iterations=max_iterations,
        external=external,
        shocks=shocks,
        penetration=contact == "penetration",
        tables=None if shocks is None else _stack_tables(shocks),
    )
    steps = z.shape[0]
    state = np.zeros((steps, 3 * n))  # rows (u, v, a); the results are views into it
    force = np.zeros((steps, w))
    state[0, :n], state[0, n : 2 * n] = initial
    u0, v0 = state[0, :n], state[0, n : 2 * n]
    with np.errstate(all="ignore"):
        force[0], contact, load, stop_state = _forces(problem, 0, u0, v0)
        shock_load, regime = _shock_forces(problem, u0, v0)
        load = load + shock_load + problem.external
        try:
            state[0, 2 * n :] = np.linalg.solve(M, load - C @ v0 - K @ u0)  # equilibrium at t = 0
            if method == "textbook":
                _newton(problem, state, force, 0, contact, stop_state)
            else:
                _event_driven(problem, state, force, contact, stop_state, regime)
        except np.linalg.LinAlgError:  # a singular tangent, from an overflow on the way
            state[:] = np.nan  # reported below
    if not (_finite(state) and _finite(force)):
        raise ValueError(
            "the response overflows to inf or NaN: z, z_rate, u0, v0, external_load or the "
            "tire_stiffness too large, or dt too small or too large for M, C and K"
        )
    return state[:, :n], state[:, n : 2 * n], state[:, 2 * n :], force


def _finite(values):
    """Whether an array holds no inf or NaN (its max and min propagate them; no temporary)."""
    return values.size == 0 or bool(np.isfinite(values.max()) and np.isfinite(values.min()))


def _dofs(name, value, n):
    """Indices of DoF: a 1-D array of whole numbers in [0, n)."""
    try:
        dofs = np.atleast_1d(np.asarray(value))
    except ValueError:
        raise ValueError(
            f"{name} must be a 1-D sequence of DoF indices, got {value!r:.60}"
        ) from None
    if dofs.dtype.kind not in "iu":
        raise TypeError(f"{name} must hold whole numbers (DoF indices), got dtype {dofs.dtype}")
    if dofs.ndim != 1 or np.any(dofs < 0) or np.any(dofs >= n):
        raise ValueError(
            f"{name} must be a 1-D sequence of DoF indices in [0, {n}), got {value!r:.60}"
        )
    return dofs.astype(int)


def _constants(dt, beta, gamma):
    """Newmark constants (Rao, Sec. 11.7): a[j+1] = c0 (u[j+1] - u[j]) - c2 v[j] - c3 a[j]."""
    c0, c1 = 1 / (beta * dt**2), gamma / (beta * dt)
    c2, c3 = 1 / (beta * dt), 1 / (2 * beta) - 1
    c4, c5 = gamma / beta - 1, dt / 2 * (gamma / beta - 2)
    return c0, c1, c2, c3, c4, c5


def _history(p):
    """Effective load of the structure from the state at t_j, as one product with (u, v, a)."""
    c0, c1, c2, c3, c4, c5 = _constants(p.dt, p.beta, p.gamma)
    M, C = p.M, p.C
    return np.hstack([c0 * M + c1 * C, c2 * M + c4 * C, c3 * M + c5 * C])


def _inverse(p, contact, stop_state, regime=None):
    """Inverse effective stiffness (the exact Newton tangent) of one contact/stop set."""
    c0, c1 = _constants(p.dt, p.beta, p.gamma)[:2]
    effective = p.K + c0 * p.M + c1 * p.C
    effective[p.tire_dof, p.tire_dof] += contact * (p.kt + c1 * p.ct)
    engaged = p.rows[stop_state != 0]
    effective += p.stop_k * engaged.T @ engaged
    if p.shocks is not None:
        stiffness, damping = _shock_tangents(p, regime)
        rows = p.shocks.rows
        effective += rows.T @ ((stiffness + c1 * damping)[:, None] * rows)
    return np.linalg.inv(effective)


def _check_shocks(shocks, n):
    if not isinstance(shocks, ShockLinks):
        raise TypeError(f"shocks must be a ShockLinks, got {type(shocks).__name__}")
    rows = np.asarray(shocks.rows, dtype=float)
    count = rows.shape[0] if rows.ndim == 2 else -1
    if rows.ndim != 2 or rows.shape[1] != n:
        raise ValueError(f"shocks.rows must have shape (L, {n}), got {rows.shape}")
    if len(shocks.springs) != count or len(shocks.dampers) != count:
        raise ValueError(f"shocks needs one spring and one damper per row ({count})")
    for spring, damper in zip(shocks.springs, shocks.dampers, strict=True):
        if not isinstance(spring, Spring) or not isinstance(damper, Damper):
            raise TypeError("shocks.springs must hold Spring and shocks.dampers Damper objects")
    travel = np.asarray(shocks.spring_travel, dtype=float)
    static = np.asarray(shocks.static_force, dtype=float)
    if travel.shape != (count,) or static.shape != (count,):
        raise ValueError(f"shocks.spring_travel and shocks.static_force must have shape ({count},)")
    return ShockLinks(rows, tuple(shocks.springs), tuple(shocks.dampers), travel, static)


class _Tables(NamedTuple):
    """The springs' then the dampers' tables of the links, stacked and padded (internal)."""

    breaks: np.ndarray  # (2L, m) table points, padded with +inf
    slopes: np.ndarray  # (2L, m - 1) per segment, padded with 0
    intercepts: np.ndarray  # (2L, m - 1)
    last: np.ndarray  # (2L,) index of each table's last segment
    ratio: np.ndarray  # (2L,) motion ratios


def _stack_tables(shocks):
    tables = tuple(shocks.springs) + tuple(shocks.dampers)
    width = max(t.x.size for t in tables)
    breaks = np.full((len(tables), width), np.inf)
    slopes = np.zeros((len(tables), width - 1))
    intercepts = np.zeros((len(tables), width - 1))
    for i, table in enumerate(tables):
        breaks[i, : table.x.size] = table.x
        slopes[i, : table.slopes.size] = table.slopes
        intercepts[i, : table.intercepts.size] = table.intercepts
    last = np.array([t.x.size - 2 for t in tables])
    ratio = np.array([t.motion_ratio for t in tables])
    return _Tables(breaks, slopes, intercepts, last, ratio)


def _shock_forces(p, u, v):
    """Load of the nonlinear links on the DoF (N) and their regime (table segments).

    The regime holds each spring's segment, then each damper's.
    """
    if p.shocks is None:
        return np.zeros(u.shape), np.zeros(0, dtype=np.int32)
    tables, rows = p.tables, p.shocks.rows
    count = rows.shape[0]
    # spring travels x (m, compression +) and damper shaft velocities w (m/s, bump +)
    values = np.concatenate([p.shocks.spring_travel, np.zeros(count)])
    values -= tables.ratio * np.concatenate([rows @ u, rows @ v])
    regime = np.clip(np.sum(values[:, None] >= tables.breaks, axis=1) - 1, 0, tables.last)
    every = np.arange(2 * count)
    forces = tables.slopes[every, regime] * values + tables.intercepts[every, regime]
    wheel = tables.ratio * forces  # at the wheel, N
    link = wheel[:count] + wheel[count:] - p.shocks.static_force
    return rows.T @ link, regime.astype(np.int32)


def _shock_tangents(p, regime):
    """Wheel-side tangent stiffness (N/m) and damping (N s/m) of each link in a regime."""
    tables = p.tables
    count = p.shocks.rows.shape[0]
    tangent = tables.slopes[np.arange(2 * count), regime] * tables.ratio**2
    return tangent[:count], tangent[count:]


def _shock_constant(p, regime, moving):
    """The links' load in a regime that does not depend on u[j+1] (N).

    On its segments F_s(x) = k x + b and F_d(w) = c w + e, and w = -MR r (c1 u[j+1] -
    moving) by Newmark, so the link load is this constant minus the tangent times u[j+1].
    """
    tables, rows = p.tables, p.shocks.rows
    count = rows.shape[0]
    every = np.arange(2 * count)
    slope, intercept = tables.slopes[every, regime], tables.intercepts[every, regime]
    ratio = tables.ratio
    spring = ratio[:count] * (slope[:count] * p.shocks.spring_travel + intercept[:count])
    damper = ratio[count:] * intercept[count:]
    damper += ratio[count:] ** 2 * slope[count:] * (rows @ moving)
    return rows.T @ (spring + damper - p.shocks.static_force)


def _describe(p, contact, stop_state, regime):
    """The regime of a step in words, for error messages."""
    wheels = [i for i, touching in enumerate(np.asarray(contact) > 0) if touching]
    text = f"tires in contact {wheels} (of {p.tire_dof.size})"
    if p.rows.shape[0]:
        text += f", bump stops engaged {np.nonzero(stop_state)[0].tolist()}"
    if p.shocks is not None:
        count = len(p.shocks.springs)
        text += (
            f", spring table segments {np.asarray(regime[:count]).tolist()}, "
            f"damper table segments {np.asarray(regime[count:]).tolist()}"
        )
    return text


def _stop_state(p, stretch):
    """+1 where a link is past its extension stop, -1 past compression, else 0."""
    return np.where(stretch > p.high, 1, np.where(stretch < p.low, -1, 0)).astype(np.int8)


def _stop_limits(p, stop_state):
    """The limit each link's engaged stop pushes back from, m (0 where none is engaged)."""
    return np.where(stop_state > 0, p.high, np.where(stop_state < 0, p.low, 0.0))


def _gate(raw, spring):
    """contact="penetration": no tire force where the tire is not compressed (spring <= 0)."""
    return np.where(spring > 0, raw, np.minimum(raw, 0.0))


def _forces(p, j, u, v):
    """Tire forces (>= 0), contact set, load on the structure and stop set at t_j.

    `j` may be an index (u, v of shape (n,)) or a slice of steps (u, v of shape (k, n)).
    """
    raw = (
        p.preload + p.kt * (p.z[j] - u[..., p.tire_dof]) + p.ct * (p.z_rate[j] - v[..., p.tire_dof])
    )
    if p.penetration:
        raw = _gate(raw, p.preload + p.kt * (p.z[j] - u[..., p.tire_dof]))
    load = np.zeros(u.shape)
    load[..., p.tire_dof] = np.maximum(raw, 0.0) - p.preload
    stretch = u @ p.rows.T
    stop_state = _stop_state(p, stretch)
    excess = (stretch - _stop_limits(p, stop_state)) * (stop_state != 0)
    load -= p.stop_k * (excess @ p.rows)
    return np.maximum(raw, 0.0), (raw > 0).astype(float), load, stop_state


def _newton(p, state, force, start, contact, stop_state, end=None, regime=None):
    """The textbook loop: Newton-Raphson at every step from `start` to `end`, in place.

    Fills state[start + 1 : end + 1] (to the last step by default) and returns the
    contact and stop sets of the last step.
    """
    if regime is None:
        n = p.M.shape[0]
        regime = _shock_forces(p, state[start, :n], state[start, n : 2 * n])[1]
    n = p.M.shape[0]
    c0, c1, c2, c3, c4, c5 = _constants(p.dt, p.beta, p.gamma)
    history = _history(p)
    structure = np.hstack([p.M, p.C, p.K])  # residual: [M C K] [a; v; u] - load
    cache = {}

    def inverse(contact, stop_state, regime):
        key = (contact.tobytes(), stop_state.tobytes(), regime.tobytes())
        if key not in cache:
            cache[key] = _inverse(p, contact, stop_state, regime)
        return cache[key]

    load_scale = max(float(np.abs(p.preload).max()), 1.0)
    for j in range(start, state.shape[0] - 1 if end is None else end):
        un, vn, an = state[j, :n], state[j, n : 2 * n], state[j, 2 * n :]
        base = history @ state[j]
        # v[j+1] = c1 u[j+1] - moving, with `moving` known from step j
        moving_all = c1 * un + c4 * vn + c5 * an
        moving = moving_all[p.tire_dof]
        road = p.preload + p.kt * p.z[j + 1] + p.ct * (p.z_rate[j + 1] + moving)
        # Newton-Raphson from the last step's contact/stop set; the residual is piecewise
        # linear, so a step that keeps its set lands on a zero residual
        for _ in range(p.max_iterations):
            constant = np.zeros(n)  # the set's tire and stop loads that do not depend on u[j+1]
            constant[p.tire_dof] = contact * road - p.preload
            constant += p.stop_k * p.rows.T @ _stop_limits(p, stop_state)
            constant += p.external
            if p.shocks is not None:
                constant += _shock_constant(p, regime, moving_all)
            guess = inverse(contact, stop_state, regime) @ (base + constant)
            acc = c0 * (guess - un) - c2 * vn - c3 * an
            vel = vn + p.dt * ((1 - p.gamma) * an + p.gamma * acc)
            tires, new_contact, load, new_state = _forces(p, j + 1, guess, vel)
            shock_load, new_regime = _shock_forces(p, guess, vel)
            residual = structure @ np.concatenate([acc, vel, guess]) - load - shock_load
            residual -= p.external
            increment = inverse(new_contact, new_state, new_regime) @ residual
            contact, stop_state, regime = new_contact, new_state, new_regime
            # the residual against the largest force of the step's equation (its rounding
            # floor), the increment against the largest displacement
            force_scale = max(load_scale, float(np.abs(base).max()))
            small_residual = np.abs(residual).max() < p.tolerance * force_scale
            small_increment = np.abs(increment).max() < p.tolerance * max(np.abs(guess).max(), 1e-6)
            if small_residual and small_increment:
                break
        else:
            raise ConvergenceError(
                f"Newton-Raphson did not converge at step {j + 1} (t = {(j + 1) * p.dt:.6g} s) "
                f"after {p.max_iterations} iterations: residual {np.abs(residual).max():.3g} N; "
                f"last regime: {_describe(p, contact, stop_state, regime)}"
            )
        state[j + 1, :n], state[j + 1, n : 2 * n], state[j + 1, 2 * n :] = guess, vel, acc
        force[j + 1] = tires
    return contact, stop_state


SHORTEST_BLOCK, LONGEST_BLOCK = 32, 1024  # steps; blocks double while the set holds
SHORTEST_RESTART = 4  # steps, the least first block after a set change (`_restart_length`)
TABLE_MARGIN = 1e-9  # m or m/s a link may pass a table point by and keep its segment


def _affine_step(p, contact, stop_state, regime=None):
    """The converged Newmark step of one contact/stop set as x[j+1] = A x[j] + B r[j+1].

    x = (u, v, a), shape (3n,); r = (z, dz/dt, 1), shape (2w + 1,). Returns the
    transposes for row vectors: the powers (A^T, (A^T)^2, (A^T)^4, ...) up to
    LONGEST_BLOCK, B^T, and the inverse tangent of the set.
    """
    n = p.M.shape[0]
    c0, c1, c2, c3, c4, c5 = _constants(p.dt, p.beta, p.gamma)
    inverse = _inverse(p, contact, stop_state, regime)
    eye, zero = np.eye(n), np.zeros((n, n))
    on_tires = eye[:, p.tire_dof] * contact  # (n, w): the touching tires' columns
    moving = np.hstack([c1 * eye, c4 * eye, c5 * eye])[p.tire_dof]  # (w, 3n)
    constant = on_tires @ p.preload - eye[:, p.tire_dof] @ p.preload
    constant += p.stop_k * p.rows.T @ _stop_limits(p, stop_state)
    constant += p.external
    # u[j+1] = inverse (history x + touching tires' k_t z + c_t (dz/dt + moving x) + constant)
    A_u = _history(p) + on_tires @ (p.ct[:, None] * moving)
    if p.shocks is not None:  # the links' segments: their constant, and c MR^2 r.moving
        constant += _shock_constant(p, regime, np.zeros(n))
        rows = p.shocks.rows
        gain = _shock_tangents(p, regime)[1]
        A_u += rows.T @ (gain[:, None] * (rows @ np.hstack([c1 * eye, c4 * eye, c5 * eye])))
    A_u = inverse @ A_u
    B_u = inverse @ np.hstack([on_tires * p.kt, on_tires * p.ct, constant[:, None]])
    # then the Newmark relations give a[j+1] and v[j+1]
    A_a = c0 * A_u - np.hstack([c0 * eye, c2 * eye, c3 * eye])
    A_v = np.hstack([zero, eye, p.dt * (1 - p.gamma) * eye]) + p.dt * p.gamma * A_a
    A = np.vstack([A_u, A_v, A_a])
    B = np.vstack([B_u, p.dt * p.gamma * c0 * B_u, c0 * B_u])
    powers = [A.T]
    while 2 ** len(powers) < LONGEST_BLOCK:
        powers.append(powers[-1] @ powers[-1])
    return powers, B.T, inverse


class _Readout(NamedTuple):
    """What the fast path reads off each block's states (internal; see `_readout`)."""

    matrix: np.ndarray  # (3n, w + s + 2L + 2n): x -> raw tires, stretches, links, [K C M] x, load
    at: int  # the column where [K C M] (u, v, a) starts
    links: int  # L, nonlinear links (0 without `shocks`)
    link_base: np.ndarray  # (2L,) spring travels at u = 0, then zero shaft velocities
    road: np.ndarray  # (T, 2w + 1) r[j] = (z, dz/dt, 1)
    from_road: np.ndarray  # (T, w) the road's part of the raw tire forces, N
    retries: int  # sets a contradicting step may point to before the textbook loop
    load_scale: float  # the textbook's smallest force scale, N
    constant_load: np.ndarray  # (n,) static tire loads on their DoF less the external load, N


def _readout(p):
    """One product per block gives, for every step, all the fast path reads (`_Readout`).

    The raw tire forces and the link stretches (which decide the set), the links'
    travels and shaft velocities (their table segments), the structure's [K C M]
    (u, v, a) (equilibrium) and the effective load that step puts on the next (the
    textbook's force scale).
    """
    n, w, s = p.M.shape[0], p.tire_dof.size, p.rows.shape[0]
    links = 0 if p.shocks is None else p.shocks.rows.shape[0]
    readout = np.zeros((3 * n, w + s))
    readout[p.tire_dof, np.arange(w)] = -p.kt
    readout[n + p.tire_dof, np.arange(w)] = -p.ct
    readout[:n, w:] = p.rows.T
    link_base = np.zeros(0)
    if links:  # then the links' stretches and stretch rates (their table segments)
        moves = np.zeros((3 * n, 2 * links))
        moves[:n, :links], moves[n : 2 * n, links:] = p.shocks.rows.T, p.shocks.rows.T
        readout = np.hstack([readout, moves])
        link_base = np.concatenate([p.shocks.spring_travel, np.zeros(links)])
    # table segments (one kink at a time) may need a few sets before the textbook loop
    retries = 1 if not links else max(min(4, p.max_iterations - 1), 1)
    readout = np.hstack([readout, np.vstack([p.K, p.C, p.M]), _history(p).T])
    steps = p.z.shape[0]
    on_dof = np.zeros((w, n))
    on_dof[np.arange(w), p.tire_dof] = 1.0
    road = np.empty((steps, 2 * w + 1))  # r[j] = (z, dz/dt, 1), built in place
    road[:, :w], road[:, w : 2 * w], road[:, -1] = p.z, p.z_rate, 1.0
    from_road = p.kt * p.z  # preload + k_t z + c_t dz/dt, with one temporary less
    from_road += p.preload
    from_road += p.ct * p.z_rate
    return _Readout(
        matrix=readout,
        at=w + s + 2 * links,
        links=links,
        link_base=link_base,
        road=road,
        from_road=from_road,
        retries=retries,
        load_scale=max(float(np.abs(p.preload).max()), 1.0),
        constant_load=p.preload @ on_dof - p.external,
    )


class _SetMap(NamedTuple):
    """The fast path's view of one contact/stop/segment set (internal)."""

    powers: list  # (A^T)^(2^l), (3n, 3n) each, up to LONGEST_BLOCK
    road_map: np.ndarray  # B^T, (2w + 1, 3n)
    inverse_T: np.ndarray  # (n, n) transposed inverse tangent
    readout: np.ndarray  # the view's readout, its [K C M] columns less the touching tires
    road_residual: np.ndarray  # (2w + 1, n) the residual's part from r = (z, dz/dt, 1), N
    weights: np.ndarray  # (n, 2n) residual -> (residual, increment) over their floors
    contact: np.ndarray  # (w,) bool
    link_low: np.ndarray  # (2L,) the links' segment starts less TABLE_MARGIN (-inf: none)
    link_high: np.ndarray  # (2L,) their ends plus TABLE_MARGIN (+inf: none)


def _set_map(p, view, contact, stop_state, regime):
    """The affine step of a set (`_affine_step`) and what its tests need.

    Where the set holds a tire pushes its raw force exactly where it touches, so the
    equilibrium residual [K C M] (u, v, a) - tire and external loads is linear in x and
    r: its x part joins the readout, its r part is `road_residual`. `weights` scale the
    residual and the Newton increment by the smallest thresholds of any step (tolerance
    times the largest static load, and times 1e-6 m).
    """
    powers, road_map, inverse = _affine_step(p, contact, stop_state, regime)
    n, w = p.M.shape[0], p.tire_dof.size
    tire_load = np.zeros((w, n))  # a touching tire's raw force onto its DoF
    tire_load[np.arange(w), p.tire_dof] = contact
    readout = view.matrix.copy()
    readout[:, view.at : view.at + n] -= view.matrix[:, :w] @ tire_load
    raw_from_road = np.vstack([np.diag(p.kt), np.diag(p.ct), p.preload])  # r -> raw, (2w+1, w)
    road_residual = -raw_from_road @ tire_load
    road_residual[-1] += view.constant_load
    inverse_T = np.ascontiguousarray(inverse.T)
    with np.errstate(divide="ignore", invalid="ignore"):  # tolerance 0: no whole-block test
        weights = np.hstack(
            [np.eye(n) / (p.tolerance * view.load_scale), inverse_T / (p.tolerance * 1e-6)]
        )
    low, high, slopes, intercepts = _segment_bounds(p, regime)
    if view.links:
        _fold_links(p, view, readout, road_residual, slopes, intercepts)
    return _SetMap(
        powers, road_map, inverse_T, readout, road_residual, weights, contact.copy(), low, high
    )


def _fold_links(p, view, readout, road_residual, slopes, intercepts):
    """Fold the links' forces on the set's segments into the residual's readout, in place.

    On its segment a link's force is linear in its travel or shaft velocity y (the
    readout's link columns): the wheel sees MR (slope (y0 - MR y) + intercept), y0 the
    spring's travel at u = 0 (0 for a damper). Less the static force, onto the DoF
    through the link's row, its y part joins the [K C M] columns, the rest the
    residual's constant (the last row of `road_residual`).
    """
    rows = np.vstack([p.shocks.rows, p.shocks.rows])  # (2L, n): springs, then dampers
    ratio, at, n = p.tables.ratio, view.at, p.M.shape[0]
    readout[:, at : at + n] += view.matrix[:, at - ratio.size : at] @ (
        (ratio**2 * slopes)[:, None] * rows
    )
    wheel = ratio * (slopes * view.link_base + intercepts)  # at y = 0, N
    road_residual[-1] -= wheel @ rows - p.shocks.static_force @ p.shocks.rows


def _segment_bounds(p, regime):
    """The regime's segments of the links: where each holds (with TABLE_MARGIN), its line.

    Returns (low, high, slopes, intercepts), shape (2L,) each; empty without links. A
    value on a table point (a shaft at rest, to rounding) may stay on either side: the
    force is continuous there, so the set is left only past the margin.
    """
    if p.shocks is None:
        empty = np.zeros(0)
        return empty, empty, empty, empty
    tables = p.tables
    every = np.arange(tables.ratio.size)
    low = np.where(regime > 0, tables.breaks[every, regime], -np.inf) - TABLE_MARGIN
    high = np.where(regime < tables.last, tables.breaks[every, regime + 1], np.inf)
    return low, high + TABLE_MARGIN, tables.slopes[every, regime], tables.intercepts[every, regime]


def _block(p, view, step_map, state, j, size):
    """Steps j + 1 .. j + size under one set, written into `state`; returns their readout.

    The prefix scan: x[k] = sum_i x[i] (A^T)^(k - i), with A^(2^l) doubling the reach.
    Row k depends on rows up to k only, so the steps do not depend on `size` (but for
    rounding: BLAS may sum a product of more rows in another order). Returns
    the readout of steps j .. j + size, shape (size + 1, columns).
    """
    x = state[j + 1 : j + 1 + size]
    np.matmul(view.road[j + 1 : j + 1 + size], step_map.road_map, out=x)
    x[0] += state[j] @ step_map.powers[0]
    reach = 1
    for power in step_map.powers:
        if reach >= size:
            break
        x[reach:] += x[:-reach] @ power
        reach *= 2
    return state[j : j + 1 + size] @ step_map.readout


def _first(flags, size):
    """The first row of a (size, k) boolean table that holds a True (size if none)."""
    first = int(flags.argmax())  # a boolean table's first True, or 0
    return first // flags.shape[1] if flags.flat[first] else size


def _contradiction(p, view, step_map, out, x, j, stop_state):
    """Raw tire forces of a block, and its first step whose forces contradict the set.

    Returns raw (size, w) in N, that step's index in the block (size if none), the stop
    states of the block, and the links' table segments at that step
    (None where not modelled, or where no step contradicts the set).
    """
    w, s, links = p.tire_dof.size, p.rows.shape[0], view.links
    size = x.shape[0]
    raw = out[1:, :w] + view.from_road[j + 1 : j + 1 + size]
    if p.penetration:
        spring = p.preload + p.kt * (p.z[j + 1 : j + 1 + size] - x[:, p.tire_dof])
        raw = _gate(raw, spring)
    kept = _first((raw > 0) != step_map.contact, size)
    stops_now = segments = None
    if s:
        stops_now = _stop_state(p, out[1:, w : w + s])
        kept = min(kept, _first(stops_now != stop_state, size))
    if links:  # spring travels and damper shaft velocities, and their segments
        values = view.link_base - p.tables.ratio * out[1:, w + s : view.at]
        outside = values < step_map.link_low  # past the set's segments and the margin
        outside |= values > step_map.link_high
        kept = min(kept, _first(outside, size))
        if kept < size:  # the segments of the step that contradicts the set, that row only
            segments = (values[kept][:, None] >= p.tables.breaks).sum(axis=1) - 1
            segments = np.minimum(np.maximum(segments, 0), p.tables.last)
    return raw, kept, stops_now, segments


def _residual(p, view, step_map, out, j, kept, stop_state):
    """The textbook's equilibrium residual of the first `kept` steps of a block, N.

    On those steps the set holds (`_set_map`): the readout's [K C M] columns and
    `road_residual` give the tires' and the links' part (`_fold_links`), the engaged
    stops add theirs.
    """
    n, w, s = p.M.shape[0], p.tire_dof.size, p.rows.shape[0]
    residual = out[1 : kept + 1, view.at : view.at + n] + (
        view.road[j + 1 : j + 1 + kept] @ step_map.road_residual
    )
    if s:  # an engaged stop pushes back on its excess over the limit
        stretch = out[1 : kept + 1, w : w + s]
        excess = (stretch - _stop_limits(p, stop_state)) * (stop_state != 0)
        residual += p.stop_k * excess @ p.rows
    return residual


def _passed(p, view, step_map, out, x, residual):
    """How many of a block's first steps pass the textbook's residual and increment tests.

    The residual against the largest force of the step's effective equation (at least
    the largest static load), the Newton increment against the largest displacement
    (at least 1e-6 m). One test on the whole block first: a largest residual and
    increment below those floors (`_SetMap.weights`) pass every step; only a block
    that fails it is tested step by step.
    """
    n, kept, tolerance = p.M.shape[0], residual.shape[0], p.tolerance
    if np.abs(residual @ step_map.weights).max() < 1.0:  # NaN fails, as in the textbook
        return kept
    increment = np.abs(residual @ step_map.inverse_T)
    base = out[:kept, -n:]  # the load of step k - 1 onto step k
    force_scale = np.maximum(np.abs(base).max(axis=1), view.load_scale)
    length = np.maximum(np.abs(x[:kept, :n]).max(axis=1), 1e-6)
    passed = (np.abs(residual).max(axis=1) < tolerance * force_scale) & (
        increment.max(axis=1) < tolerance * length
    )
    return kept if passed.all() else int(np.argmin(passed))


def _restart_length(held):
    """The first block after a set change: twice the steps the last set held, as a power of 2.

    From SHORTEST_RESTART to SHORTEST_BLOCK steps. Where sets change every few steps (a
    damper's knee and its bump/rebound point, crossed many times a second) a block of
    SHORTEST_BLOCK would mostly compute steps that are thrown away; where they hold long,
    the block is SHORTEST_BLOCK as before. A block's steps do not depend on its length
    (`_block`) but for rounding, so this changes the work, not the result.
    """
    return min(SHORTEST_BLOCK, max(SHORTEST_RESTART, 1 << (2 * held).bit_length()))


def _event_driven(p, state, force, contact, stop_state, regime=None):
    """The fast path (module docstring): blocks of affine steps between set changes."""
    steps, n = state.shape[0], p.M.shape[0]
    if regime is None:
        regime = _shock_forces(p, state[0, :n], state[0, n : 2 * n])[1]
    view = _readout(p)
    maps = {}
    contact = contact > 0
    j, length, tries, held = 0, SHORTEST_BLOCK, 0, 0
    while j < steps - 1:
        key = (contact.tobytes(), stop_state.tobytes(), regime.tobytes())
        if key not in maps:
            maps[key] = _set_map(p, view, contact, stop_state, regime)
        step_map = maps[key]
        size = min(length, steps - 1 - j)
        out = _block(p, view, step_map, state, j, size)
        x = state[j + 1 : j + 1 + size]
        raw, kept, stops_now, segments = _contradiction(p, view, step_map, out, x, j, stop_state)
        if kept:
            tries = 0
            residual = _residual(p, view, step_map, out, j, kept, stop_state)
            good = _passed(p, view, step_map, out, x, residual)
            np.maximum(raw[:good], 0.0, out=force[j + 1 : j + 1 + good])
            j, held = j + good, held + good
            if good < kept:  # a step failed the tests: leave it to the textbook loop
                contact, stop_state = _newton(p, state, force, j, contact, stop_state, j + 1)
                contact, j, length, tries, held = contact > 0, j + 1, SHORTEST_BLOCK, 0, 0
                regime = _shock_forces(p, state[j, :n], state[j, n : 2 * n])[1]
                continue
        if kept == size:
            length = min(2 * length, LONGEST_BLOCK)
            continue
        # step j + 1 contradicts the set
        if tries < view.retries:  # Newton's next iterate: the set that step's forces point to
            if p.max_iterations <= 1:
                raise ConvergenceError(
                    f"Newton-Raphson did not converge at step {j + 1} "
                    f"(t = {(j + 1) * p.dt:.6g} s) after {p.max_iterations} iterations; "
                    f"last regime: {_describe(p, contact, stop_state, regime)}"
                )
            contact, tries = raw[kept] > 0, tries + 1
            if stops_now is not None:
                stop_state = stops_now[kept]
            if segments is not None:
                regime = segments.astype(np.int32)
        else:  # that set does not hold either: a harder step, for the textbook loop
            contact, stop_state = _newton(p, state, force, j, contact, stop_state, j + 1)
            contact, j, tries = contact > 0, j + 1, 0
            regime = _shock_forces(p, state[j, :n], state[j, n : 2 * n])[1]
        length, held = _restart_length(held), 0
