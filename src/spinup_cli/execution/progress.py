"""Progress meters, injected into a sweep (diffrax's pattern).

A meter has ``start(done)`` (computing begins, ``done`` points already there
from a resumed sweep), ``update(points)`` and ``close()``. On a terminal it is
a tqdm bar (points done, rate, time left); elsewhere a plain line on stderr now
and then; with ``--quiet``, nothing. Its clock starts at ``start``, so time
spent compiling the kernels, or points a resumed sweep found done, count in
neither the rate nor the time left. stdout is left for results.
"""

import sys
import time


class Silent:
    def start(self, done):
        pass

    def update(self, points):
        pass

    def close(self):
        pass


class PlainLines:
    """A line every ``interval`` seconds (and at the end), for logs and CI."""

    def __init__(self, total, stream, interval=10.0):
        self.total, self.stream, self.interval = total, stream, interval
        self.start(0)

    def start(self, done):
        self.done = self.initial = done
        self.begun = self.last = time.monotonic()

    def update(self, points):
        self.done += points
        now = time.monotonic()
        if now - self.last >= self.interval:
            self.last = now
            self._line(now)

    def _line(self, now):
        elapsed = max(now - self.begun, 1e-9)
        rate = (self.done - self.initial) / elapsed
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
        self.total, self.stream = total, stream
        self._bar = None

    def start(self, done):
        from tqdm import tqdm

        class Unmonitored(tqdm):
            # tqdm's monitor is a thread (it unsticks bars updated rarely, and
            # ours is updated every chunk); a thread in this process would keep
            # the sweep from forking its workers (local.start_method).
            monitor_interval = 0

        self._bar = Unmonitored(
            total=self.total,
            initial=done,
            unit="pt",
            file=self.stream,
            smoothing=0.1,
            dynamic_ncols=True,
        )

    def update(self, points):
        if self._bar is None:
            self.start(0)
        self._bar.update(points)

    def close(self):
        if self._bar is not None:
            self._bar.close()


def meter(total, quiet=False, stream=None):
    """The meter that fits where stderr goes."""
    stream = sys.stderr if stream is None else stream
    if quiet:
        return Silent()
    if hasattr(stream, "isatty") and stream.isatty():
        return Bar(total, stream)
    return PlainLines(total, stream)
