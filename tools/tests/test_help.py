"""Every option of every edemgen subcommand says its default in --help (and, for the scenes, its
unit), so that a user sees what the default scene is without reading the code."""
import argparse

from edemgen.__main__ import parser


def subcommands():
    top = parser()
    choices = next(action for action in top._actions if isinstance(action, argparse._SubParsersAction)).choices
    return choices.items()


def test_every_option_with_a_default_shows_it_in_the_help():
    checked = 0
    for name, sub in subcommands():
        text = " ".join(sub.format_help().split())
        for action in sub._actions:
            if not action.option_strings or action.help == argparse.SUPPRESS or action.required:
                continue
            if isinstance(action, (argparse._HelpAction, argparse._StoreTrueAction)) or action.default is None:
                continue
            option = action.option_strings[-1]
            help_text = " ".join((action.help or "").split())
            assert "default" in sub._get_formatter()._expand_help(action) or "default" in help_text, \
                f"edemgen {name} {option}: its help does not say the default ({action.default!r})"
            assert option in text
            checked += 1
    assert checked > 40
