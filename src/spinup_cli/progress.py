"""Progress meters, injected into a sweep (diffrax's pattern).

A meter has ``update(points)`` and ``close()``. On a terminal it is a tqdm bar
(points done, rate, time left); elsewhere a plain line on stderr now and then;
with ``--quiet``, nothing. stdout is left for results.
"""

import sys
import time


class Silent:
    def update(self, points):
        pass

    def close(self):
        pass


class PlainLines:
    """A line every ``interval`` seconds (and at the end), for logs and CI."""

    def __init__(self, total, stream, interval=10.0):
        self.total, self.stream, self.interval = total, stream, interval
        self.done = 0
        self.start = self.last = time.monotonic()

    def update(self, points):
        self.done += points
        now = time.monotonic()
        if now - self.last >= self.interval:
            self.last = now
            self._line(now)

    def _line(self, now):
        elapsed = max(now - self.start, 1e-9)
        rate = self.done / elapsed
        left = (self.total - self.done) / rate if rate > 0 else float("nan")
        print(
            f"spinup: {self.done}/{self.total} points ({100 * self.done / self.total:.0f}%), "
            f"{rate:.0f} landings/s, {left:.0f} s left",
            file=self.stream,
            flush=True,
        )

    def close(self):
        pass


class Bar:
    def __init__(self, total, stream):
        from tqdm import tqdm

        class Unmonitored(tqdm):
            # tqdm's monitor is a thread (it unsticks bars updated rarely, and
            # ours is updated every chunk); a thread in this process would keep
            # the sweep from forking its workers (chunks.start_method).
            monitor_interval = 0

        self._bar = Unmonitored(
            total=total, unit="pt", file=stream, smoothing=0.1, dynamic_ncols=True
        )

    def update(self, points):
        self._bar.update(points)

    def close(self):
        self._bar.close()


def meter(total, quiet=False, stream=None):
    """The meter that fits where stderr goes."""
    stream = sys.stderr if stream is None else stream
    if quiet:
        return Silent()
    if hasattr(stream, "isatty") and stream.isatty():
        return Bar(total, stream)
    return PlainLines(total, stream)
