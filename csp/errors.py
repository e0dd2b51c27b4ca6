"""UsageError: a user's mistake, for every layer that reads user input (command lines report it in one line);
and the exit codes the commands share."""

EXIT_USAGE = 2          # a usage error, or a fatal fault (a rejected key, an exhausted quota) halted the work
EXIT_NOT_EVALUATED = 3  # infrastructure faults left work undone; the same command resumes it
EXIT_INTERRUPTED = 130  # Ctrl-C (128 + SIGINT, as shells report it); what finished is kept and the command resumes


class UsageError(Exception):
    """A mistake in the command line, a config or an input file; the message is one line for the user."""
