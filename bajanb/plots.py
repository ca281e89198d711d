"""Figures for the notebooks (needs matplotlib: ``pip install bajanb[plot]``).

Plotting only: every number drawn here comes from the other modules.
"""

from __future__ import annotations

import numpy as np

from .fullcar import BAJA, DOF_NAMES

_SLANT = np.array([0.45, 0.30])  # oblique projection of the y axis (left = up-right)


def _project(x, y, z):
    return x + _SLANT[0] * y, z + _SLANT[1] * y


def _spring(ax, x, y_bottom, y_top, width=0.05, coils=5, **style):
    ys = np.linspace(y_bottom, y_top, 2 * coils + 3)
    xs = np.full_like(ys, x)
    xs[1:-1:2] += width
    xs[2:-1:2] -= width
    xs[1], xs[-2] = x, x
    ax.plot(xs, ys, color="0.2", lw=1.0, **style)


def _damper(ax, x, y_bottom, y_top, width=0.035):
    middle = 0.5 * (y_bottom + y_top)
    ax.plot([x, x], [y_bottom, middle], color="0.2", lw=1.0)
    ax.plot(
        [x - width, x - width, x + width, x + width],
        [middle + 0.05, middle - 0.03, middle - 0.03, middle + 0.05],
        color="0.2",
        lw=1.0,
    )
    ax.plot([x - 0.7 * width, x + 0.7 * width], [middle, middle], color="0.2", lw=2.0)
    ax.plot([x, x], [middle, y_top], color="0.2", lw=1.0)


def _link(ax, x, y_bottom, y_top, k_label, c_label):
    _spring(ax, x - 0.06, y_bottom, y_top)
    _damper(ax, x + 0.06, y_bottom, y_top)
    ax.plot([x - 0.06, x + 0.06], [y_bottom, y_bottom], color="0.2", lw=1.0)
    ax.plot([x - 0.06, x + 0.06], [y_top, y_top], color="0.2", lw=1.0)
    ax.text(x - 0.13, 0.5 * (y_bottom + y_top), k_label, ha="right", va="center", fontsize=8)
    ax.text(x + 0.13, 0.5 * (y_bottom + y_top), c_label, ha="left", va="center", fontsize=8)


def draw_full_car(ax=None, params=BAJA):
    """Draw the 8-DoF full-car model of the paper's Figure 1, labelled with Table 2's symbols.

    Oblique view: x forward to the right, y (left) into the page. Seat (m1, k1, c1)
    on the body (m2, I_p, I_r); suspensions k2..k5, c2..c5; wheels m3..m6; tires
    k6..k9, c6..c9; road inputs under each tire. Geometry from `params` (to scale
    in x and y).

    Parameters
    ----------
    ax : matplotlib Axes, optional
    params : FullCarParameters, optional

    Returns
    -------
    matplotlib Axes
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon, Rectangle

    if ax is None:
        _, ax = plt.subplots(figsize=(9, 6))
    ground, wheel_h, body_h = 0.0, 0.45, 1.0
    corners = params.corner_positions  # FR, FL, RL, RR
    # wheel (m3..m6), DoF (z5..z8), spring and damper numbers per corner
    labels = [("m3", "z5", 2, 6), ("m4", "z6", 3, 7), ("m5", "z7", 4, 8), ("m6", "z8", 5, 9)]
    body = [_project(x, y, body_h) for x, y in (corners[0], corners[1], corners[2], corners[3])]
    order = [1, 0, 3, 2]  # draw the far (left) side first
    for i in order:
        x, y = corners[i]
        px, _ = _project(x, y, 0.0)
        _, base = _project(x, y, ground)
        _, wheel_bottom = _project(x, y, wheel_h - 0.08)
        _, wheel_top = _project(x, y, wheel_h + 0.08)
        _, body_y = _project(x, y, body_h)
        mass, dof, ks, kt = labels[i]
        ax.plot([px - 0.18, px + 0.18], [base, base], color="0.4", lw=2)
        ax.annotate(
            "",
            xy=(px + 0.24, base + 0.12),
            xytext=(px + 0.24, base - 0.02),
            arrowprops=dict(arrowstyle="->", color="tab:brown"),
        )
        road = ["z_d", "z_dc", "z_dct", "z_dt"][i]
        ax.text(
            px + 0.27, base + 0.02, f"${road[0]}_{{{road[2:]}}}$", fontsize=8, color="tab:brown"
        )
        _link(ax, px, base, wheel_bottom, f"$k_{kt}$", f"$c_{kt}$")
        ax.add_patch(
            Rectangle(
                (px - 0.12, wheel_bottom),
                0.24,
                wheel_top - wheel_bottom,
                facecolor="0.75",
                edgecolor="0.2",
                zorder=3,
            )
        )
        ax.text(
            px,
            0.5 * (wheel_bottom + wheel_top),
            f"${mass[0]}_{mass[1]}$",
            ha="center",
            va="center",
            fontsize=8,
            zorder=4,
        )
        ax.text(
            px - 0.3,
            0.5 * (wheel_bottom + wheel_top),
            f"${dof[0]}_{dof[1]}$",
            fontsize=8,
            color="tab:blue",
            ha="right",
            va="center",
        )
        _link(ax, px, wheel_top, body_y, f"$k_{ks}$", f"$c_{ks}$")
    ax.add_patch(
        Polygon(body, closed=True, facecolor=(0.55, 0.7, 0.9, 0.6), edgecolor="0.2", zorder=2)
    )
    cx, cy = _project(0.0, 0.0, body_h)
    ax.plot(cx, cy, "o", color="k", ms=4, zorder=5)
    ax.text(cx + 0.05, cy - 0.1, "$m_2$, $z_2$\n$I_p$: $z_3$, $I_r$: $z_4$", fontsize=8, zorder=5)
    sx, sy = _project(params.seat_x, params.seat_y, body_h)
    seat_top = sy + 0.55
    _link(ax, sx, sy, seat_top - 0.1, "$k_1$", "$c_1$")
    ax.add_patch(
        Rectangle(
            (sx - 0.14, seat_top - 0.1),
            0.28,
            0.16,
            facecolor="tab:orange",
            edgecolor="0.2",
            zorder=3,
        )
    )
    ax.text(sx, seat_top - 0.02, "$m_1$", ha="center", va="center", fontsize=8, zorder=4)
    ax.text(sx + 0.2, seat_top, "$z_1$ (seat at $l_s$, $b_s$)", fontsize=8, color="tab:blue")
    fx, fy = _project(params.front_axle_distance, -params.right_half_track, body_h)
    ax.annotate(
        "front",
        xy=(fx + 0.35, fy),
        xytext=(fx + 0.05, fy),
        arrowprops=dict(arrowstyle="->"),
        fontsize=8,
        va="center",
    )
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title("8-DoF full-car model (paper's Fig. 1); x forward, y left into the page")
    return ax


def plot_mode_shapes(frequencies, shapes, axes=None):
    """Bar chart of each mode shape over the 8 DoF (Table 5), one panel per mode.

    Parameters
    ----------
    frequencies : ndarray, shape (8,)
        Hz.
    shapes : ndarray, shape (8, 8)
        Unit-norm columns.

    Returns
    -------
    ndarray of matplotlib Axes, shape (2, 4)
    """
    import matplotlib.pyplot as plt

    if axes is None:
        _, axes = plt.subplots(2, 4, figsize=(12, 5), sharey=True)
    short = ["seat", "body", "pitch", "roll", "FR", "FL", "RL", "RR"]
    colors = ["tab:orange", "tab:blue", "tab:green", "tab:purple"] + ["0.5"] * 4
    for j, ax in enumerate(np.ravel(axes)):
        ax.bar(range(len(DOF_NAMES)), shapes[:, j], color=colors)
        ax.axhline(0, color="k", lw=0.6)
        ax.set_xticks(range(len(DOF_NAMES)), short, rotation=90, fontsize=8)
        ax.set_title(f"mode {j + 1}: {frequencies[j]:.4f} Hz", fontsize=9)
    return axes
