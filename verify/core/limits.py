"""Wall-clock limits: a claim (or the loading of a file) that runs too long is stopped.

POSIX only: the limit is a ``signal.setitimer`` alarm on the main thread whose handler
raises :class:`TimeLimitExceeded`.  Elsewhere (Windows, or off the main thread, where
signals cannot be delivered) :func:`time_limit` imposes no limit.  The alarm is noticed
between Python bytecodes, so one long call into native code (flint, gmpy) finishes first.

>>> with time_limit(None):
...     1 + 1
2
"""
from __future__ import annotations

import math
import signal
import threading
import time
from contextlib import contextmanager

__all__ = ["TimeLimitExceeded", "time_limit", "time_limits_supported"]


class TimeLimitExceeded(BaseException):
    """The time limit was reached.

    A BaseException, like KeyboardInterrupt, so that the ``except Exception`` and
    ``except (ArithmeticError, ValueError)`` blocks inside the analysis cannot swallow it.
    """

    def __init__(self, seconds: float):
        super().__init__(f"time limit of {seconds:g} s reached")
        self.seconds = seconds


def time_limits_supported() -> bool:
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


@contextmanager
def time_limit(seconds: float | None):
    """Raise TimeLimitExceeded in the body after ``seconds`` (None or <= 0: no limit).

    Nested limits work: the inner one is armed for its body, and on exit the outer alarm
    is re-armed with the time it has left (at once if that has run out).

    The alarm repeats (every ``seconds``, at most every second) until the body ends: a
    signal handler that raises inside a finaliser (``__del__``, a weakref callback run by the
    garbage collector) has its exception ignored by Python, and a one-shot alarm lost that
    way would let the body run on unlimited (seen: a 14 s load under a 0.3 s limit).
    """
    if not seconds or seconds <= 0 or math.isinf(seconds) or not time_limits_supported():
        yield
        return

    state = {"done": False}

    def on_alarm(signum, frame):
        if not state["done"]:          # never raise inside the clean-up below
            raise TimeLimitExceeded(seconds)

    start = time.monotonic()
    previous_handler = signal.signal(signal.SIGALRM, on_alarm)
    previous_delay, previous_interval = signal.setitimer(signal.ITIMER_REAL, seconds, min(seconds, 1.0))
    try:
        yield
    finally:
        state["done"] = True
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous_handler)
        if previous_delay > 0:
            left = previous_delay - (time.monotonic() - start)
            signal.setitimer(signal.ITIMER_REAL, max(left, 1e-3), previous_interval)
