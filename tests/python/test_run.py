"""Graph.run() gives, bit for bit, the values of `pneuma run`'s CSV log."""
import numpy as np
import pytest

import pneuma
from conftest import DATA, bits, pneuma_cli, read_log, src

GRAPHS = [
    (src("configs", "examples", "demo.yaml"), {}, "2s"),
    (src("configs", "examples", "demo.yaml"), {"amp.k": 3.7, "smooth.tau": "20ms", "log.period": "3ms"}, "1.5s"),
    (f"{DATA}/noisy.yaml", {"seed": 7, "enc.noise_std": 0.02}, None),
    (src("configs", "paper", "fig06_servo_working.yaml"), {"blocks.imp.inputs.force_ref": 5}, "4s"),
]


def compare_with_cli(path, sets, duration, tmp_path):
    log = tmp_path / "cli.csv"
    args = ["run", path, "--log", log, "-q"] + [f"--set={k}={pneuma._value_text(v)}" for k, v in sets.items()]
    if duration:
        args += ["--duration", duration]
    pneuma_cli(*args)
    header, cells = read_log(log)
    r = pneuma.load(path, set=sets).run(duration=duration)
    assert ["t"] + list(r.names) == header
    assert len(r) == len(cells["t"]) > 10
    assert np.array_equal(bits(r.t), bits([float(x) for x in cells["t"]]))
    assert np.array_equal(r.t_ns, [round(float(x) * 1e9) for x in cells["t"]])
    for name in r.names:
        a = r[name]
        if a.dtype == np.float64:
            assert np.array_equal(bits(a), bits([float(x) for x in cells[name]])), name
        else:  # int64 columns, and booleans the CSV writes as 0/1
            assert np.array_equal(a.astype(np.int64), [int(x) for x in cells[name]]), name
    return r


@pytest.mark.parametrize("path,sets,duration", GRAPHS)
def test_arrays_equal_the_cli_log_bit_for_bit(path, sets, duration, tmp_path):
    compare_with_cli(path, sets, duration, tmp_path)


def test_a_run_after_a_run_starts_again_from_the_loaded_state(tmp_path):
    g = pneuma.load(f"{DATA}/noisy.yaml")
    a, b = g.run(), g.run(duration=0.5)
    assert len(b) == 500
    assert np.array_equal(bits(a["smooth.y"][:500]), bits(b["smooth.y"]))
    c = pneuma.load(f"{DATA}/noisy.yaml", set={"seed": 2}).run()
    assert not np.array_equal(a["enc.theta[1]"], c["enc.theta[1]"])  # the seed reaches the noise


def test_named_signals_are_the_columns_of_the_full_log():
    g = pneuma.load(src("configs", "examples", "demo.yaml"))
    full = g.run(duration="1s")
    some = g.run(duration="1s", signals=["smooth.y", "limit"])
    assert some.names == ["smooth.y", "limit.y", "limit.active"]
    assert np.array_equal(bits(some["smooth.y"]), bits(full["smooth.y"]))
    assert some["limit.active"].dtype == np.bool_
    with pytest.raises(ValueError, match="unknown signal 'smooth.z'"):
        g.run(signals=["smooth.z"])


def test_arrays_own_the_recorded_buffers_without_a_copy():
    r = pneuma.load(src("configs", "examples", "demo.yaml")).run(duration="1s")
    a = r["smooth.y"]
    assert not a.flags.owndata and a.base is not None  # a view onto the C++ buffer, kept alive by it
    assert a.ctypes.data == r["smooth.y"].ctypes.data  # the same buffer every time, not a fresh copy
    del r
    assert np.isfinite(a).all() and a.size == 1000  # the array keeps the buffer alive


def test_to_pandas_has_t_then_the_columns():
    r = pneuma.load(src("configs", "examples", "demo.yaml")).run(duration="0.1s")
    df = r.to_pandas()
    assert list(df.columns) == ["t"] + r.names
    assert np.array_equal(bits(df["smooth.y"].to_numpy()), bits(r["smooth.y"]))


def test_bad_durations_are_errors():
    g = pneuma.load(src("configs", "examples", "demo.yaml"))
    with pytest.raises(ValueError, match="not a whole multiple of the tick"):
        g.run(duration="1.5ms")
    with pytest.raises(ValueError, match="duration"):
        g.run(duration="soon")


def test_blocks_are_the_cli_json():
    import json
    cli = json.loads(pneuma_cli("blocks", "--json").stdout)
    assert pneuma.blocks() == cli
    assert any(b.get("type", b.get("name")) in ("basic.gain", "gain") for b in cli) or len(cli) > 10


FIRST_RUNS_IN_TWO_THREADS = """
import sys, threading
import pneuma
gs = [pneuma.load(sys.argv[1]), pneuma.load(sys.argv[1])]
barrier = threading.Barrier(2)
def go(g):
    barrier.wait()
    g.run(duration="10ms")
ts = [threading.Thread(target=go, args=(g,), daemon=True) for g in gs]
for t in ts: t.start()
for t in ts: t.join(timeout=20)
print("done" if not any(t.is_alive() for t in ts) else "stuck", flush=True)
"""


def test_two_graphs_first_runs_from_two_threads_in_a_fresh_process():
    # a fresh interpreter: the first arrays the module makes, in two threads at once
    import subprocess
    import sys
    for _ in range(3):
        try:
            p = subprocess.run([sys.executable, "-c", FIRST_RUNS_IN_TWO_THREADS, src("configs", "examples", "demo.yaml")],
                               capture_output=True, text=True, timeout=40)
        except subprocess.TimeoutExpired:
            raise AssertionError("two first runs from two threads deadlocked")
        assert p.returncode == 0 and p.stdout.strip() == "done", p.stderr


LONG_RUN = """
import os, signal, sys, threading, time
import pneuma
g = pneuma.load(sys.argv[1], set={"log.period": "10s"})
main = threading.main_thread().ident


def long_run():
    return g.run(duration="10000000s", signals=["amp.y"])  # hours of simulation


def in_long_run():
    frame = sys._current_frames().get(main)
    while frame is not None and frame.f_code.co_name != "long_run":
        frame = frame.f_back
    return frame is not None


def ctrl_c_once_running():
    # SIGINT once the main thread is inside g.run() (in long_run, twice 50 ms apart)
    while True:
        if in_long_run():
            time.sleep(0.05)
            if in_long_run():
                os.kill(os.getpid(), signal.SIGINT)
                return
        time.sleep(0.001)


threading.Thread(target=ctrl_c_once_running, daemon=True).start()
try:
    long_run()
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


def test_ctrl_c_stops_a_run_in_progress():
    import subprocess
    import sys
    try:
        p = subprocess.run([sys.executable, "-c", LONG_RUN, src("configs", "examples", "demo.yaml")],
                           capture_output=True, text=True, timeout=120)  # the run itself would take hours
    except subprocess.TimeoutExpired:
        raise AssertionError("Ctrl-C did not stop Graph.run() in progress")
    assert p.stdout.strip() == "interrupted", (p.stdout, p.stderr)
