"""Errors that mean "bad input": the CLI prints them as one line and exits with status 2."""


class JnsError(ValueError):
    """An input that jns refuses: a non-physical parameter, a malformed file, a missing path."""
