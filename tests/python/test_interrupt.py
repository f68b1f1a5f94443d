"""The GIL is released during computations, and KeyboardInterrupt stops a long run cleanly."""

import _thread
import threading
import time

import pytest

import gaitcont

# How long after the interrupt the call may take to raise: the library's stance integrations
# end within milliseconds of the request and the runner polls signals every 50 ms.
MAX_STOP_SECONDS = 2.0


def long_continuation():
    # l_T over [0, 1] in steps of 1e-4 with refined figures: far longer than the 0.2 s
    # before the interrupt (several seconds).
    return gaitcont.branch(param="l_T", from_=0.0, to=1.0, start=0.3, step=1e-4,
                           refine_figures=True, threads=1)


def long_optimization():
    # The default run takes ~1.3 s; this budget takes minutes.
    return gaitcont.optimize(algorithm="direct-l", max_evaluations=100000)


@pytest.mark.parametrize("run", [long_continuation, long_optimization])
def test_keyboard_interrupt_stops_a_long_run(run):
    reference = gaitcont.gait(trajectory=False)
    timer = threading.Timer(0.2, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        run()
    stopped = time.monotonic() - start
    timer.join()
    assert stopped < 0.2 + MAX_STOP_SECONDS
    # The library-wide stop request was cleared: the next call computes normally.
    again = gaitcont.gait(trajectory=False)
    assert again.converged and again.fixed_point.tolist() == reference.fixed_point.tolist()
    assert again.speed == reference.speed


def test_the_gil_is_released_during_a_computation():
    ticks = 0
    stop = threading.Event()

    def count():
        nonlocal ticks
        while not stop.is_set():
            ticks += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    time.sleep(0.01)
    before = ticks
    gaitcont.simulate(steps=2000, trajectory=False)  # ~0.25 s of C++
    during = ticks - before
    stop.set()
    counter.join()
    assert during > 20  # a thread that held the GIL would have let the counter run ~0 times


def test_an_interrupt_stops_only_the_call_it_was_aimed_at():
    # A KeyboardInterrupt in the main thread's long run must not reach a computation running
    # meanwhile in another thread: each call has its own stop request.
    reference = gaitcont.gait(trajectory=False)
    walk_reference = gaitcont.simulate(steps=50, trajectory=False)
    results = []
    walks = []
    main_done = threading.Event()

    def other_thread():
        # Keeps computing until well after the interrupt has landed and been handled.
        while not main_done.is_set() or len(results) < 3:
            results.append(gaitcont.gait(trajectory=False))
            walks.append(gaitcont.simulate(steps=50, trajectory=False))

    worker = threading.Thread(target=other_thread)
    worker.start()
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            long_continuation()
    finally:
        main_done.set()
        timer.join()
        worker.join()
    assert len(results) >= 3
    for g in results:
        assert g.converged, g.message
        assert g.fixed_point.tolist() == reference.fixed_point.tolist()
    for w in walks:
        assert w.completed
        assert w.z_after.tolist() == walk_reference.z_after.tolist()
