"""What the bajanb site adds to Sphinx, myst-nb and autosummary.

At ``config-inited`` (before Sphinx looks for source files and autosummary writes its stub
pages):

* the notebooks ``notebooks/*.ipynb`` are copied into ``docs/course/`` (a build folder, so a
  new notebook is on the site at the next build: the course toctree is a glob);
* one page per module of the package is written into ``docs/api/``, with an autosummary table
  (and so a page) for every public name the module defines: a function, class or constant
  whose name does not start with ``_`` and which the module's own source defines (read from
  its syntax tree, so that re-exported names are documented once, in their home module);
* MathJax 2.7 (the ``jupyter-server-mathjax`` package) is copied into ``docs/_mathjax/``, which
  ``conf.py`` lists in ``html_static_path``: the site never loads anything from a CDN.

At ``source-read``, for a course page (the notebook text as read, never the file):

* a code cell tagged ``solution`` also gets myst-nb's ``hide-cell`` tag: collapsed, source and
  output, as JupyterLab shows it (the notebooks store ``source_hidden`` / ``outputs_hidden``);
  a markdown cell tagged ``solution`` (a written answer), which ``hide-cell`` leaves open, is
  wrapped in a closed ``<details class="bajanb-solution">`` instead;
* a box after the title cell links to the notebook file and says how to open it live;
* a live-widget output (``application/vnd.jupyter.widget-view+json``, which needs a kernel)
  is replaced by a note that it runs in JupyterLab; ``text/html`` outputs, such as an
  animation's stored ``to_jshtml()``, are rendered as they are (they play without a kernel),
  less any stylesheet they link from the network (matplotlib's animation links Font Awesome
  4 from a CDN; the theme's own bundled Font Awesome draws its buttons' icons);
* ``# NBVAL_...`` comment lines, if any, are dropped (nbval's markers belong in the cell tags).
"""

from __future__ import annotations

import ast
import importlib
import inspect
import json
import re
import shutil
from pathlib import Path

DOCS = Path(__file__).resolve().parent.parent
ROOT = DOCS.parent
PACKAGE = "bajanb"
COURSE = "course"  # docs/course/: the copied notebooks
API = "api"  # docs/api/: the module pages; api/generated/: one page per name
SOLUTION_TAG = "solution"

LIVE_BOX = """:::{{admonition}} Open this notebook live
:class: tip

This page is the notebook `notebooks/{name}` with the outputs it stored when it was last run:
{{download}}`download {name} <{name}>`. To run it, change its parameters, use its sliders and
do its exercises, open the course in JupyterLab from a copy of the repository:
`pip install -e ".[lab]" && jupyter lab notebooks/`.
:::
"""

# a written answer, collapsed as JupyterLab collapses it; the blank lines let MyST read the
# text between the two raw HTML tags as markdown (its maths included)
SOLUTION_TEXT = """<details class="bajanb-solution"><summary>Show the solution</summary>

{text}

</details>
"""

REMOTE_STYLESHEET = re.compile(r"<link\b[^>]*\bhref=[\"']?(?:https?:)?//[^>]*>\s*", re.I)
WIDGET_NOTE = (
    '<p class="bajanb-live-only">A live widget stands here: it needs a running kernel. '
    "Open the notebook in JupyterLab (<code>jupyter lab notebooks/</code>) to use it.</p>"
)


# -- the course ----------------------------------------------------------------------------------


def copy_notebooks(course: Path) -> list[str]:
    """Copy ``notebooks/*.ipynb`` into `course`, removing copies of notebooks now gone."""
    course.mkdir(exist_ok=True)
    names = sorted(path.name for path in (ROOT / "notebooks").glob("*.ipynb"))
    for stale in course.glob("*.ipynb"):
        if stale.name not in names:
            stale.unlink()
    for name in names:
        source, copy = ROOT / "notebooks" / name, course / name
        if not copy.exists() or copy.read_bytes() != source.read_bytes():
            shutil.copy2(source, copy)
    return names


def render_notebook(text: str, name: str) -> str:
    """The notebook JSON `text` of `name` as the site shows it (see the module docstring)."""
    notebook = json.loads(text)
    notebook.get("metadata", {}).pop("widgets", None)  # widget state: only for live widgets
    for cell in notebook["cells"]:
        tags = cell.setdefault("metadata", {}).setdefault("tags", [])
        if SOLUTION_TAG in tags and cell["cell_type"] == "markdown":
            cell["source"] = SOLUTION_TEXT.format(text="".join(cell["source"]))
        elif SOLUTION_TAG in tags and "hide-cell" not in tags:
            tags.append("hide-cell")
        if cell["cell_type"] != "code":
            continue
        source = "".join(cell["source"]).splitlines()
        cell["source"] = "\n".join(line for line in source if not line.startswith("# NBVAL_"))
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            if "application/vnd.jupyter.widget-view+json" in data:
                output["data"] = {"text/html": WIDGET_NOTE}
            elif "text/html" in data:
                html = "".join(data["text/html"])
                data["text/html"] = REMOTE_STYLESHEET.sub("", html)
    box = {"cell_type": "markdown", "id": "bajanb-live-box", "metadata": {}}
    box["source"] = LIVE_BOX.format(name=name)
    notebook["cells"].insert(1, box)
    return json.dumps(notebook)


def on_source_read(app, docname: str, source: list[str]) -> None:
    """Render a course page's notebook (`source` holds the file's text)."""
    if docname.startswith(COURSE + "/") and app.env.doc2path(docname).suffix == ".ipynb":
        source[0] = render_notebook(source[0], Path(docname).name + ".ipynb")


# -- the API -------------------------------------------------------------------------------------


def module_names() -> list[str]:
    """Every module of the package, from its files (the package itself first)."""
    files = sorted((ROOT / PACKAGE).glob("*.py"))
    return [PACKAGE] + [f"{PACKAGE}.{f.stem}" for f in files if f.stem != "__init__"]


def defined_names(module) -> list[str]:
    """Public top-level names that `module`'s own source defines, in source order."""
    tree = ast.parse(inspect.getsource(module))
    names = []
    for node in tree.body:
        if isinstance(node, ast.FunctionDef | ast.ClassDef):
            names.append(node.name)
        elif isinstance(node, ast.Assign):
            names += [target.id for target in node.targets if isinstance(target, ast.Name)]
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.append(node.target.id)
    public = [name for name in dict.fromkeys(names) if not name.startswith("_")]
    return [name for name in public if not inspect.ismodule(getattr(module, name))]


def kind(value) -> str:
    """The section a public name is listed under on its module's page."""
    if inspect.isclass(value):
        return "Exceptions" if issubclass(value, BaseException) else "Classes"
    return "Functions" if callable(value) and inspect.isroutine(value) else "Constants"


SECTIONS = ("Functions", "Classes", "Exceptions", "Constants")


def home_of(value, name: str, modules: dict) -> str | None:
    """The module that defines the re-exported `name` (its page documents it)."""
    where = getattr(value, "__module__", None)
    if inspect.isclass(value) or inspect.isroutine(value):
        return where if where in modules and name in modules[where] else None
    homes = [module for module, names in modules.items() if name in names]
    return homes[0] if homes else None


def table(names: list[str], toctree: bool) -> list[str]:
    """An autosummary table of `names` (with one generated page each when `toctree`)."""
    lines = [".. autosummary::"]
    lines += ["   :toctree: generated/", "   :nosignatures:"] if toctree else ["   :nosignatures:"]
    return lines + [""] + [f"   {name}" for name in names] + [""]


def module_page(name: str, modules: dict) -> str:
    """The reST page of module `name`: its docstring, then its public names by kind."""
    module = importlib.import_module(name)
    lines = [name, "=" * len(name), "", f".. automodule:: {name}", "", f".. currentmodule:: {name}"]
    lines.append("")
    groups = {section: [] for section in SECTIONS}
    for member in modules[name]:
        groups[kind(getattr(module, member))].append(member)
    for section in SECTIONS:
        if groups[section]:
            lines += [section, "-" * len(section), ""] + table(groups[section], toctree=True)
    exported = [n for n in getattr(module, "__all__", []) if n not in modules[name]]
    homes = [(n, home_of(getattr(module, n), n, modules)) for n in exported]
    # autosummary names items relative to the current module (bajanb.road.X is road.X here)
    relative = [(n, home.removeprefix(name + ".")) for n, home in homes if home]
    linked = [f"~{home}.{n}" for n, home in relative]
    if linked:
        title = "Names re-exported here (documented in their own module)"
        lines += [title, "-" * len(title), ""] + table(linked, toctree=False)
    return "\n".join(lines)


def write_if_changed(path: Path, text: str) -> None:
    """Write `text` to `path` unless it holds it already (keeps incremental builds cheap)."""
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def write_api_pages(api: Path) -> list[str]:
    """One page per module into `api` (stale pages and name pages removed); returns the modules."""
    api.mkdir(exist_ok=True)
    names = module_names()
    modules = {name: defined_names(importlib.import_module(name)) for name in names}
    modules[PACKAGE] = []  # the package defines nothing of its own: it re-exports
    for stale in api.glob("*.rst"):
        if stale.stem not in names:
            stale.unlink()
    documented = {f"{module}.{name}" for module, defined in modules.items() for name in defined}
    for stale in (api / "generated").glob("*.rst"):  # a name renamed or made private
        if stale.stem not in documented:
            stale.unlink()
    for name in names:
        write_if_changed(api / f"{name}.rst", module_page(name, modules) + "\n")
    return names


# -- MathJax -------------------------------------------------------------------------------------


def copy_mathjax(static: Path) -> None:
    """Copy MathJax (from the jupyter-server-mathjax package) to `static`/mathjax."""
    import jupyter_server_mathjax

    source = Path(jupyter_server_mathjax.__file__).parent / "static"
    target = static / "mathjax"
    if not (target / "MathJax.js").exists():
        shutil.copytree(source, target, dirs_exist_ok=True)


def on_config_inited(app, config) -> None:
    """Copy the notebooks and MathJax, write the module pages (before the sources are found)."""
    srcdir = Path(app.srcdir)
    copy_notebooks(srcdir / COURSE)
    write_api_pages(srcdir / API)
    copy_mathjax(srcdir / "_mathjax")


def setup(app):
    """Register the two hooks (``priority=100``: before the HTML builder checks its paths)."""
    app.connect("config-inited", on_config_inited, priority=100)
    app.connect("source-read", on_source_read)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
