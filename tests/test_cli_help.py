"""Every drive-irl command has a description and every option a help text (``--help`` is the CLI's manual)."""

import argparse

from drive_irl.cli import build_parser


def _walk(parser: argparse.ArgumentParser, path: list[str]):
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _walk(sub, [*path, name])


def test_every_command_has_a_description_and_every_option_a_help_text():
    missing = []
    for path, parser in _walk(build_parser(), []):
        if path and not parser.description:
            missing.append(f"{' '.join(path)}: no description")
        for a in parser._actions:
            if not isinstance(a, (argparse._HelpAction, argparse._SubParsersAction)) and not a.help:
                missing.append(f"{' '.join(path)} {'/'.join(a.option_strings) or a.dest}: no help")
    assert not missing, missing
