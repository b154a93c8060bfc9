"""The ``drive-irl`` command. Thin: parse arguments, call the library, show progress, write files.

Each module of this package registers its own subcommands through ``register(reg: Registry)``; they are
discovered automatically, so that each part of the tool keeps its CLI beside nothing else's.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
from dataclasses import dataclass

from drive_irl.errors import DriveIRLError


@dataclass
class Registry:
    """Where subcommand modules add their parsers.

    ``top`` holds top-level commands (``demo``, ``fit``, ...); ``collect``, ``evaluate``, ``traces``, ``routes``
    hold the second level of those groups. A parser's ``func`` default is called with the parsed namespace and
    returns the exit code.
    """

    top: argparse._SubParsersAction
    collect: argparse._SubParsersAction
    evaluate: argparse._SubParsersAction
    traces: argparse._SubParsersAction
    routes: argparse._SubParsersAction


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="drive-irl", description="Driving-behaviour IRL on traffic simulators.")
    top = parser.add_subparsers(dest="command", metavar="COMMAND")
    groups = {}
    for name, help_ in [
        ("collect", "record demonstrations into a trajectory table"),
        ("evaluate", "evaluate learned rewards"),
        ("traces", "GPS-like traces: sample and map-match"),
        ("routes", "route-choice IRL: fit, predict, evaluate"),
    ]:
        p = top.add_parser(name, help=help_)
        groups[name] = p.add_subparsers(dest=f"{name}_command", metavar="SOURCE" if name == "collect" else "COMMAND")
        p.set_defaults(func=lambda a, p=p: (p.print_help(), 2)[1])
    reg = Registry(top=top, **groups)
    for mod in sorted(m.name for m in pkgutil.iter_modules(__path__)):
        module = importlib.import_module(f"{__name__}.{mod}")
        if hasattr(module, "register"):
            module.register(reg)
    _describe(parser)
    return parser


def _describe(parser: argparse.ArgumentParser) -> None:
    """Give every subcommand without a description its one-line help as description (shown by ``--help``)."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help for a in action._choices_actions}
            for name, sub in action.choices.items():
                if not sub.description and helps.get(name):
                    text = helps[name]
                    sub.description = text[0].upper() + text[1:] + ("" if text.endswith(".") else ".")
                _describe(sub)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except (DriveIRLError, FileNotFoundError, FileExistsError, KeyError) as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"drive-irl: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("drive-irl: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
