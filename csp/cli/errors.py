"""The one error type of every command line: a user's mistake, reported in one line with exit code 2."""


class UsageError(Exception):
    """A mistake in the command line, a config or an input file; the message is one line for the user."""
