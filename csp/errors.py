"""UsageError: a user's mistake, for every layer that reads user input (command lines report it in one line)."""


class UsageError(Exception):
    """A mistake in the command line, a config or an input file; the message is one line for the user."""
