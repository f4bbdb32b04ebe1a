"""1 100 idle TCP connections to the live port (no token is needed to open one) of a run
whose descriptor limit is 1 024: the connections over the server's budget are answered 503
at once, and the run's control socket still answers `pneuma status` while they are held."""

import argparse
import os
import resource
import socket
import subprocess
import sys
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_live import report, sigint_failure, start, stop  # noqa: E402

CONNECTIONS, LIMIT = 1100, 1024


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pneuma", required=True)
    ap.add_argument("--graph", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    sock = os.path.join(args.out, "flood.sock")
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if hard < CONNECTIONS + 64:
        print(f"SKIPPED: this process may open {hard} descriptors, the test needs {CONNECTIONS + 64}")
        return 77
    resource.setrlimit(resource.RLIMIT_NOFILE, (LIMIT, hard))  # the run's limit (inherited)
    p, url = start(args, "run", args.graph, "--pace", "--live", "127.0.0.1:0", "--socket", sock)
    resource.setrlimit(resource.RLIMIT_NOFILE, (hard, hard))  # this side's: room for the flood
    u = urllib.parse.urlsplit(url)
    conns = []
    for _ in range(CONNECTIONS):
        c = socket.create_connection((u.hostname, u.port), timeout=60)
        conns.append(c)
    busy = 0
    for c in conns[-100:]:  # the last ones are over any budget the server may have
        c.settimeout(60)
        try:
            busy += c.recv(64).startswith(b"HTTP/1.1 503")
        except OSError:
            pass
    st = subprocess.run([args.pneuma, "status", "--socket", sock], capture_output=True, text=True, timeout=120)
    for c in conns:
        c.close()
    rc, err = stop(p)
    fails = []
    if busy != 100:
        fails.append(f"{busy} of the last 100 connections answered 503")
    if st.returncode != 0 or not st.stdout.startswith("ok: tick"):
        fails.append(f"pneuma status while the connections are held: {st.returncode} {st.stdout[:200]} {st.stderr[:200]}")
    fails += [f for f in [sigint_failure(rc, err)] if f]
    return report(fails, f"{busy} of the last 100 answered 503; status: {st.stdout.splitlines()[0] if st.stdout else st.stderr}")


if __name__ == "__main__":
    sys.exit(main())
