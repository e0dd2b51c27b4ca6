"""What Python a program gets: the interpreter, its standard library and an allow-list of libraries.

Generated programs run in a small virtual environment made for them: its interpreter is the base
interpreter of this process (never this project's virtualenv), system site-packages are off, and its
site-packages holds only the distributions in `ALLOWED` and what they require. No `.pth` file and no
path hook of an editable install is ever copied, so the checkout (and `csp`) cannot be imported.
"""

from __future__ import annotations

import atexit
import functools
import importlib.metadata as metadata
import logging
import os
import shutil
import sys
import sysconfig
import tempfile
import threading
from pathlib import Path

from packaging.requirements import Requirement

log = logging.getLogger("csp.sandbox")

# Scientific libraries a planning program may import. numpy/scipy for arrays and optimisation,
# networkx for graph search, shapely for geometry, OR-Tools for CP-SAT/routing/LP; their own
# requirements (pandas, protobuf, absl-py, ...) come along, nothing else does.
ALLOWED = ("numpy", "scipy", "networkx", "shapely", "ortools")

VERSION = f"python{sys.version_info.major}.{sys.version_info.minor}"
INNER_PREFIX = "/opt/python"  # the base interpreter's prefix inside bubblewrap (outside /usr only)
INNER_VENV = "/opt/venv"  # the programs' virtual environment inside bubblewrap
INNER_SITE = f"{INNER_VENV}/lib/{VERSION}/site-packages"
INNER_READONLY = "/readonly"  # SandboxConfig.readonly_paths appear here, importable by name (not under the read-only /opt)


def _name(requirement: str) -> str | None:
    req = Requirement(requirement)
    if req.marker is not None and not req.marker.evaluate({"extra": ""}):
        return None  # an optional extra, or for another platform
    return req.name


@functools.cache
def distributions() -> tuple[metadata.Distribution, ...]:
    """The allowed distributions installed here and everything they require (missing ones skipped)."""
    found: dict[str, metadata.Distribution] = {}
    todo = list(ALLOWED)
    while todo:
        name = todo.pop()
        key = name.lower().replace("_", "-")
        if key in found:
            continue
        try:
            dist = metadata.distribution(name)
        except metadata.PackageNotFoundError:
            log.debug("csp.sandbox: %s is not installed; programs cannot import it", name)
            continue
        found[key] = dist
        todo += [n for r in dist.requires or [] if (n := _name(r))]
    return tuple(found.values())


@functools.cache
def site_entries() -> tuple[tuple[str, str], ...]:
    """(host path, name inside site-packages) of every file or folder the allowed distributions own."""
    entries: dict[str, str] = {}
    for dist in distributions():
        base = Path(str(dist.locate_file("")))  # a SimplePath, which Path does not take as such
        tops: set[str] = set()
        inits: set[str] = set()
        for file in dist.files or []:
            parts = file.parts
            if not parts or parts[0] in {"..", "__pycache__"} or parts[0].endswith(".pth"):
                continue
            if parts[0].startswith("__editable__"):
                continue
            tops.add(parts[0])
            if len(parts) == 2 and parts[1] == "__init__.py":
                inits.add(parts[0])
        for top in sorted(tops):
            path = base / top
            if path.is_dir() and top not in inits and not top.endswith((".dist-info", ".libs")):
                # A namespace folder (google/) is shared by distributions: take only this one's part.
                for file in dist.files or []:
                    if file.parts[0] == top and len(file.parts) > 2 and file.parts[1] != "__pycache__":
                        entries[str(base / top / file.parts[1])] = f"{top}/{file.parts[1]}"
            elif path.exists():
                entries[str(path)] = top
    return tuple(sorted(entries.items(), key=lambda item: item[1]))


def base_prefix() -> Path:
    """The prefix of the interpreter this virtualenv (if any) was made from."""
    return Path(sys.base_prefix)


def base_executable() -> Path:
    """The real base interpreter binary."""
    exe = Path(os.path.realpath(sys.executable))
    candidate = base_prefix() / "bin" / VERSION
    return candidate if candidate.exists() else exe


def stdlib_dir() -> Path:
    return Path(sysconfig.get_paths(vars={"installed_base": sys.base_prefix, "base": sys.base_prefix})["stdlib"])


def shared_libraries() -> list[Path]:
    """libpython*.so* of the base prefix (an interpreter built with --enable-shared needs them)."""
    lib = base_prefix() / "lib"
    return sorted(p for p in lib.glob("libpython*.so*") if p.is_file()) if lib.is_dir() else []


def pyvenv_cfg(home: str) -> str:
    return f"home = {home}\ninclude-system-site-packages = false\nversion = {sys.version.split()[0]}\n"


_venv_lock = threading.Lock()


def host_venv() -> Path:
    """The programs' virtual environment as a host folder of symlinks (fallback backends only)."""
    with _venv_lock:  # concurrent first runs share one
        return _host_venv()


@functools.cache
def _host_venv() -> Path:
    root = Path(tempfile.mkdtemp(prefix="csp-sandbox-venv-"))
    atexit.register(shutil.rmtree, root, True)
    site = root / "lib" / VERSION / "site-packages"
    site.mkdir(parents=True)
    (root / "bin").mkdir()
    (root / "bin" / "python").symlink_to(base_executable())
    (root / "bin" / "python3").symlink_to(base_executable())
    (root / "pyvenv.cfg").write_text(pyvenv_cfg(str(base_executable().parent)))
    for host, name in site_entries():
        target = site / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.symlink_to(host)
    for folder, _, _ in os.walk(root):
        os.chmod(folder, 0o755)
    return root
