"""A progress bar for long runs: an ipywidgets bar in a notebook, a text line on a terminal."""

from __future__ import annotations

import sys
import time


class ProgressBar:
    """Shows how much of a long run is done, and about how long the rest will take.

    In a Jupyter kernel with ipywidgets it draws a ``FloatProgress`` bar with a label;
    elsewhere it rewrites one text line on standard error.

    Parameters
    ----------
    total : float
        The amount of work at the end (for a simulation: the simulated time, s).
    enabled : bool, optional
        False makes every call do nothing.
    description : str, optional
        The widget's label.
    unit : str, optional
        Printed after the amounts, e.g. ``"20 / 60 s simulated"``.

    Examples
    --------
    >>> bar = ProgressBar(60.0, enabled=False)
    >>> bar.update(30.0)  # disabled: prints nothing
    """

    def __init__(self, total, enabled=True, description="ride", unit="s simulated"):
        if not (isinstance(total, (int, float)) and total > 0):
            raise ValueError(f"total must be a number > 0, got {total!r}")
        self.total, self.enabled, self.unit = float(total), bool(enabled), unit
        self.start = time.perf_counter()
        self.widget = None
        if not self.enabled:
            return
        try:
            from IPython import get_ipython

            if get_ipython() is not None and "IPKernelApp" in get_ipython().config:
                import ipywidgets
                from IPython.display import display

                self.widget = ipywidgets.FloatProgress(min=0, max=total, description=description)
                self.label = ipywidgets.Label()
                display(ipywidgets.HBox([self.widget, self.label]))
        except ImportError:
            self.widget = None

    def update(self, done):
        """Show that `done` (in the unit of `total`) of the work is finished."""
        if not self.enabled:
            return
        elapsed = time.perf_counter() - self.start
        remaining = elapsed * (self.total - done) / max(done, 1e-12)
        text = (
            f"{done:,.0f} / {self.total:,.0f} {self.unit}, elapsed {elapsed:.1f} s, "
            f"about {remaining:.1f} s left"
        )
        if self.widget is not None:
            self.widget.value = done
            self.label.value = text
        else:
            bar = "#" * int(30 * done / self.total)
            sys.stderr.write(f"\r[{bar:<30}] {text}")
            if done >= self.total:
                sys.stderr.write("\n")
            sys.stderr.flush()
