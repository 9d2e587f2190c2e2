"""The evolver's one-line errors: a run that cannot start or resume, and an OSError told short.

Every tool prints a RunError as one line (cli.fail) and exits 2; nothing here imports the rest
of pal_evolver, so every module may raise it.
"""


class RunError(ValueError):
    """A run cannot start or resume (bad folder, mismatched checkpoint): one-line message."""


def os_reason(exc, named=None):
    """An OSError as a short reason, naming its file unless that is `named` already."""
    filename = getattr(exc, 'filename', None)
    where = f' ({filename})' if filename and str(filename) != str(named) else ''
    return f'{exc.strerror or exc}{where}'
