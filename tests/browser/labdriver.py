"""Drive notebook 07 in a real JupyterLab with headless Chromium (browser test and benchmark).

* :func:`jupyterlab` starts ``sys.executable -m jupyterlab`` (never ``jupyter lab``, which
  dispatches through PATH to whichever ``jupyter-lab`` comes first) on 127.0.0.1, with a
  fresh settings folder, a copy of the notebook, and a ``python3`` kernelspec written
  into a temporary JUPYTER_DATA_DIR / JUPYTER_PATH whose argv[0] is ``sys.executable``,
  so the kernel runs this interpreter and imports this checkout's ``bajanb``.
* :func:`chromium` launches Debian's ``chromium`` through playwright (its own browser
  download is never used).
* :func:`run_notebook` runs all cells, checks that the kernel is this interpreter, and
  on a failure raises with what the kernel printed (the error outputs on the page).
* :func:`install_paint_probe` and :func:`press_and_time` time a key press to the new
  figure painted on screen (image decoded, then two animation frames).
"""

from __future__ import annotations

import contextlib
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

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOK = ROOT / "notebooks" / "07-interactive-explorer.ipynb"
TOKEN = "bajanb-browser-test"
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
KERNEL_MARK = "bajanb-browser-kernel:"
EXPLORER = ".bajanb-explorer"
ERROR_OUTPUTS = ".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']"


def free_port():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def served_copy(notebook, folder):
    """Copy `notebook` into `folder` with outputs cleared and a first cell that prints
    the kernel's interpreter and where it imports bajanb from."""
    content = json.loads(Path(notebook).read_text())
    for cell in content["cells"]:
        if cell["cell_type"] == "code":
            cell["outputs"], cell["execution_count"] = [], None
    probe = f"import sys, bajanb\nprint({KERNEL_MARK!r}, sys.executable, '|', bajanb.__file__)"
    content["cells"].insert(
        0,
        {"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [],
         "source": probe},
    )  # fmt: skip
    path = Path(folder) / Path(notebook).name
    path.write_text(json.dumps(content))
    return path


def write_settings(settings):
    """Fresh JupyterLab user settings: no news pop-up, every cell rendered (no windowing)."""
    notification = settings / "@jupyterlab" / "apputils-extension"
    notification.mkdir(parents=True)
    (notification / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False})
    )
    notebook_settings = settings / "@jupyterlab" / "notebook-extension"
    notebook_settings.mkdir(parents=True)
    (notebook_settings / "tracker.jupyterlab-settings").write_text(
        json.dumps({"windowingMode": "none"})
    )


def write_kernelspec(data_dir):
    """A ``python3`` kernelspec that runs this interpreter (found before any other)."""
    spec = data_dir / "kernels" / "python3"
    spec.mkdir(parents=True)
    (spec / "kernel.json").write_text(
        json.dumps(
            {
                "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
                "display_name": "Python 3 (ipykernel)",
                "language": "python",
                "metadata": {"debugger": False},
            }
        )
    )
    return spec


@contextlib.contextmanager
def jupyterlab(tmp_path, notebook=NOTEBOOK, timeout=120):
    """A JupyterLab server on a copy of `notebook`; yields (base URL, notebook name)."""
    tmp_path = Path(tmp_path)
    work = tmp_path / "work"
    work.mkdir()
    served = served_copy(notebook, work)  # Lab autosaves: never serve the original
    settings = tmp_path / "settings"
    write_settings(settings)
    data = tmp_path / "data"
    write_kernelspec(data)
    env = dict(
        os.environ,
        JUPYTERLAB_SETTINGS_DIR=str(settings),
        JUPYTERLAB_WORKSPACES_DIR=str(tmp_path / "workspaces"),
        JUPYTER_CONFIG_DIR=str(tmp_path / "config"),
        JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"),
        JUPYTER_DATA_DIR=str(data),
        JUPYTER_PATH=str(data),
        # the kernel imports this checkout's bajanb, whatever is installed
        PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])),
    )
    env.pop("MPLBACKEND", None)  # Agg would silently drop the figures
    port = free_port()
    command = [
        sys.executable,
        "-m",
        "jupyterlab",
        "--no-browser",
        "--allow-root",
        "--ip=127.0.0.1",
        f"--port={port}",
        f"--ServerApp.root_dir={work}",
        f"--IdentityProvider.token={TOKEN}",
        "--ServerApp.disable_check_xsrf=True",
        "--LabApp.news_url=None",
    ]
    log_path = tmp_path / "jupyterlab.log"
    log = open(log_path, "w")  # noqa: SIM115
    server = subprocess.Popen(
        command, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
    )
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + timeout
        while True:
            try:
                urllib.request.urlopen(f"{base}/api/status?token={TOKEN}", timeout=2)
                break
            except OSError:
                if server.poll() is not None or time.monotonic() > deadline:
                    log.flush()
                    raise RuntimeError(
                        f"JupyterLab did not start ({' '.join(command)}):\n" + log_path.read_text()
                    ) from None
                time.sleep(0.5)
        yield base, served.name
    finally:
        os.killpg(server.pid, signal.SIGTERM)
        try:
            server.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
            server.wait()
        log.close()


@contextlib.contextmanager
def chromium(viewport=(1400, 1100)):
    """A playwright page in Debian's headless chromium; yields the page."""
    executable = shutil.which("chromium") or shutil.which("chromium-browser")
    if not executable:
        raise RuntimeError("Debian's chromium must be installed (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=executable, args=CHROMIUM_FLAGS)
        try:
            yield browser.new_page(viewport={"width": viewport[0], "height": viewport[1]})
        finally:
            browser.close()


def kernel_output(page):
    """What the kernel printed as errors: the text of every error/stderr output on the page,
    and any error the explorer's render thread showed in its readout."""
    texts = page.locator(f"{ERROR_OUTPUTS}, .bajanb-error").all_inner_texts()
    return "\n---\n".join(t.strip() for t in texts if t.strip())


def _run_all_cells(page, attempts=5):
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


def _raised(page):
    """True once a cell's error (a traceback) is on the page; warnings on stderr are not."""
    return any(
        "Traceback" in text or "Error:" in text
        for text in page.locator(ERROR_OUTPUTS).all_inner_texts()
    )


def _fail(page, what):
    printed = kernel_output(page)
    raise AssertionError(
        f"{what}\n--- what the kernel printed ---\n{printed or '(no error output on the page)'}"
    )


def run_notebook(page, base, name, timeout=180.0):
    """Open `name`, run all cells, wait until the kernel is idle; return the kernel's
    interpreter (from the first cell) and where it imported bajanb from.

    Raises AssertionError with the kernel's error outputs when a cell raised or the
    explorer never appeared.
    """
    page.goto(f"{base}/lab/tree/{name}?token={TOKEN}")
    page.wait_for_selector(".jp-Notebook", timeout=90_000)
    page.wait_for_selector(".jp-Notebook-ExecutionIndicator[data-status='idle']", timeout=90_000)
    # the kernel must be connected before Run All, or Lab drops the run: retry it
    page.wait_for_function(
        "document.querySelector('#jp-main-statusbar')?.innerText.includes('Idle')",
        timeout=120_000,
    )
    deadline = time.monotonic() + timeout
    for _attempt in range(3):
        _run_all_cells(page)
        started = time.monotonic()
        while time.monotonic() - started < 45 and time.monotonic() < deadline:
            if _raised(page):
                page.wait_for_timeout(500)  # let the traceback finish rendering
                _fail(page, f"a cell of {name} raised")
            if page.locator(f"{EXPLORER} img").count():
                break
            page.wait_for_timeout(250)
        if page.locator(f"{EXPLORER} img").count():
            break
    else:
        _fail(page, f"the explorer of {name} did not appear")
    while time.monotonic() < deadline:
        if _raised(page):
            page.wait_for_timeout(500)
            _fail(page, f"a cell of {name} raised")
        idle = page.locator(".jp-Notebook-ExecutionIndicator[data-status='idle']").count()
        if idle and page.locator(".jp-InputArea-prompt", has_text="[*]").count() == 0:
            break
        page.wait_for_timeout(250)
    else:
        _fail(page, f"{name} did not finish within {timeout} s")
    text = page.locator(".jp-OutputArea-output", has_text=KERNEL_MARK).first.inner_text()
    executable, _, module = text.split(KERNEL_MARK, 1)[1].partition("|")
    return executable.strip(), module.strip()


def readout(page):
    """The explorer's readout: (setting, [baseline values], [current values]) as text."""
    table = page.locator(f"{EXPLORER} table.bajanb-readout")
    return (
        table.get_attribute("data-setting"),
        table.locator("td.baseline").all_inner_texts(),
        table.locator("td.current").all_inner_texts(),
    )


def image_source(page):
    return page.locator(f"{EXPLORER} img").first.get_attribute("src")


PROBE = """
() => {
  const img = document.querySelector('EXPLORER img');
  const probe = {presses: [], paints: []};
  window.__bajanbProbe = probe;
  document.addEventListener('keydown', () => probe.presses.push(performance.now()), true);
  new MutationObserver(() => {
    const src = img.src;
    img.decode().catch(() => null).then(() => requestAnimationFrame(() =>
      requestAnimationFrame(() => probe.paints.push({t: performance.now(), src}))));
  }).observe(img, {attributes: true, attributeFilter: ['src']});
}
""".replace("EXPLORER", EXPLORER)


def install_paint_probe(page):
    """Record every keydown and every paint of a new explorer image (page clock, ms)."""
    page.evaluate(PROBE)


def probe_state(page):
    return page.evaluate("() => window.__bajanbProbe")


WAIT_FOR_FIGURE = """
([presses, paints, setting, previous]) => {
  const probe = window.__bajanbProbe;
  const table = document.querySelector('EXPLORER table.bajanb-readout');
  const img = document.querySelector('EXPLORER img');
  return probe.presses.length > presses && probe.paints.length > paints
    && table && (table.dataset.setting || '').includes(setting)
    && table.dataset.setting !== previous
    && probe.paints[probe.paints.length - 1].src === img.src;
}
""".replace("EXPLORER", EXPLORER)


def press_and_time(page, handle, key, expect_setting, timeout=30.0):
    """Press `key` on a slider `handle`; ms from the keydown to the new figure painted.

    Waits (in the page, so the polling costs the timing nothing) until the readout shows
    a new setting containing `expect_setting` (a substring of its data-setting, "" for
    any) and the image on screen is one painted after the press; both times come from
    the page's clock.
    """
    before = probe_state(page)
    presses, paints = len(before["presses"]), len(before["paints"])
    previous = readout(page)[0]
    handle.press(key)
    try:
        page.wait_for_function(
            WAIT_FOR_FIGURE, arg=[presses, paints, expect_setting, previous], polling=50,
            timeout=timeout * 1e3,
        )  # fmt: skip
    except Exception:
        raise AssertionError(
            f"no new figure within {timeout} s after {key} (readout {readout(page)}, "
            f"expected setting {expect_setting!r})\n{kernel_output(page)}"
        ) from None
    state = probe_state(page)
    return state["paints"][-1]["t"] - state["presses"][presses]
