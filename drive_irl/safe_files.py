"""Reading untrusted JSON and XML files: data only, bounded work, the library's own errors.

Every reader of a user's JSON or XML goes through here, so one place decides what a hostile file can do:

* **JSON** (:func:`read_json`, :func:`parse_json`): ``NaN``, ``Infinity`` and numbers that overflow to infinity
  (``1e999``) are refused (Python's :mod:`json` accepts them, other readers do not); nesting deeper than
  :data:`MAX_JSON_DEPTH` is refused before anything recurses over it (a 200,000-deep file would otherwise end in
  a ``RecursionError``); integers too long to convert are refused.
* **XML** (:func:`parse_xml`, :func:`iterparse_xml`): parsed with :mod:`defusedxml` (no external entities, no
  entity declarations at all, so no "billion laughs" expansion; DTD-free SUMO files are unaffected); a malformed
  file, an undefined entity or a forbidden construct becomes
  ``error("<file>: invalid XML at line L, column C: malformed XML (...)")``.

``error`` is the :class:`~drive_irl.errors.DriveIRLError` subclass of the caller (``RewardFormatError``,
``SumoError``, ``ExportError``, ...), so each reader keeps raising its own documented type.
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

from drive_irl.errors import DriveIRLError

__all__ = ["MAX_JSON_DEPTH", "check_json_tree", "iterparse_xml", "parse_json", "parse_xml", "read_json"]

#: Deepest nesting of objects / arrays a JSON file may have (reward files need 4).
MAX_JSON_DEPTH = 64


def _bad_constant(name: str) -> Any:
    raise ValueError(f"non-finite number {name} (JSON has no NaN or infinity)")


def _finite_float(s: str) -> float:
    v = float(s)
    if not math.isfinite(v):
        raise ValueError(f"number {s} overflows to infinity")
    return v


def _depth_ok(text: str, limit: int) -> int | None:
    """Character offset where ``text`` nests deeper than ``limit`` (brackets outside strings), or None."""
    depth, in_str, esc = 0, False, False
    for i, ch in enumerate(text):
        if in_str:
            if esc:
                esc = False
            elif ch == "\\":
                esc = True
            elif ch == '"':
                in_str = False
        elif ch == '"':
            in_str = True
        elif ch in "[{":
            depth += 1
            if depth > limit:
                return i
        elif ch in "]}":
            depth -= 1
    return None


def parse_json(text: str, *, source: str, error: type[DriveIRLError] = DriveIRLError,
               max_depth: int = MAX_JSON_DEPTH) -> Any:
    """Parse JSON text strictly (see the module docstring).

    Raises
    ------
    error
        ``"<source>: not valid JSON: ..."``, naming the line and column where the parser stopped.
    """
    at = _depth_ok(text, max_depth)
    if at is not None:
        line = text.count("\n", 0, at) + 1
        raise error(f"{source}: line {line}: JSON nested deeper than {max_depth} levels; not a drive_irl file")
    try:
        return json.loads(text, parse_constant=_bad_constant, parse_float=_finite_float)
    except json.JSONDecodeError as exc:
        raise error(f"{source}: not valid JSON (truncated?): {exc}") from None
    except (ValueError, RecursionError) as exc:  # our hooks; over-long integers (int max str digits)
        raise error(f"{source}: not valid JSON: {exc}") from None


def read_json(path: str | os.PathLike, *, error: type[DriveIRLError] = DriveIRLError,
              max_depth: int = MAX_JSON_DEPTH) -> Any:
    """Read and strictly parse a JSON file.

    Raises
    ------
    error
        Missing file, a folder, not UTF-8 text, or not valid JSON (see :func:`parse_json`); names the file.
    """
    p = Path(path)
    if not p.exists():
        raise error(f"{p}: no such file")
    if p.is_dir():
        raise error(f"{p}: is a folder, expected a JSON file")
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"{p}: not a text (JSON) file: {exc}") from None
    except OSError as exc:
        raise error(f"{p}: cannot read: {exc.strerror or exc}") from None
    return parse_json(text, source=str(p), error=error, max_depth=max_depth)


def check_json_tree(obj: Any, *, source: str, error: type[DriveIRLError] = DriveIRLError,
                    max_depth: int = MAX_JSON_DEPTH) -> None:
    """Check an already-parsed JSON-like object (a dict from Python): depth and finite numbers only.

    Raises
    ------
    error
        ``"<source>: field 'weights.speed': not a finite number (nan)"`` or a nesting-depth error.
    """
    stack: list[tuple[Any, str, int]] = [(obj, "", 0)]
    while stack:
        o, where, depth = stack.pop()
        if depth > max_depth:
            raise error(f"{source}: field '{where}': nested deeper than {max_depth} levels")
        if isinstance(o, bool) or o is None or isinstance(o, str):
            continue
        if isinstance(o, float) and not math.isfinite(o):
            raise error(f"{source}: field '{where or '(top level)'}': not a finite number ({o})")
        if isinstance(o, int) and abs(o) > 1.7e308:
            raise error(f"{source}: field '{where or '(top level)'}': integer too large for a float")
        if isinstance(o, dict):
            stack.extend((v, f"{where}.{k}" if where else str(k), depth + 1) for k, v in o.items())
        elif isinstance(o, (list, tuple)):
            stack.extend((v, f"{where}[{i}]", depth + 1) for i, v in enumerate(o))


# ------------------------------------------------------------------------------------------------------ XML


def _xml_error(exc: Exception, source: str, error: type[DriveIRLError]) -> DriveIRLError:
    from defusedxml import DefusedXmlException

    if isinstance(exc, DefusedXmlException):
        return error(f"{source}: forbidden XML construct ({exc}); drive_irl reads no DTD entities or external "
                     "references")
    pos = getattr(exc, "position", None)
    where = f" at line {pos[0]}, column {pos[1]}" if pos else ""
    msg = re.sub(r":\s*line \d+, column \d+$", "", str(exc))
    return error(f"{source}: invalid XML{where}: malformed XML ({msg})")


def parse_xml(path: str | os.PathLike | IO[bytes], *, error: type[DriveIRLError] = DriveIRLError,
              source: str | None = None) -> Any:
    """The root element of an XML file (ElementTree), parsed safely.

    Raises
    ------
    error
        Malformed XML, an undefined entity, or a DTD entity / external reference (names file and line).
    """
    import xml.etree.ElementTree as ET

    from defusedxml import DefusedXmlException
    from defusedxml.ElementTree import parse

    src = source or str(path)
    try:
        return parse(path if not isinstance(path, os.PathLike) else str(path)).getroot()
    except (ET.ParseError, DefusedXmlException) as exc:
        raise _xml_error(exc, src, error) from None


def iterparse_xml(path: str | os.PathLike | IO[bytes], events: tuple[str, ...] = ("end",), *,
                  error: type[DriveIRLError] = DriveIRLError, source: str | None = None) -> Iterator[tuple[str, Any]]:
    """Stream ``(event, element)`` pairs of an XML file (memory stays flat), parsed safely.

    Raises
    ------
    error
        As :func:`parse_xml`, when the streaming parser reaches the bad part.
    """
    import xml.etree.ElementTree as ET

    from defusedxml import DefusedXmlException
    from defusedxml.ElementTree import iterparse

    src = source or str(path)
    try:
        yield from iterparse(path if not isinstance(path, os.PathLike) else str(path), events=events)
    except (ET.ParseError, DefusedXmlException) as exc:
        raise _xml_error(exc, src, error) from None
