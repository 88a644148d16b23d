"""Every module of the package imports on its own: an import cycle that the usual import
order hides (``import mpc`` first, or one module before another) fails here. And the
command line starts without the heavy libraries."""

from __future__ import annotations

import subprocess
import sys

# In one fresh interpreter: the third-party libraries once, then each module of mpc with
# every mpc module forgotten before it, so each is imported as if it came first.
EACH_ALONE = """
import importlib, pkgutil, sys
import casadi, matplotlib.pyplot, mujoco, numpy, pinocchio, scipy, yaml
import mpc
names = sorted(
    m.name for m in pkgutil.walk_packages(mpc.__path__, "mpc.") if m.name != "mpc.__main__"
)
for name in names:
    for loaded in [k for k in sys.modules if k == "mpc" or k.startswith("mpc.")]:
        del sys.modules[loaded]
    try:
        importlib.import_module(name)
    except Exception as err:
        print(f"{name}: {err!r}")
print(f"{len(names)} modules")
"""


def test_every_module_imports_alone():
    done = subprocess.run([sys.executable, "-c", EACH_ALONE], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.strip().splitlines()
    assert lines[-1].endswith("modules") and int(lines[-1].split()[0]) > 50, lines
    assert lines[:-1] == [], lines[:-1]


def test_the_command_line_starts_without_mujoco_casadi_or_matplotlib():
    code = (
        "import sys, mpc.cli; "
        "print(' '.join(m for m in ('mujoco', 'casadi', 'matplotlib', 'pinocchio') "
        "if m in sys.modules))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == ""


# The controller side's own modules: what runs against a robot's sensor frames. The
# MuJoCo robot (mpc.sim.mujoco_*) is the only place that may read the simulator.
CONTROLLER_SIDE = ("mpc.estimation",)
WITHOUT_MUJOCO = """
import importlib, pkgutil, sys
sys.modules["mujoco"] = None  # importing it now raises ImportError
import {package} as pkg
for m in pkgutil.walk_packages(pkg.__path__, "{package}."):
    importlib.import_module(m.name)
print("ok")
"""


def test_the_estimator_imports_nothing_of_mujoco():
    for package in CONTROLLER_SIDE:
        code = WITHOUT_MUJOCO.format(package=package)
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        assert done.returncode == 0, f"{package}: {done.stderr}"
        assert done.stdout.strip() == "ok"


def test_the_mujoco_check_can_fail():
    """The same check on a module that needs MuJoCo fails (the block is real)."""
    code = 'import sys; sys.modules["mujoco"] = None; import mpc.sim.mujoco_sensors'
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode != 0 and "mujoco" in done.stderr
