"""Long computations release the GIL and stop on Ctrl-C (KeyboardInterrupt),
and the module is usable afterwards."""
import os
import signal
import subprocess
import sys
import threading
import time

import momav


CHILD = r"""
import sys, time, momav
af = momav.load_airframe("oct_fix")
print("ready", flush=True)
t = time.monotonic()
try:
    momav.efficiency(af, grid="paper", objective="minmax", solver="ipopt", threads=1)
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted %.3f" % (time.monotonic() - t), flush=True)
r = momav.efficiency(af, grid="paper:30")
print("after", bool((r.status == "optimal").all()), flush=True)
"""


def test_ctrl_c_interrupts_a_long_run():
    env = dict(os.environ)
    p = subprocess.Popen([sys.executable, "-c", CHILD], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=env)
    try:
        assert p.stdout.readline().strip() == "ready"
        time.sleep(0.5)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, err
    lines = out.split("\n")
    assert lines[0].startswith("interrupted"), out
    assert float(lines[0].split()[1]) < 10.0  # stopped long before the end (minutes)
    assert lines[1] == "after True"  # the interrupt flag was cleared


def spin(seconds):
    """Python-level loop iterations in `seconds` (needs the GIL)."""
    n, end = 0, time.monotonic() + seconds
    while time.monotonic() < end:
        n += 1
    return n


def test_the_gil_is_released():
    af = momav.load_airframe("oct_fix")
    done = threading.Event()
    error = []

    def work():
        try:
            momav.efficiency(af, grid="paper:60", objective="minmax", solver="ipopt", threads=1)
        except BaseException as e:  # noqa: B902
            error.append(e)
        finally:
            done.set()

    rate = spin(0.2) / 0.2  # iterations per second with the GIL to ourselves
    t = threading.Thread(target=work)
    t0 = time.monotonic()
    t.start()
    spins = 0
    while not done.is_set() and time.monotonic() < t0 + 120:
        spins += 1
        time.monotonic()
    elapsed = time.monotonic() - t0
    t.join()
    assert not error
    # With the GIL held by the computation this loop would stop after one
    # switch interval (5 ms); released, it runs the whole time (at a rate
    # lowered by the machine's load, hence the wide margin).
    assert elapsed > 0.05, elapsed  # long against the 5 ms switch interval
    assert spins > 0.1 * rate * elapsed, (spins, rate, elapsed)
