"""What a sweep raises: refused before it runs, stopped early, or interrupted."""

from ..errors import BadUsage, Incomplete


class SweepError(BadUsage):
    """A sweep that cannot start as asked; nothing was run or written."""


class SweepIncomplete(Incomplete):
    """A sweep stopped part-way; its completed chunks are kept for --resume."""


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM during a sweep; ``kept`` says what is kept for --resume."""

    def __init__(self, kept):
        super().__init__(kept)
        self.kept = kept  # one sentence
