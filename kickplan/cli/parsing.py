"""The ``kickplan`` parser class and its ``--help`` layout, shared by every subcommand."""

from __future__ import annotations

import argparse
import sys
from typing import NoReturn

__all__ = ["KickplanParser", "HelpFormatter", "FORMATS_REFERENCE", "with_formats_reference"]

#: Where every ``--help`` sends a user for the file formats (scenario JSON, plan
#: output, batch lines, results.json, trajectory CSV, ball_model.json, kick table).
FORMATS_REFERENCE = "file formats: docs/formats.md in the project"


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Every option's default in its help, and hand-laid-out text kept as written.

    argparse's own defaults formatter appends ``(default: %(default)s)`` to every
    option; here it is left out where the help already states its default (many say
    what ``None`` means: "default: the shipped table") and for flags, whose default
    is always "off". In a description or epilog, a paragraph with line breaks
    (examples, a docstring paragraph) is printed as written; one without is wrapped.
    """

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if (
            "default" in text
            # identity, not ==: a default of 0 or 0.0 equals False and must be shown
            or any(action.default is v for v in (None, False, argparse.SUPPRESS))
            or not action.option_strings
        ):
            return text
        return text + " (default: %(default)s)"

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        paragraphs = text.strip("\n").split("\n\n")
        return "\n\n".join(
            "\n".join(indent + line for line in par.splitlines())
            if "\n" in par
            else super(HelpFormatter, self)._fill_text(par, width, indent)
            for par in paragraphs
        )


class KickplanParser(argparse.ArgumentParser):
    """argparse's errors as one line (no usage block) naming the option, exit code 2.

    The project's rule for bad input is one line on stderr and exit 2; argparse's
    default prints the whole usage first, which for ``validate`` is a dozen lines.
    """

    def __init__(self, *args, **kwargs) -> None:
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        # "argument --games: must be >= 1" reads as the run-time errors do ("--games: ...");
        # the others (an unknown option, a missing one) point to --help.
        if message.startswith("argument "):
            message = message.removeprefix("argument ")
        else:
            message = f"{message} (see {self.prog} --help)"
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        sys.exit(2)


def with_formats_reference(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Append the pointer to the formats reference to ``parser``'s epilog."""
    parts = [parser.epilog.rstrip(), FORMATS_REFERENCE] if parser.epilog else [FORMATS_REFERENCE]
    parser.epilog = "\n\n".join(parts)
    return parser
