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


REPEAT_FLOOR = 0.05     # seconds between repeated alarms: far longer than the handler runs


class time_limit:
    """Raise TimeLimitExceeded in the body after ``seconds`` (None or <= 0: no limit).

    Nested limits work: the inner one is armed for its body, and on exit the outer alarm
    is re-armed with the time it has left (at once if that has run out).

    The alarm repeats (every ``seconds``, between REPEAT_FLOOR and 1 s) until the body ends:
    a signal handler that raises inside a finaliser (``__del__``, a weakref or gc callback)
    has its exception ignored by Python, and a one-shot alarm lost that way let the body run
    on unlimited (seen: a 14 s load under a 0.3 s limit, the alarm lost in hypothesis's gc
    callback).  The floor keeps a tiny limit (1e-6 s) from re-entering the handler faster than
    it runs.  The handler never raises inside ``__enter__`` or ``__exit__`` (an alarm there
    would leave the timer armed with nobody to disarm it): an alarm that comes while __enter__
    arms it stops the body before it starts.
    """

    def __init__(self, seconds: float | None):
        self.active = bool(seconds and seconds > 0 and not math.isinf(seconds) and time_limits_supported())
        self.seconds: float = float(seconds) if self.active and seconds else 0.0
        self.done = False
        self.pending = False        # the alarm came while __enter__ was arming it

    def _on_alarm(self, signum, frame) -> None:
        if self.done:
            return
        if frame is not None and frame.f_code in _OWN_CODE:
            self.pending = True     # never inside __enter__/__exit__: the timer is armed/disarmed whole
            return
        raise TimeLimitExceeded(self.seconds)

    def __enter__(self) -> "time_limit":
        if self.active:
            self.start = time.monotonic()
            self.previous_handler = signal.signal(signal.SIGALRM, self._on_alarm)
            repeat = min(max(self.seconds, REPEAT_FLOOR), 1.0)
            self.previous = signal.setitimer(signal.ITIMER_REAL, self.seconds, repeat)
            if self.pending:        # a limit shorter than arming it: stopped before the body
                self.__exit__(None, None, None)
                raise TimeLimitExceeded(self.seconds)
        return self

    def __exit__(self, *exc) -> None:
        if not self.active:
            return
        signal.setitimer(signal.ITIMER_REAL, 0)
        self.done = True
        signal.signal(signal.SIGALRM, self.previous_handler)
        previous_delay, previous_interval = self.previous
        if previous_delay > 0:
            left = previous_delay - (time.monotonic() - self.start)
            signal.setitimer(signal.ITIMER_REAL, max(left, 1e-3), previous_interval)


_OWN_CODE = (time_limit.__enter__.__code__, time_limit.__exit__.__code__)
