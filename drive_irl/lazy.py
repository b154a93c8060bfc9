"""Modules imported on first use, so that a command that never touches pandas or scipy does not pay for them.

``pd = lazy_module("pandas")`` at the top of a module reads like ``import pandas as pd`` and behaves the same once
an attribute is used; until then nothing is imported. ``drive-irl routes predict`` on XML files needs neither
pandas (about a third of a second of start-up on an idle core, with pyarrow) nor scipy.sparse's linear algebra
(issue 21). Written by hand because :class:`importlib.util.LazyLoader` puts half-initialised packages into
``sys.modules``, which pandas and scipy do not survive.
"""

from __future__ import annotations

import importlib
from types import ModuleType
from typing import Any

__all__ = ["lazy_module"]


class _LazyModule(ModuleType):
    def __init__(self, name: str) -> None:
        super().__init__(name)
        self.__dict__["_lazy_target"] = None

    def _load(self) -> ModuleType:
        mod = self.__dict__["_lazy_target"]
        if mod is None:
            mod = importlib.import_module(self.__name__)
            self.__dict__["_lazy_target"] = mod
        return mod

    def __getattr__(self, attr: str) -> Any:
        return getattr(self._load(), attr)

    def __dir__(self) -> list[str]:
        return dir(self._load())


def lazy_module(name: str) -> Any:
    """A stand-in for ``import name`` that imports the module when one of its attributes is first read.

    Examples
    --------
    >>> pd = lazy_module("pandas")
    >>> pd.DataFrame({"a": [1]}).shape  # pandas is imported here
    (1, 1)
    """
    import sys

    if name in sys.modules:  # already paid for: the module itself
        return sys.modules[name]
    return _LazyModule(name)
