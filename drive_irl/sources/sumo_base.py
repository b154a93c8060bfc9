"""The SUMO installation and its files behind one small adapter: where SUMO is, a well-formed XML check, and
reading a network with sumolib with its errors turned into drive_irl's (sumolib raises bare exceptions and may
call ``sys.exit`` on a bad file). Below every module that runs or reads SUMO.
"""

from __future__ import annotations

import contextlib
import io
import os
from pathlib import Path
from typing import Any

from drive_irl.errors import DriveIRLError
from drive_irl.safe_files import iterparse_xml

#: root elements a SUMO file of each kind must have
_ROOTS = {"network": ("net",), "route file": ("routes",), "SUMO config": ("configuration", "sumoConfiguration")}



class SumoError(DriveIRLError):
    """SUMO could not load or run a scenario, or a SUMO file is malformed (the message names the file)."""


def sumo_home() -> Path:
    """SUMO's installation folder (``$SUMO_HOME``, else the ``eclipse-sumo`` package's), with PROJ set up.

    SUMO's binaries need ``PROJ_LIB`` pointing at SUMO's own proj data for georeferenced networks; it is set
    here (unless the user set it) so that every entry point gets it.
    """
    home = os.environ.get("SUMO_HOME")
    if not home:
        try:
            import sumo  # the eclipse-sumo wheel

            home = sumo.SUMO_HOME
        except ImportError:  # pragma: no cover - eclipse-sumo is a dependency
            raise SumoError("SUMO is not installed: set SUMO_HOME or `pip install eclipse-sumo`") from None
        os.environ["SUMO_HOME"] = str(home)
    proj = Path(home) / "data" / "proj"
    if proj.is_dir():
        os.environ.setdefault("PROJ_LIB", str(proj))
        os.environ.setdefault("PROJ_DATA", str(proj))
    return Path(home)


def check_xml(path: str | os.PathLike, *, what: str = "file") -> Path:
    """Check that ``path`` exists and is well-formed XML; return it as a Path.

    Raises
    ------
    SumoError
        ``"<path>: no such <what>"`` or ``"<path>: invalid XML at line L, column C: ..."``.
    """
    p = Path(path)
    if not p.exists():
        raise SumoError(f"{p}: no such {what}")
    if p.is_dir():
        raise SumoError(f"{p}: is a folder, expected a {what}")
    root = None
    for _, el in iterparse_xml(p, ("start",), error=SumoError):
        root = el.tag if root is None else root
    expect = _ROOTS.get(what)
    if expect and root not in expect:
        raise SumoError(f"{p}: not a {what}: its root element is <{root}>, expected <{expect[0]}>")
    return p


def read_sumolib_net(path: Path, *, internal: bool) -> Any:
    """A SUMO network read by sumolib (with connections; internal edges if asked), its errors as SumoError."""
    sumo_home()
    check_xml(path, what="network")
    import sumolib

    try:
        with contextlib.redirect_stderr(io.StringIO()):
            return sumolib.net.readNet(str(path), withInternal=internal, withConnections=True)
    except Exception as exc:  # sumolib raises bare exceptions (and may sys.exit) on bad nets
        raise SumoError(f"{path}: cannot read the SUMO network: {exc}") from None
    except SystemExit:
        raise SumoError(f"{path}: cannot read the SUMO network") from None
