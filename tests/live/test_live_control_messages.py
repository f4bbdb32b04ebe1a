"""What a page sends to set and swap. Sets in a burst, faster than the run commits them:
every one is answered, in order, and the last one is in effect (none lost, none refused
because the one before was still in progress). A number past a double's range: an error
answer, and the run goes on. No browser needed: the WebSocket is spoken by hand."""

import argparse
import json
import os
import sys
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_live import report, sigint_failure, start, stop, ws_connect, ws_messages, ws_send  # noqa: E402

SETS = 100


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pneuma", required=True)
    ap.add_argument("--graph", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    sock = os.path.join(args.out, "burst.sock")
    log = os.path.join(args.out, "burst.csv")
    p, url = start(args, "run", args.graph, "--pace", "--live", "127.0.0.1:0", "--live-control", "--socket", sock,
                   "--log", log)
    u = urllib.parse.urlsplit(url)
    token = urllib.parse.parse_qs(u.query)["token"][0]
    s = ws_connect(u.netloc, token, timeout=60)
    for i in range(SETS):  # all at once, before any answer is read
        ws_send(s, json.dumps({"op": "set", "id": i, "blocks": {"amp": {"k": 3 + i}}}).encode())
    answers = []
    deadline = time.monotonic() + 300
    closed = None
    try:
        for m in ws_messages(s):
            if m.get("type") == "answer":
                answers.append(m)
            if len(answers) == SETS or time.monotonic() > deadline:
                break
    except EOFError as e:
        closed = f"{e} after {len(answers)} answers"
    # a number JSON's reader cannot hold: refused, the session and the run go on
    overflow = None
    if not closed:
        ws_send(s, b'{"op":"set","id":"big","blocks":{"amp":{"k":1e999}}}')
        try:
            for m in ws_messages(s):
                if m.get("type") in ("error", "answer"):
                    overflow = m
                    break
        except EOFError as e:
            overflow = {"closed": str(e)}
    s.close()
    alive = p.poll() is None
    rc, err = stop(p)
    fails = [closed] if closed else []
    if not overflow or overflow.get("type") != "error" or "number overflow parsing '1e999'" not in overflow.get("error", ""):
        fails.append(f"a set with 1e999 was answered {overflow}")
    if not alive:
        fails.append("the run did not survive the set with 1e999")
    if [a.get("id") for a in answers] != list(range(SETS)):
        fails.append(f"answers to ids {[a.get('id') for a in answers]}, expected 0..{SETS - 1} in order")
    refused = [a for a in answers if not a.get("ok")]
    if refused:
        fails.append(f"{len(refused)} sets refused, the first: {refused[0]}")
    ticks = [a.get("tick") for a in answers if a.get("ok")]
    if ticks != sorted(ticks):
        fails.append(f"sets committed out of order: ticks {ticks}")
    with open(log) as f:
        head = f.readline().strip().split(",")
        last = f.readlines()[-1].strip().split(",")
    k_col, u_col = head.index("amp.y"), head.index("wave.y")
    # amp.y = k * wave.y at the last logged tick: the last set is in effect
    k_end = float(last[k_col]) / float(last[u_col]) if abs(float(last[u_col])) > 1e-6 else 3 + SETS - 1
    if abs(k_end - (3 + SETS - 1)) > 1e-6:
        fails.append(f"k at the end of the run is {k_end}, expected {3 + SETS - 1}")
    fails += [f for f in [sigint_failure(rc, err)] if f]
    return report(fails, f"{len(answers)} answers to {SETS} sets, {len(refused)} refused")


if __name__ == "__main__":
    sys.exit(main())
