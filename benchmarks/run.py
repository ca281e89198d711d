"""bajanb benchmarks: speed ratios measured in one run on one machine.

    python benchmarks/run.py            # full run, writes benchmarks/RESULTS.md
    python benchmarks/run.py --quick    # small sizes, checks the benchmarks still work (CI)

Each figure is the median of several repeats; ratios compare medians from the same run.
These are not tests: nothing here fails on a slow machine.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import scipy.signal

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import bajanb  # noqa: E402
from bajanb.road import road_profile, road_profile_sum_of_cosines  # noqa: E402


def median_time(function, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def baja_forces(steps, dt=1e-3):
    profile = road_profile("H", 10.0, steps * dt, dt, seed=0)
    z, z_rate = bajanb.wheel_inputs(profile, bajanb.BAJA.wheelbase)
    M, C, K = bajanb.matrices()
    return M, C, K, bajanb.road_forces(bajanb.BAJA, z, z_rate)


def straightforward_newmark(M, C, K, F, dt, beta=0.25, gamma=0.5):
    """The plain per-step numpy loop a student would write (precomputed inverse of K_eff)."""
    n = M.shape[0]
    u, v, a = np.zeros((len(F), n)), np.zeros((len(F), n)), np.zeros((len(F), n))
    a[0] = np.linalg.solve(M, F[0])
    k_eff_inv = np.linalg.inv(K + M / (beta * dt**2) + gamma * C / (beta * dt))
    for j in range(len(F) - 1):
        rhs = (
            F[j + 1]
            + M @ (u[j] / (beta * dt**2) + v[j] / (beta * dt) + (0.5 / beta - 1) * a[j])
            + C
            @ (
                gamma / (beta * dt) * u[j]
                + (gamma / beta - 1) * v[j]
                + dt / 2 * (gamma / beta - 2) * a[j]
            )
        )
        u[j + 1] = k_eff_inv @ rhs
        a[j + 1] = (u[j + 1] - u[j]) / (beta * dt**2) - v[j] / (beta * dt) - (0.5 / beta - 1) * a[j]
        v[j + 1] = v[j] + dt * ((1 - gamma) * a[j] + gamma * a[j + 1])
    return u, v, a


def bench_newmark(quick):
    steps = 20_000 if quick else 300_000
    M, C, K, F = baja_forces(steps)
    repeats = 1 if quick else 3
    plain = median_time(lambda: straightforward_newmark(M, C, K, F, 1e-3), repeats)
    textbook = median_time(lambda: bajanb.newmark_textbook(M, C, K, F, 1e-3), repeats)
    fast = median_time(lambda: bajanb.newmark(M, C, K, F, 1e-3), repeats * 2 + 1)
    u_fast = bajanb.newmark(M, C, K, F, 1e-3)[0]
    u_plain = straightforward_newmark(M, C, K, F, 1e-3)[0]
    diff = np.abs(u_fast - u_plain).max() / np.abs(u_plain).max()
    t = np.arange(steps) * 1e-3
    n = M.shape[0]
    M_inv = np.linalg.inv(M)
    system = scipy.signal.StateSpace(
        np.block([[np.zeros((n, n)), np.eye(n)], [-M_inv @ K, -M_inv @ C]]),
        np.vstack([np.zeros((n, n)), M_inv]),
        np.hstack([np.eye(n), np.zeros((n, n))]),
        np.zeros((n, n)),
    )
    lsim = median_time(lambda: scipy.signal.lsim(system, F, t), repeats)
    return [
        (f"Newmark, plain per-step numpy loop, 8 DoF, {steps:,} steps", plain, ""),
        ("Newmark, bajanb.newmark_textbook (Rao's loop)", textbook, ""),
        ("Newmark, bajanb.newmark fast path", fast, f"max rel. diff to plain loop {diff:.1e}"),
        ("scipy.signal.lsim, same system and input", lsim, "exact ZOH/FOH, not Newmark"),
        ("ratio plain loop / fast path", plain / fast, "target >= 30"),
        ("ratio textbook loop / fast path", textbook / fast, ""),
        ("ratio lsim / fast path", lsim / fast, ""),
    ]


def bench_slider(quick):
    from bajanb.explorer import seat_response

    seat_response("H", 36.0)  # warm-up
    update = median_time(lambda: seat_response("G", 37.0, 1.1, 0.9), 5 if quick else 21)
    return [("explorer update (20 s at 1 kHz, compute only)", update, "target < 150 ms")]


def bench_explorer_browser(quick):
    """Notebook 07 in JupyterLab and headless Chromium: key press to the new figure painted."""
    import shutil
    import tempfile

    sys.path.insert(0, str(ROOT / "tests" / "browser"))
    try:
        import labdriver
        import playwright  # noqa: F401
    except ImportError as error:
        print(f"explorer browser benchmark skipped: {error}", file=sys.stderr)
        return []
    if not (shutil.which("chromium") or shutil.which("chromium-browser")):
        print("explorer browser benchmark skipped: no chromium on PATH", file=sys.stderr)
        return []
    presses = 3 if quick else 20
    with tempfile.TemporaryDirectory() as folder:
        with labdriver.jupyterlab(folder) as (base, name), labdriver.chromium() as page:
            labdriver.run_notebook(page, base, name)
            handles = page.locator(f"{labdriver.EXPLORER} .noUi-handle")
            labdriver.install_paint_probe(page)
            speed, stiffness = handles.nth(1), handles.nth(2)
            # speed: every press is a new road and a new Table 2 baseline (two simulations);
            # the explorer opens at the notebook's own speed, read from the first new setting
            speed_ms = [labdriver.press_and_time(page, speed, "ArrowRight", ",")]
            setting = page.evaluate(
                "document.querySelector('.bajanb-explorer table.bajanb-readout').dataset.setting"
            )
            start = int(setting.split(",")[1]) - 1  # km/h before the first press
            speed_ms += [
                labdriver.press_and_time(page, speed, "ArrowRight", f",{start + i},")
                for i in range(2, presses + 1)
            ]
            # stiffness: only the car changes (one simulation, the grey background is kept)
            stiffness_ms = [
                labdriver.press_and_time(page, stiffness, "ArrowRight", "") for _ in range(presses)
            ]
            # a drag: five presses as fast as the keyboard sends them; time to the last frame
            settle_ms, frames = [], []
            for burst in range(1 if quick else 3):
                before = labdriver.probe_state(page)
                target = start + presses + 5 * (burst + 1)
                for _ in range(5):
                    speed.press("ArrowRight")
                page.wait_for_function(
                    "(s) => document.querySelector('.bajanb-explorer table.bajanb-readout')"
                    ".dataset.setting.includes(s)",
                    arg=f",{target},",
                    timeout=60_000,
                )
                page.wait_for_timeout(1000)  # any stale frame would arrive now
                state = labdriver.probe_state(page)
                painted = state["paints"][len(before["paints"]) :]
                settle_ms.append(painted[-1]["t"] - state["presses"][len(before["presses"])])
                frames.append(len(painted))
    speed_s, stiffness_s = np.array(speed_ms) / 1e3, np.array(stiffness_ms) / 1e3
    return [
        (
            f"explorer in JupyterLab: key press to figure painted, speed slider, {presses} presses",
            float(np.median(speed_s)),
            "target <= 150 ms",
        ),
        ("p90, speed slider", float(np.percentile(speed_s, 90)), "target <= 250 ms"),
        (
            f"explorer in JupyterLab: the same, stiffness slider (only the car), {presses} presses",
            float(np.median(stiffness_s)),
            "target <= 150 ms",
        ),
        ("p90, stiffness slider", float(np.percentile(stiffness_s, 90)), "target <= 250 ms"),
        (
            "explorer drag: 5 fast presses to the last frame painted",
            float(np.median(settle_ms) / 1e3),
            f"frames painted per drag: {', '.join(map(str, frames))} (5 presses each)",
        ),
    ]


def bench_spectral(quick):
    from bajanb.comfort import rms, weight
    from bajanb.spectral import comfort_map, spectral_response

    duration = 60.0 if quick else 600.0  # 600 s: the time domain lands within ~1 % (test_spectral)

    def time_domain():
        run = bajanb.simulate("H", 10.0, duration, 1e-3, seed=0)
        return rms(weight(run.a[:, 0], 1000.0, "Wk")[run.t > 5])

    def frequency_domain():
        return spectral_response("H", 10.0, curve="Wk").weighted_acceleration_rms[0]

    repeats = 1 if quick else 3
    slow = median_time(time_domain, repeats)
    fast = median_time(frequency_domain, 5)
    diff = abs(frequency_domain() / time_domain() - 1)
    speeds = np.linspace(2.0, 25.0, 12)
    whole_map = median_time(lambda: comfort_map("ABCDEFGH", speeds), 3)
    return [
        (f"seat a_w by simulate + weight, {duration:g} s", slow, ""),
        ("seat a_w by spectral_response", fast, f"differ by {100 * diff:.1f} %"),
        ("ratio time domain / frequency domain", slow / fast, ""),
        ("comfort map, 8 classes x 12 speeds", whole_map, "target well under 1 s"),
    ]


def bench_wheelhop(quick):
    duration = 2.0 if quick else 20.0
    M, C, K, F = baja_forces(round(duration / 1e-3))
    repeats = 1 if quick else 3

    def unilateral(method):
        return bajanb.simulate("H", 10.0, duration, 1e-3, tire_contact="unilateral", method=method)

    linear_solver = median_time(lambda: bajanb.newmark(M, C, K, F, 1e-3), 5)
    linear = median_time(lambda: bajanb.simulate("H", 10.0, duration, 1e-3), 5)
    fast = median_time(lambda: unilateral("fast"), 5)
    textbook = median_time(lambda: unilateral("textbook"), repeats)
    return [
        (f"linear Newmark fast path alone, class H, {duration:g} s", linear_solver, ""),
        ("simulate, linear tires (road + fast path + tire forces)", linear, ""),
        ("simulate, unilateral tires, event-driven fast path", fast, ""),
        ("simulate, unilateral tires, textbook Newton loop", textbook, ""),
        (
            "ratio unilateral simulate (fast) / linear fast path alone",
            fast / linear_solver,
            "target <= 20",
        ),
        ("ratio unilateral simulate (fast) / linear simulate", fast / linear, ""),
        ("ratio textbook Newton loop / event-driven fast path", textbook / fast, ""),
        *bench_knee_dampers(quick),
    ]


def bench_knee_dampers(quick):
    """Notebook 13's run with asymmetric knee dampers: a set change every few steps.

    The dampers' bump/rebound point and knees are crossed about 160 times a second, so
    the fast path's blocks are a few steps long: what it costs per block shows here.
    """
    from bajanb.shocks import Damper

    duration = 5.0 if quick else 25.0
    c2 = bajanb.BAJA.front_suspension_damping
    knee = Damper.asymmetric(
        2 * c2 / 3, 4 * c2 / 3, knee=0.1, high_speed_bump=c2 / 3, high_speed_rebound=2 * c2 / 3
    )

    def run(method):
        return bajanb.simulate(
            "D", 10.0, duration, 2e-3, seed=13, start="equilibrium",
            tire_contact="unilateral", dampers=(knee, knee), method=method,
        )  # fmt: skip

    fast = median_time(lambda: run("fast"), 5)
    textbook = median_time(lambda: run("textbook"), 1 if quick else 3)
    label = f"unilateral tires and knee dampers, class D at 10 m/s, {duration:g} s at 2 ms"
    return [
        (f"simulate, {label}, event-driven fast path", fast, "notebook 13's run"),
        (f"simulate, {label}, textbook Newton loop", textbook, ""),
        ("ratio textbook Newton loop / fast path, knee dampers", textbook / fast, ""),
    ]


ENDURANCE_CHILD = """
import resource, time
from bajanb.course import BAJA_ENDURANCE_LAP
from bajanb.endurance import ride_statistics
start, cpu = time.perf_counter(), time.process_time()
stats = ride_statistics(BAJA_ENDURANCE_LAP, duration={duration}, dt=1e-3, chunk=60.0,
                        tire_contact={tire_contact!r})
wall, cpu = time.perf_counter() - start, time.process_time() - cpu
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
# ru_maxrss survives fork + exec (it would report this parent's peak); VmHWM is
# the high-water mark of the child's own address space
for line in open('/proc/self/status'):
    if line.startswith('VmHWM:'):
        peak = int(line.split()[1])
air = stats.airborne_fraction
print(wall, cpu, peak, stats.seat_weighted_rms, stats.seat_vdv, -1.0 if air is None else air.max())
"""


def bench_endurance(quick):
    """The 4-hour race on the example lap, glued and hopping tires, each in a fresh child.

    The child runs with one BLAS thread: the solvers multiply 8x8 to 24x24 matrices,
    where a second thread only spins (on a shared 2-core machine it doubles the CPU
    time of the unilateral run). Wall and CPU time are both reported: on a loaded
    machine the wall time measures the neighbours too.
    """
    duration = 600.0 if quick else 4 * 3600.0
    environment = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    rows, wall, cpu_time = [], {}, {}
    for tire_contact in ("linear", "unilateral"):
        code = ENDURANCE_CHILD.format(duration=duration, tire_contact=tire_contact)
        out = subprocess.run(
            [sys.executable, "-c", code],
            cwd=ROOT,
            env=environment,
            check=True,
            capture_output=True,
            text=True,
        ).stdout.split()
        seconds, cpu, peak_kib, a_w, vdv, airborne = map(float, out)
        wall[tire_contact], cpu_time[tire_contact] = seconds, cpu
        result = f"a_w {a_w:.3f} m/s^2, VDV {vdv:.2f} m/s^1.75"
        if airborne >= 0:
            result += f", most airborne wheel {100 * airborne:.1f} % of the time"
        rows += [
            (
                f"ride_statistics, example lap, {duration / 60:g} min at 1 kHz, "
                f"{tire_contact} tires (1 BLAS thread)",
                seconds,
                f"target < 60 s (240 min); {result}",
            ),
            ("  CPU time of that run", cpu, ""),
            ("peak resident memory of that run (MiB)", peak_kib / 1024, "target < 1536 MiB"),
        ]
    ratio = wall["unilateral"] / wall["linear"]
    rows += [
        ("ratio hopping / glued race, wall time", ratio, "target <= 2 (issue 24)"),
        ("ratio hopping / glued race, CPU time", cpu_time["unilateral"] / cpu_time["linear"], ""),
    ]
    return rows


COMPARE_CHILD = """
import os, resource, time
import numpy as np
from bajanb.course import BAJA_ENDURANCE_LAP
from bajanb.design import scale_suspension
from bajanb.endurance import compare_setups
from bajanb.fullcar import BAJA
soft = scale_suspension(BAJA, front_damping=0.7, rear_damping=0.7)
setups = {{"table 2": {{}}, "soft dampers": {{"params": soft}}}}
kwargs = dict(seeds=range({seeds}), duration={duration}, tire_contact="unilateral")
load = os.getloadavg()[0]
times, results, cores = {{}}, {{}}, {{}}


def cpu():  # this process and its finished children (the pool's workers, once shut down)
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(
        resource.RUSAGE_CHILDREN
    )
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


for workers in (1, 2, 1, 2):  # interleaved: a neighbour's burst falls on both
    start, used = time.perf_counter(), cpu()
    results[workers] = compare_setups(BAJA_ENDURANCE_LAP, setups, workers=workers, **kwargs)
    times.setdefault(workers, []).append(time.perf_counter() - start)
    cores.setdefault(workers, []).append((cpu() - used) / times[workers][-1])
same = all(
    np.array_equal(getattr(results[1], name), getattr(results[2], name))
    for name in ("seat_weighted_rms", "vdv", "airborne_fraction")
)
best = {{w: int(np.argmin(times[w])) for w in times}}
print(min(times[1]), min(times[2]), int(same), load, os.getloadavg()[0],
      cores[1][best[1]], cores[2][best[2]])
"""


def bench_compare_setups(quick):
    """compare_setups with workers=2 against workers=1, on the same study in one child.

    2 setups x 4 seeds of the example lap with hopping tires, each race compare_setups's
    default 600 s; each study run twice, interleaved, best of two. One BLAS thread per
    process (the workers inherit it), as in :func:`bench_endurance`. The load average (1
    min) before and after is reported: on a machine shared with other jobs, two processes
    cannot get two whole cores.
    """
    seeds, duration = (2, 10.0) if quick else (4, 600.0)  # 600 s: the default duration
    environment = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    code = COMPARE_CHILD.format(seeds=seeds, duration=duration)
    out = subprocess.run(
        [sys.executable, "-c", code],
        cwd=ROOT,
        env=environment,
        check=True,
        capture_output=True,
        text=True,
    ).stdout.split()
    serial, parallel, same, load_before, load_after, serial_cores, parallel_cores = map(float, out)
    races = f"{2 * seeds} races of {duration:g} s"
    return [
        (
            f"compare_setups, example lap, hopping tires, {races}, workers=1",
            serial,
            f"CPU time / wall time {serial_cores:.2f} (cores it got)",
        ),
        (
            "the same study, workers=2",
            parallel,
            ("bit for bit equal" if same else "DIFFERENT")
            + f"; CPU time / wall time {parallel_cores:.2f}",
        ),
        (
            "ratio compare_setups workers=1 / workers=2",
            serial / parallel,
            f"target >= 1.6; {os.cpu_count()} cores, load average {load_before:.1f} before, "
            f"{load_after:.1f} after",
        ),
    ]


def bench_notebooks(quick):
    """The notebook suite under nbval, in one pytest run; each notebook's time from its cells.

    A notebook's time is the sum of its cells' test times in pytest's JUnit XML (setup,
    call and teardown, so the kernel's start counts), without pytest's own start-up.
    """
    if quick:
        return []
    import tempfile
    import xml.etree.ElementTree as ElementTree

    with tempfile.TemporaryDirectory() as folder:
        report = Path(folder) / "notebooks.xml"
        start = time.perf_counter()
        subprocess.run(
            [
                sys.executable,
                "-m",
                "pytest",
                "-q",
                "-p",
                "no:cacheprovider",
                "notebooks",
                f"--junitxml={report}",
            ],
            cwd=ROOT,
            check=True,
            capture_output=True,
        )
        total = time.perf_counter() - start
        per_notebook = {}
        for case in ElementTree.parse(report).iter("testcase"):
            name = case.get("classname", "").removeprefix("notebooks.")  # "00-....ipynb"
            per_notebook[name] = per_notebook.get(name, 0.0) + float(case.get("time", 0.0))
    slowest = sorted(per_notebook.items(), key=lambda item: -item[1])
    listing = ", ".join(f"{name[:2]} {seconds:.1f} s" for name, seconds in slowest)
    return [
        ("notebook suite under nbval (all notebooks)", total, "target < 120 s"),
        (
            f"slowest notebook ({slowest[0][0]})",
            slowest[0][1],
            f"target < 15 s each; {listing}",
        ),
    ]


def bench_road(quick):
    duration = 60.0 if quick else 3600.0
    dt = 1e-3
    steps = round(duration / dt)
    repeats = 3 if quick else 5
    profile = median_time(lambda: road_profile("H", 10.0, duration, dt, seed=0), repeats)
    spectrum = np.random.default_rng(0).standard_normal(steps // 2 + 1) * (1 + 1j)
    irfft = median_time(lambda: np.fft.irfft(spectrum, n=steps), repeats)
    return [
        (f"road_profile, {duration:g} s at 1 kHz", profile, ""),
        ("one numpy.fft.irfft of the same length", irfft, ""),
        ("ratio road_profile / irfft", profile / irfft, "target <= about 8"),
    ]


def bench_opencrg(quick):
    path = ROOT / "notebooks" / "data" / "belgian_block.crg"
    road = bajanb.read_crg(path)
    elapsed = median_time(lambda: bajanb.read_crg(path), 3 if quick else 7)
    rows, columns = road.z.shape
    return [
        (
            f"read_crg, the Belgian block (KRBI, {rows} x {columns} grid, "
            f"{path.stat().st_size / 2**20:.1f} MiB)",
            elapsed,
            "target < 0.5 s",
        )
    ]


def bench_sum_of_cosines(quick):
    # T samples by K lines: 120,000 x ~17,000 in full mode
    speed, dt = 10.0, 1e-3
    duration = 2.0 if quick else 600.0
    if not quick:
        # 120,000 samples: dt = 5 ms over 600 s; lines 0.011..2.83 cycles/m x 10 m/s x 600 s
        dt = 5e-3
    kwargs = dict(road_class="H", speed=speed, duration=duration, dt=dt, seed=0)
    lines = bajanb.road.road_lines(**kwargs).f.size
    steps = round(duration / dt)
    fast = median_time(lambda: road_profile(**kwargs), 5)
    slow = median_time(lambda: road_profile_sum_of_cosines(**kwargs), 1)
    a, b = road_profile(**kwargs), road_profile_sum_of_cosines(**kwargs)
    diff = np.abs(a.left - b.left).max() / np.abs(b.left).max()
    return [
        (f"literal sum of cosines, {steps:,} samples x {lines:,} lines", slow, ""),
        ("FFT synthesis, same case", fast, f"max rel. diff {diff:.1e}"),
        ("ratio sum of cosines / FFT", slow / fast, ""),
    ]


def bench_optimise_setup(quick):
    from bajanb.measured import optimise_setup

    speeds = [10.0] if quick else [5.0, 10.0, 15.0]
    repeats = 1 if quick else 3
    result = optimise_setup(bajanb.BAJA, "C", speeds)
    elapsed = median_time(lambda: optimise_setup(bajanb.BAJA, "C", speeds), repeats)
    return [
        (
            f"optimise_setup, class C, {len(speeds)} speed(s), Pareto front and time-domain check",
            elapsed,
            f"target <= 10 s; time domain within {100 * result.time_domain_difference:.1f} %",
        )
    ]


def sayers_loop(elevation, dx):
    """Sayers' program as written: one sample at a time (the reference of bench_iri)."""
    import scipy.linalg

    car = bajanb.GOLDEN_CAR
    A, B = car.state_space()
    st = scipy.linalg.expm(A * dx / car.speed)
    pr = np.linalg.solve(A, (st - np.eye(4)) @ B)
    k = max(1, int(0.25 / dx + 0.5 + 1e-9))
    first = min(int(11.0 / dx + 0.5), len(elevation) - 1)
    z = np.zeros(4)
    z[0] = z[2] = (elevation[first] - elevation[0]) / (first * dx)
    total = 0.0
    for i in range(len(elevation) - k):
        z = st @ z + pr * ((elevation[i + k] - elevation[i]) / (k * dx))
        total += abs(z[0] - z[2])
    return 1e3 * total / (len(elevation) - k)


def bench_iri(quick):
    from bajanb.roughness import synthetic_profile

    length, dx = (1000.0 if quick else 10_000.0), 0.25
    h = synthetic_profile("C", length, dx, seed=0, band=(0.011, 1.9))
    h = np.r_[h, h[0]]
    x = np.arange(h.size) * dx
    repeats = 5 if quick else 21
    fast = median_time(lambda: bajanb.iri(x, h, 100.0), repeats)
    loop = median_time(lambda: sayers_loop(h, dx), 1 if quick else 3)
    diff = abs(bajanb.iri(x, h)[0] / sayers_loop(h, dx) - 1)
    return [
        (
            f"iri, {length / 1e3:g} km at 0.25 m ({h.size:,} samples), 100 m segments",
            fast,
            "target < 200 ms",
        ),
        ("Sayers' per-sample loop, same profile", loop, f"rel. diff to iri {diff:.1e}"),
        ("ratio loop / iri", loop / fast, ""),
    ]


def bench_optimise_setup_class_e(quick):
    from bajanb.measured import optimise_setup

    speeds = [30 / 3.6]
    result = optimise_setup(bajanb.BAJA, "E", speeds, confirm=False)
    elapsed = median_time(lambda: optimise_setup(bajanb.BAJA, "E", speeds, confirm=False), 1)
    return [
        (
            "optimise_setup, class E at 30 km/h, coil-over limits and landing, no time domain",
            elapsed,
            f"target <= 10 s; bottom-out height {result.bottom_out_height:.2f} m (>= 0.6 m)",
        )
    ]


def bench_identification(quick):
    from bajanb.identification import identify_suspension
    from bajanb.logs import Log
    from bajanb.roughness import synthetic_log

    duration = 300.0 if quick else 400.0  # per speed: 20 min at 8, 10 and 12 m/s
    car = bajanb.design.scale_suspension(bajanb.BAJA, 1.3, 0.8, 0.7, 1.2)
    logs = [
        synthetic_log(car, speed=v, duration=duration, seed=k) for k, v in enumerate((8, 10, 12))
    ]
    channels = {n: np.concatenate([g.channels[n] for g in logs]) for n in logs[0].channels}
    size = channels["speed"].size
    log = Log(np.arange(size) / 100.0, 100.0, channels, "8, 10 and 12 m/s")
    fit = identify_suspension(log, "speed", "D")
    elapsed = median_time(lambda: identify_suspension(log, "speed", "D"), 1 if quick else 3)
    truth = zip(fit.scales, (1.3, 0.8, 0.7, 1.2), strict=True)
    worst = max(abs(fit.scales[n] / t - 1) for n, t in truth)
    return [
        (
            f"identify_suspension, {size / 6000:.0f} min log with a speed channel (8/10/12 m/s)",
            elapsed,
            f"target <= 10 s; largest scale error {100 * worst:.1f} %, "
            f"lack_of_fit {fit.lack_of_fit:.2f}",
        )
    ]


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (
        f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, numpy {np.__version__}"
    )


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes, for CI")
    parser.add_argument("--output", type=Path, default=None, help="markdown file to write")
    parser.add_argument(
        "--only",
        default=None,
        help="run one benchmark, e.g. --only endurance (prints, writes only with --output)",
    )
    args = parser.parse_args(argv)
    rows = []
    benches = (
        bench_newmark,
        bench_road,
        bench_opencrg,
        bench_sum_of_cosines,
        bench_slider,
        bench_explorer_browser,
        bench_spectral,
        bench_wheelhop,
        bench_endurance,
        bench_compare_setups,
        bench_notebooks,
        bench_optimise_setup,
        bench_iri,
        bench_optimise_setup_class_e,
        bench_identification,
    )
    if args.only is not None:
        benches = [bench for bench in benches if bench.__name__ == f"bench_{args.only}"]
        if not benches:
            parser.error(f"--only: no benchmark named {args.only!r}")
    for bench in benches:
        rows += bench(args.quick)
    lines = [
        f"Measured {time.strftime('%Y-%m-%d')} on {machine()}"
        + (" (quick mode: small sizes, not for quoting)" if args.quick else ""),
        "",
        "| benchmark | median | note |",
        "| --- | ---: | --- |",
    ]
    for name, value, note in rows:
        if name.startswith("ratio"):
            shown = f"{value:.1f}x"
        elif name.startswith("peak"):
            shown = f"{value:.0f} MiB"
        elif value >= 10:
            shown = f"{value:.1f} s"
        else:
            shown = f"{value * 1e3:.1f} ms"
        lines.append(f"| {name} | {shown} | {note} |")
    text = "\n".join(lines) + "\n"
    print(text)
    default = None if args.quick or args.only else ROOT / "benchmarks" / "RESULTS.md"
    output = args.output or default
    if output is not None:
        output.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
