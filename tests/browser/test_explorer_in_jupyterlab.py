"""Notebook 07 in a real JupyterLab, driven by headless Chromium.

Starts JupyterLab on 127.0.0.1 with fresh settings and a copy of the notebook, runs all
cells, moves the road-class and speed sliders, and checks that the figure and the RMS
readout change. Needs Debian's `chromium` on the PATH and the `playwright` package
(its own browser download is never used). Saves a screenshot in tests/browser/artifacts/.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOK = ROOT / "notebooks" / "07-interactive-explorer.ipynb"
ARTIFACTS = Path(__file__).resolve().parent / "artifacts"
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
TOKEN = "bajanb-browser-test"


def free_port():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@pytest.fixture
def jupyterlab(tmp_path):
    """A JupyterLab server on a copy of notebook 07; yields its base URL, then stops it."""
    work = tmp_path / "work"
    work.mkdir()
    # Lab autosaves: never serve the original. Outputs are cleared, so what the test reads
    # can only come from the live kernel.
    notebook = json.loads(NOTEBOOK.read_text())
    for cell in notebook["cells"]:
        if cell["cell_type"] == "code":
            cell["outputs"], cell["execution_count"] = [], None
    (work / NOTEBOOK.name).write_text(json.dumps(notebook))
    settings = tmp_path / "settings"
    notification = settings / "@jupyterlab" / "apputils-extension"
    notification.mkdir(parents=True)
    (notification / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False})
    )
    # render every cell: with Lab's default windowing, cells scrolled out of view leave the DOM
    notebook_settings = settings / "@jupyterlab" / "notebook-extension"
    notebook_settings.mkdir(parents=True)
    (notebook_settings / "tracker.jupyterlab-settings").write_text(
        json.dumps({"windowingMode": "none"})
    )
    env = dict(
        os.environ,
        JUPYTERLAB_SETTINGS_DIR=str(settings),
        JUPYTERLAB_WORKSPACES_DIR=str(tmp_path / "workspaces"),
        JUPYTER_CONFIG_DIR=str(tmp_path / "config"),
        JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"),
    )
    env.pop("MPLBACKEND", None)  # Agg would silently drop the figures
    port = free_port()
    command = [
        sys.executable,
        "-m",
        "jupyter",
        "lab",
        "--no-browser",
        "--ip=127.0.0.1",
        f"--port={port}",
        f"--ServerApp.root_dir={work}",
        f"--IdentityProvider.token={TOKEN}",
        "--ServerApp.disable_check_xsrf=True",
        "--LabApp.news_url=None",
    ]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        command.append("--allow-root")
    log = open(tmp_path / "jupyterlab.log", "w")  # noqa: SIM115
    server = subprocess.Popen(
        command, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
    )
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 90
        while True:
            try:
                urllib.request.urlopen(f"{base}/api/status?token={TOKEN}", timeout=2)
                break
            except OSError:
                if server.poll() is not None or time.monotonic() > deadline:
                    log.flush()
                    raise RuntimeError(
                        "JupyterLab did not start:\n" + (tmp_path / "jupyterlab.log").read_text()
                    ) from None
                time.sleep(0.5)
        yield base
    finally:
        os.killpg(server.pid, signal.SIGTERM)
        try:
            server.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
            server.wait()
        log.close()


def readout_and_image(page):
    area = page.locator(".widget-interact")
    text = area.inner_text()
    line = next((s for s in text.splitlines() if s.startswith("RMS acceleration")), "")
    image = page.locator(".widget-interact img").first.get_attribute("src")
    return line, image


def wait_for_change(page, before, timeout=60.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        now = readout_and_image(page)
        if now[0] and now[1] and now[0] != before[0] and now[1] != before[1]:
            return now
        page.wait_for_timeout(250)
    raise AssertionError(
        f"the explorer's figure and readout did not both change within {timeout} s "
        f"(readout still {before[0]!r})"
    )


def run_all_cells(page, attempts=5):
    """Run > Run All Cells, retried while Lab is still wiring up its menus."""
    item = page.locator("li[data-command='runmenu:run-all']")
    for _ in range(attempts):
        page.locator(".lm-MenuBar-item", has_text="Run").first.click()
        try:
            item.wait_for(state="visible", timeout=5_000)
        except Exception:  # the menu did not open yet: close whatever opened and retry
            page.keyboard.press("Escape")
            page.wait_for_timeout(1_000)
            continue
        item.click()
        return
    raise AssertionError("could not open JupyterLab's Run menu")


def test_sliders_update_plot_and_readout(jupyterlab):
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    assert chromium, "Debian's chromium must be installed (apt-get install chromium)"
    from playwright.sync_api import sync_playwright

    ARTIFACTS.mkdir(exist_ok=True)
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=chromium, args=CHROMIUM_FLAGS)
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.goto(f"{jupyterlab}/lab/tree/{NOTEBOOK.name}?token={TOKEN}")
            page.wait_for_selector(".jp-Notebook", timeout=90_000)
            page.wait_for_selector(
                ".jp-Notebook-ExecutionIndicator[data-status='idle']", timeout=90_000
            )
            # the kernel must be connected before Run All, or Lab drops the run: retry it
            page.wait_for_function(
                "document.querySelector('#jp-main-statusbar')?.innerText.includes('Idle')",
                timeout=120_000,
            )
            for attempt in range(3):
                run_all_cells(page)
                try:
                    page.wait_for_selector(
                        ".widget-interact .noUi-handle", state="attached", timeout=45_000
                    )
                    break
                except Exception:
                    if attempt == 2:
                        raise
            page.wait_for_selector(
                ".jp-Notebook-ExecutionIndicator[data-status='idle']", timeout=120_000
            )
            page.locator(".widget-interact").first.scroll_into_view_if_needed()
            first = wait_for_change(page, ("", ""))
            assert "seat" in first[0] and first[1].startswith("data:image/png")

            handles = page.locator(".widget-interact .noUi-handle")
            assert handles.count() >= 4, "four sliders: class, speed, stiffness, damping"
            handles.nth(0).focus()  # road class starts at H, the last: step down to G
            page.keyboard.press("ArrowLeft")
            after_class = wait_for_change(page, first)
            seat = [float(s.split("seat ")[1].split(" ")[0]) for s in (first[0], after_class[0])]
            assert seat[1] == pytest.approx(seat[0] / 2, rel=1e-3), "class G: half of H's RMS"

            handles.nth(1).focus()  # speed 36 -> 37 km/h
            page.keyboard.press("ArrowRight")
            after_speed = wait_for_change(page, after_class)
            assert after_speed[0] != after_class[0] and after_speed[1] != after_class[1]
            page.screenshot(path=str(ARTIFACTS / "explorer.png"), full_page=False)
        except Exception:
            page.screenshot(path=str(ARTIFACTS / "failure.png"), full_page=False)
            raise
        finally:
            browser.close()
