"""The error every layer of the generator raises for a bad parameter."""


class ParameterError(ValueError):
    """A physically meaningless parameter; the message says which and why."""
