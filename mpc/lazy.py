"""Package attributes imported on first use (PEP 562), so that importing a package does
not import every module in it: ``import mpc`` stays light (``mpc --help`` needs neither
MuJoCo nor CasADi), and a module deep in one package can use a leaf of another without
pulling that package's whole ``__init__`` in (and with it an import cycle)."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any


def lazy_exports(
    package: str, namespace: dict[str, Any], exports: dict[str, str]
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for ``package`` whose names in ``exports`` come
    from the modules named there (name -> dotted module path). A name is imported on
    first access and then kept in ``namespace`` (the package's globals)."""

    def get(name: str) -> Any:
        module = exports.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        namespace[name] = value  # later look-ups do not come here
        return value

    def names() -> list[str]:
        return sorted({*namespace, *exports})

    return get, names
