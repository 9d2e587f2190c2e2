"""The errors a verb reports as one line on stderr with exit code 2 (no third-party imports)."""


class InspectError(Exception):
    """Bad input, or a graph that does not answer."""


class DefinitionError(InspectError, ValueError):
    """A type's definition cannot be found or parsed."""


class BagError(InspectError, ValueError):
    """A bag cannot be created, written or read."""
