"""The wall-clock limit of verify.core.limits (POSIX alarms)."""
import signal
import time

import pytest

from verify.core.limits import TimeLimitExceeded, time_limit, time_limits_supported

pytestmark = pytest.mark.skipif(not time_limits_supported(), reason="needs POSIX setitimer")


def spin(seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def test_a_long_body_is_stopped():
    start = time.monotonic()
    with pytest.raises(TimeLimitExceeded):
        with time_limit(0.1):
            time.sleep(30)
    assert time.monotonic() - start < 5


def test_it_is_not_an_ordinary_exception():
    # so that `except Exception` inside the analysis cannot swallow it
    assert not issubclass(TimeLimitExceeded, Exception)
    with pytest.raises(TimeLimitExceeded):
        with time_limit(0.1):
            try:
                spin(30)
            except Exception:
                pass


def test_a_short_body_finishes_and_the_alarm_is_disarmed():
    handler = signal.getsignal(signal.SIGALRM)
    with time_limit(5):
        pass
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
    assert signal.getsignal(signal.SIGALRM) is handler


@pytest.mark.parametrize("seconds", [None, 0, -1, float("inf")])
def test_no_limit(seconds):
    with time_limit(seconds):
        time.sleep(0.01)
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


def test_nested_limits_restore_the_outer_one():
    with pytest.raises(TimeLimitExceeded) as info:
        with time_limit(0.3):
            with time_limit(10):
                pass
            spin(30)                    # the outer limit still fires
    assert info.value.seconds == 0.3
    with pytest.raises(TimeLimitExceeded) as info:
        with time_limit(10):
            with time_limit(0.1):
                spin(30)
    assert info.value.seconds == 0.1


@pytest.mark.skipif(not time_limits_supported(), reason="POSIX time limits")
@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_a_limit_whose_first_alarm_is_swallowed_still_stops_the_body():
    """Python ignores an exception raised in a finaliser: the alarm must come again."""
    import gc
    import time

    class Swallows:                   # a finaliser that runs while the alarm is due
        def __del__(self):
            time.sleep(0.15)

    start = time.monotonic()
    with pytest.raises(TimeLimitExceeded):
        with time_limit(0.1):
            Swallows()
            gc.collect()
            while time.monotonic() - start < 5:
                pass
    assert time.monotonic() - start < 2
