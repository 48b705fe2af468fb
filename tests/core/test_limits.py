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


@pytest.mark.skipif(not time_limits_supported(), reason="POSIX time limits")
def test_tiny_limits_raise_and_leave_no_timer_behind():
    """1e-6 s: the repeated alarm must not re-enter the handler faster than it runs."""
    previous = signal.getsignal(signal.SIGALRM)
    for _ in range(100):
        with pytest.raises(TimeLimitExceeded):
            with time_limit(1e-6):
                while True:
                    pass
        assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
        assert signal.getsignal(signal.SIGALRM) is previous


@pytest.mark.skipif(not time_limits_supported(), reason="POSIX time limits")
def test_a_tiny_claim_limit_neither_hangs_nor_kills_the_run(tmp_path):
    """--max-seconds-per-claim 1e-6 (shorter than arming the alarm): every claim inconclusive,
    naming the option; before the repeating alarm had a floor, this hung or died of SIGALRM."""
    import json
    import subprocess
    import sys
    from pathlib import Path
    fixture = Path(__file__).resolve().parents[1] / "render" / "fixture.toml"
    out = subprocess.run([sys.executable, "-m", "verify", "check", str(fixture), "--quiet", "--json",
                          str(tmp_path / "v.json"), "--max-seconds-per-claim", "1e-6"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    claims = json.loads((tmp_path / "v.json").read_text())["papers"][0]["claims"]
    assert claims and all(c["verdict"] == "inconclusive" and "--max-seconds-per-claim" in " ".join(c["evidence"])
                          for c in claims), [(c["id"], c["verdict"]) for c in claims]
