"""The suite's one rule for a refused command line: exit 2, one line on stderr that names what
was wrong, never a traceback (the workspace's programs all promise it)."""


def assert_one_line_error(proc, words, where=''):
    """`proc` (a finished subprocess.run with text output) exited 2 with one stderr line that
    holds `words` (a string, or a list or tuple of strings that the line holds each of), and no
    traceback; returns that line."""
    where = f'{where}: ' if where else ''
    assert proc.returncode == 2, f'{where}exit {proc.returncode}: {proc.stdout}{proc.stderr}'
    assert 'Traceback' not in proc.stderr, f'{where}{proc.stderr}'
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, f'{where}{len(lines)} lines: {proc.stderr}'
    for word in [words] if isinstance(words, str) else words:
        assert word in lines[0], f'{where}{word!r} not in {lines[0]!r}'
    return lines[0]
