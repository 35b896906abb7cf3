# SPDX-License-Identifier: GPL-3.0-or-later
"""A solve releases the GIL (another Python thread runs meanwhile) and stops on Ctrl-C: SIGINT sent to a
subprocess in the middle of a long solve raises KeyboardInterrupt there within seconds, where the solve
itself would run far longer."""
import os
import signal
import subprocess
import sys
import threading
import time

import fiv

# a degree-300 polynomial with random integer coefficients to 100000 digits: its multiprecision sweeps
# run for minutes (measured: unfinished after 25 s in a plain build). (x - 1)...(x - 100) to 60000
# digits, used before, finished in 1.43 s in an ASan build of the merged engine, before the signal.
CHILD = r"""
import random, sys, time
import fiv
random.seed(1)
c = [random.randint(-1000, 1000) for _ in range(301)]
print("solving", flush=True)
t = time.monotonic()
try:
    fiv.roots(c, digits=100000)
except KeyboardInterrupt:
    print("interrupted %.2f" % (time.monotonic() - t), flush=True)
    sys.exit(3)
print("finished %.2f" % (time.monotonic() - t), flush=True)
"""


def test_ctrl_c_raises_keyboard_interrupt():
    p = subprocess.Popen([sys.executable, "-c", CHILD], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=dict(os.environ))
    assert p.stdout.readline().strip() == "solving"
    time.sleep(1.5)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        raise AssertionError("the solve did not stop within 60 s of SIGINT")
    assert p.returncode == 3, (p.returncode, out, err)
    assert out.startswith("interrupted"), out
    assert time.monotonic() - sent < 30


def test_solve_releases_the_gil():
    c = [1]
    for k in range(1, 61):
        c = [0] + c
        for i in range(len(c) - 1):
            c[i] -= k * c[i + 1]
    # Wilkinson's polynomial plus 1: without it the roots are the integers 1..60, found exact, and the
    # solve took 0.19 s whatever the digits asked (too quick to tell); so it takes about 1.3 s
    c[0] += 1
    ticks = []
    done = threading.Event()

    def solve():
        fiv.roots(c, digits=20000)
        done.set()

    t = threading.Thread(target=solve)
    t.start()
    start = time.monotonic()
    while not done.is_set():  # this thread keeps running Python while the solve runs
        ticks.append(time.monotonic())
        time.sleep(0.01)
    t.join()
    elapsed = time.monotonic() - start
    assert elapsed > 0.2, "the solve was too quick to tell"
    # with the GIL held by the solve, this loop would have run once or twice whatever the machine's load;
    # a loaded machine (other tests beside this one) stretches each 10 ms sleep, so ask for a tenth of
    # the ideal count and at least 5
    assert len(ticks) >= max(5, 0.1 * elapsed / 0.01), (len(ticks), elapsed)
