"""A logger for the plain (no ROS) cores that take one: it keeps every line with its level.

    log = FakeLog()
    core = Something(log=log)
    assert log.lines == [('info', '...')]; log.text('warning'); log.count('words')
"""


class FakeLog:
    """info / warning / error, as rclpy's logger; `lines` holds (level, text) in order."""

    def __init__(self):
        self.lines = []

    def info(self, text):
        self.lines.append(('info', text))

    def warning(self, text):
        self.lines.append(('warning', text))

    def error(self, text):
        self.lines.append(('error', text))

    def text(self, level):
        """The lines of one level, in order."""
        return [t for lvl, t in self.lines if lvl == level]

    def count(self, words):
        """How many lines (of any level) hold `words`."""
        return sum(words in text for _, text in self.lines)
