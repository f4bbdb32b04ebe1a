"""The live page in a real browser (Debian's chromium, headless, over the DevTools pipe):
token and Origin checks, a plotted value against the log at the same tick, a parameter set
from the page (in effect within two ticks, in the events log and in the logged signal), a
swap from the page, the read-only run, and `pneuma view` of the log. On the test graph and
on the wrist's closed loop (configs/control/wrist_hammerstein.yaml), at a wide, the usual
and a narrow viewport: the page's columns do not overlap, the graph's drawing lies inside
its column, its boxes do not overlap, no wire runs through a box other than its two ends,
and the first plot opens on signals the run logs (on the wrist more than the planned
angles, and one of them moves). Screenshots go to --out. Exit 77 (ctest: skipped) when no
browser is installed."""

import argparse
import csv
import http.client
import os
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "live"))
import cdp  # noqa: E402

FAILS = []
TICK_S = 0.01  # live_demo.yaml
HERE = os.path.dirname(os.path.abspath(__file__))
WRIST = os.path.join(HERE, "..", "..", "configs", "control", "wrist_hammerstein.yaml")
VIEWPORTS = ((1920, 1080), (1400, 1000), (760, 1000))  # the last one narrower than the page's three columns


def check(cond, what):
    print(("ok:   " if cond else "FAIL: ") + what, flush=True)
    if not cond:
        FAILS.append(what)


def start(args, *extra):
    p = subprocess.Popen([args.pneuma, *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    seen = []
    stream = p.stdout if extra[0] == "view" else p.stderr
    while time.monotonic() < deadline:
        line = stream.readline()
        if not line:
            break
        seen.append(line)
        if "http://" in line:
            return p, line[line.index("http://"):].strip()
    p.kill()
    raise SystemExit("no URL printed by pneuma " + " ".join(extra) + ":\n" + "".join(seen) + p.stderr.read())


def status(url, headers=None):
    try:
        with urllib.request.urlopen(urllib.request.Request(url, headers=headers or {}), timeout=10) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as e:
        return e.code, e.read().decode()


def upgrade(hostport, target, origin):
    """A WebSocket handshake by hand: the status the server answers it with."""
    c = http.client.HTTPConnection(hostport, timeout=10)
    h = {"Upgrade": "websocket", "Connection": "Upgrade", "Sec-WebSocket-Version": "13",
         "Sec-WebSocket-Key": "dGhlIHNhbXBsZSBub25jZQ=="}
    if origin:
        h["Origin"] = origin
    c.request("GET", target, headers=h)
    s = c.getresponse().status
    c.close()
    return s


def slow_client(hostport, token, signals):
    """A WebSocket client that subscribes and then never reads, with a 4 KiB receive buffer."""
    import json
    s = ws_connect(hostport, token, rcvbuf=4096, timeout=None)
    payload = json.dumps({"op": "subscribe", "signals": signals}).encode()
    mask = os.urandom(4)
    frame = bytes([0x81, 0x80 | 126]) + len(payload).to_bytes(2, "big") + mask
    frame += bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
    s.sendall(frame)
    return s


def ws_connect(hostport, token, rcvbuf=None, timeout=20):
    """A WebSocket by hand, past its handshake (a receive buffer of `rcvbuf` bytes if given)."""
    import base64
    import socket
    s = socket.socket()
    if rcvbuf:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
    s.settimeout(timeout)
    host, port = hostport.split(":")
    s.connect((host, int(port)))
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall((f"GET /ws?token={token} HTTP/1.1\r\nHost: {hostport}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\nOrigin: http://{hostport}\r\n\r\n").encode())
    head = b""
    while b"\r\n\r\n" not in head:
        head += s.recv(1)
    return s


def ws_send(s, payload):
    mask = os.urandom(4)
    n = len(payload)
    head = bytes([0x81, 0x80 | n]) if n < 126 else bytes([0x81, 0x80 | 126]) + n.to_bytes(2, "big")
    s.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload)))


def ws_messages(s):
    """The server's text messages (unmasked frames, fragments joined), one at a time."""
    import json
    buf, message = b"", b""
    def need(k):
        nonlocal buf
        while len(buf) < k:
            chunk = s.recv(65536)
            if not chunk:
                raise EOFError("the server closed the WebSocket")
            buf += chunk
    while True:
        need(2)
        n = buf[1] & 0x7F
        at = 2
        if n == 126:
            need(4)
            n, at = int.from_bytes(buf[2:4], "big"), 4
        elif n == 127:
            need(10)
            n, at = int.from_bytes(buf[2:10], "big"), 10
        need(at + n)
        fin, op, payload, buf = buf[0] & 0x80, buf[0] & 0x0F, buf[at:at + n], buf[at + n:]
        if op in (0, 1):
            message += payload
            if fin:
                yield json.loads(message)
                message = b""


def deep_message(hostport, token):
    """A set nested 15 000 levels deep over the WebSocket: the error the server answers."""
    s = ws_connect(hostport, token)
    ws_send(s, b'{"op":"set","id":1,"blocks":{"amp":{"k":' + b"[" * 15000 + b"1" + b"]" * 15000 + b"}}}")
    for m in ws_messages(s):
        if m.get("type") in ("error", "answer"):
            s.close()
            return m


def stop(p):
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    return p.returncode, err


def sigint_failure(rc, err):
    """"" when a run stopped by stop() ended as SIGINT ends it, else what went wrong."""
    return "" if rc == 1 and "stopped by SIGINT" in err else f"the run did not end as stopped by SIGINT ({rc}): {err[-400:]}"


def report(fails, summary):
    """Prints the failures and the summary line; the script's exit code."""
    for f in fails:
        print("FAIL:", f)
    print(summary)
    return 1 if fails else 0


def read_log(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {round(float(r["t"]) / TICK_S): r for r in rows}  # by tick


# The page's geometry in CSS pixels of the viewport: its three columns, the graph's column,
# the drawing's box, every node box (an SVG rect outside <defs>) and every wire (an SVG path
# outside <defs>) sampled every 2 px along its length with getPointAtLength.
GEOMETRY = """(() => {
  const box = (e) => { const b = e.getBoundingClientRect(); return [b.left, b.top, b.right, b.bottom]; };
  const columns = [...document.querySelectorAll('main > section')].map((s) => ({
    name: s.id || s.querySelector('h2').firstChild.textContent.trim(), box: box(s),
    scroll_width: s.scrollWidth, client_width: s.clientWidth }));
  const graph = document.getElementById('graph'), svg = graph.querySelector('svg');
  const out = { columns, page: [document.documentElement.scrollWidth, document.documentElement.clientWidth] };
  if (!svg) return out;
  const column = graph.closest('section');
  out.column = { box: box(column), scroll_width: column.scrollWidth, client_width: column.clientWidth };
  out.svg = box(svg);
  const outside = (e) => !e.closest('defs');
  out.nodes = [...svg.querySelectorAll('rect')].filter(outside).map((r) => ({
    name: (r.closest('[data-block]') && r.closest('[data-block]').dataset.block) ||
          (r.nextElementSibling ? r.nextElementSibling.textContent : '?'), box: box(r) }));
  out.wires = [...svg.querySelectorAll('path')].filter(outside).map((p) => {
    const n = p.getTotalLength(), m = p.getScreenCTM(), steps = Math.max(2, Math.ceil(n / 2)), pts = [];
    for (let i = 0; i <= steps; ++i) {
      const q = p.getPointAtLength(n * i / steps), s = new DOMPoint(q.x, q.y).matrixTransform(m);
      pts.push([s.x, s.y]);
    }
    const t = p.querySelector('title');
    return { name: t ? t.textContent : p.getAttribute('d').slice(0, 40), pts };
  });
  return out;
})()"""


def overlap(a, b, tol=0.5):
    return min(a[2], b[2]) - max(a[0], b[0]) > tol and min(a[3], b[3]) - max(a[1], b[1]) > tol


def inside(a, outer, tol=1.0):
    return a[0] >= outer[0] - tol and a[1] >= outer[1] - tol and a[2] <= outer[2] + tol and a[3] <= outer[3] + tol


def distance(p, b):
    dx = max(b[0] - p[0], 0, p[0] - b[2])
    dy = max(b[1] - p[1], 0, p[1] - b[3])
    return (dx * dx + dy * dy) ** 0.5


def wait_check(page, expression, what, timeout=60):
    """Waits for the expression (a generous timeout, never a duration asserted); a check."""
    try:
        v = page.wait(expression, timeout=timeout)
    except cdp.CdpError:
        v = None
    check(bool(v), what)
    return v


def drawn(page):
    """After the page has drawn its graph and its first plot: two animation frames later."""
    page.wait("document.querySelector('#graph svg') && pneuma.panels.length > 0", timeout=60)
    page.eval("new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() => done(true))))")


def check_layout(page, what, shot=None):
    """The page's geometry at each viewport size (a screenshot at each when `shot` names one)."""
    for width, height in VIEWPORTS:
        page.viewport(width, height)
        page.wait(f"window.innerWidth === {width}", timeout=30)
        drawn(page)
        try:  # the charts take the new width a frame or more later
            page.wait("[...document.querySelectorAll('main > section')].every((s) => s.scrollWidth <= s.clientWidth + 1)",
                      timeout=20)
        except cdp.CdpError:
            pass  # measured and reported below
        g = page.eval(GEOMETRY)
        at = f"{what} at {width}x{height}"
        cols = g["columns"]
        clash = [(a["name"], b["name"]) for i, a in enumerate(cols) for b in cols[i + 1:] if overlap(a["box"], b["box"])]
        check(len(cols) == 3 and not clash, f"{at}: the page's {len(cols)} columns do not overlap {clash or ''}")
        wide = [(c["name"], c["scroll_width"], c["client_width"]) for c in cols if c["scroll_width"] > c["client_width"] + 1]
        check(not wide, f"{at}: no column is wider inside than its box (scroll width, width: {wide or 'none'})")
        if "svg" not in g:
            check(False, f"{at}: the graph is drawn")
            continue
        col = g["column"]["box"]
        check(inside(g["svg"], col), f"{at}: the graph's drawing {fmt(g['svg'])} lies inside its column {fmt(col)}")
        out = [n["name"] for n in g["nodes"] if not inside(n["box"], col)]
        out += [w["name"] for w in g["wires"] if any(distance(p, col) > 1 for p in w["pts"])]
        check(not out, f"{at}: every box and wire inside the graph's column {out[:6] or ''}")
        nodes = g["nodes"]
        pairs = [(a["name"], b["name"]) for i, a in enumerate(nodes) for b in nodes[i + 1:] if overlap(a["box"], b["box"])]
        check(len(nodes) > 0 and not pairs, f"{at}: no two of the {len(nodes)} node boxes overlap {pairs[:6] or ''}")
        through = []
        for w in g["wires"]:
            ends = {i for i, n in enumerate(nodes) if distance(w["pts"][0], n["box"]) <= 3 or distance(w["pts"][-1], n["box"]) <= 3}
            for i, n in enumerate(nodes):
                b = n["box"]
                inner = (b[0] + 1, b[1] + 1, b[2] - 1, b[3] - 1)
                if i not in ends and any(inner[0] < x < inner[2] and inner[1] < y < inner[3] for x, y in w["pts"]):
                    through.append(f"{w['name']} through {n['name']}")
        check(len(g["wires"]) > 0 and not through,
              f"{at}: none of the {len(g['wires'])} wires passes through a box other than its ends {through[:6] or ''}")
        if shot:
            page.screenshot(os.path.join(os.path.dirname(shot), f"{os.path.basename(shot)}_{width}x{height}.png"))
    page.viewport(1400, 1000)


def fmt(b):
    return "(" + ", ".join(f"{v:.0f}" for v in b) + ")"


def log_columns(path):
    with open(path, newline="") as f:
        return [c for c in next(csv.reader(f)) if c != "t"]


def check_first_plot(page, what, logged):
    """The first plot's signals: columns the run logs."""
    first = page.wait("pneuma.panels.length && pneuma.panels[0].signals.length && pneuma.panels[0].signals", timeout=60)
    check(set(first) <= set(logged), f"{what}: the first plot's signals {first} are columns of the run's log")
    return first


def security(url):
    u = urllib.parse.urlsplit(url)
    token = urllib.parse.parse_qs(u.query)["token"][0]
    base = f"http://{u.netloc}"
    check(status(base + "/")[0] == 401, "page without the token: 401")
    check(status(base + "/?token=" + "0" * 32)[0] == 403, "page with a wrong token: 403")
    check(status(base + "/chart.js")[0] == 401, "Chart.js without the token: 401")
    code, body = status(url)
    check(code == 200 and "/chart.js?token=" + token in body, "page with the token: 200, its files named with it")
    check(status(base + "/app.js?token=" + token, {"Host": "evil.example:80"})[0] == 403, "a foreign Host header: 403")
    check(upgrade(u.netloc, "/ws", base) == 401, "WebSocket without the token: 401")
    check(upgrade(u.netloc, "/ws?token=" + token, "http://evil.example") == 403, "WebSocket from another Origin: 403")
    check(upgrade(u.netloc, "/ws?token=" + token, None) == 403, "WebSocket without an Origin: 403")
    check(upgrade(u.netloc, "/ws?token=" + token, base) == 101, "WebSocket with the token and the page's Origin: 101")
    return base, token


def live_run(args, browser):
    log = os.path.join(args.out, "live.csv")
    for f in (log, log[:-4] + ".events.csv"):
        if os.path.exists(f):
            os.remove(f)
    p, url = start(args, "run", args.graph, "--pace", "--live", "--live-control", "--log", log)
    base, token = security(url)
    deep = deep_message(urllib.parse.urlsplit(url).netloc, token)
    check("nests deeper than 64 levels" in deep.get("error", ""),
          f"a set nested 15 000 levels deep is refused, and the run goes on ({deep})")
    page = browser.new_page(url)
    page.wait("pneuma.info && pneuma.last('wave.y')")
    first = page.eval("pneuma.panels[0].signals")
    check_layout(page, "live run", os.path.join(args.out, "live_layout"))
    # a client that never reads loses frames, counted, and the page goes on
    signals = page.eval("pneuma.info.columns.slice(0, 32)")
    slow = slow_client(urllib.parse.urlsplit(url).netloc, token, signals)
    dropped = page.wait("document.getElementById('status').textContent.match(/all (\\d+)/) && "
                        "Number(document.getElementById('status').textContent.match(/all (\\d+)/)[1]) > 0 && "
                        "document.getElementById('status').textContent", timeout=60)
    frames = page.eval("pneuma.frames")
    page.wait(f"pneuma.frames > {frames + 30}", timeout=30)
    check(True, f"a client that never reads: frames dropped and counted ({dropped}); the page still gets frames")
    # in the browser too: a WebSocket without the token never opens
    refused = page.eval("""new Promise((done) => { const w = new WebSocket(`ws://${location.host}/ws`);
        w.onopen = () => done('opened'); w.onclose = () => done('refused'); setTimeout(() => done('timeout'), 5000); })""")
    check(refused == "refused", f"in the browser, a WebSocket without the token is refused ({refused})")
    # a second panel plotting amp.y, picked from its menu
    page.eval("""document.getElementById('addpanel').click();
        const sel = [...document.querySelectorAll('.panel select')].pop(); sel.value = 'amp.y';
        sel.dispatchEvent(new Event('change'));""")
    page.wait("pneuma.last('amp.y')")
    # set amp.k from its parameter field
    page.eval("""const i = document.querySelector('input[data-block="amp"][data-param="k"]'); i.value = '5';
        document.querySelector('button[data-block="amp"]').click();""")
    a = page.wait("pneuma.answers.length >= 1 && pneuma.answers[0]", timeout=20)
    check(a.get("ok") is True, f"set from the page answered ok ({a})")
    ev = page.wait("pneuma.events.find((e) => e.event === 'set' && e.block === 'amp')", timeout=20)
    check(ev["tick"] == a["tick"] and 0 <= ev["tick"] - a["requested_tick"] <= 2,
          f"the set is in the page's events log at tick {ev['tick']}, asked at tick {a['requested_tick']} (<= 2 later)")
    # a swap from the form
    page.eval("""document.getElementById('swap-block').value = 'amp';
        document.getElementById('swap-block').dispatchEvent(new Event('change'));
        document.getElementById('swap-type').value = 'basic.gain';
        document.getElementById('swap-params').value = 'k: 7';
        document.getElementById('swap-go').click();""")
    b = page.wait("pneuma.answers.length >= 2 && pneuma.answers[1]", timeout=20)
    check(b.get("ok") is True and b["changes"][0]["to"].startswith("basic.gain "), f"swap from the page answered ok ({b})")
    sw = page.wait("pneuma.events.find((e) => e.event === 'swap' && e.block === 'amp')", timeout=20)
    check("k=7" in sw["detail"], f"the swap is in the page's events log: {sw['detail']}")
    page.wait(f"pneuma.last('amp.y') && pneuma.last('amp.y').tick > {sw['tick'] + 100}", timeout=20)
    page.eval("document.getElementById('pause').click()")
    time.sleep(0.5)
    shown = page.eval("({wave: pneuma.last('wave.y'), amp: pneuma.last('amp.y'), frames: pneuma.frames})")
    page.screenshot(os.path.join(args.out, "live_page.png"))
    slow.close()
    # a run without --live-control: the page watches only
    code, err = stop(p)
    check(code == 1 and "stopped by SIGINT" in err, "the run stopped by SIGINT, log flushed")
    logged = log_columns(log)
    check(first and set(first) <= set(logged), f"live run: the first plot's signals {first} are columns of the run's log")
    rows = read_log(log)
    for name, key in (("wave.y", "wave"), ("amp.y", "amp")):
        pt = shown[key]
        row = rows.get(pt["tick"])
        check(row is not None and float(row[name]) == pt["y"],
              f"{name} shown at tick {pt['tick']} = {pt['y']!r}, logged {row[name] if row else None}")
    t_set, t_swap = ev["tick"], sw["tick"]
    # amp.y = k·wave.y exactly (one IEEE multiplication, here as in the block); a paced run
    # may skip ticks (overrun: skip), so only the ticks in the log are compared
    def k_is(k, ticks):
        ticks = [n for n in ticks if n in rows]
        return bool(ticks) and all(float(rows[n]["amp.y"]) == k * float(rows[n]["wave.y"]) for n in ticks)
    before = max(n for n in rows if n < t_set)
    check(k_is(2, range(0, t_set)), f"k = 2 on every logged tick before the set (the last one {before})")
    check(t_set in rows and k_is(5, range(t_set, t_swap)), f"k = 5 from tick {t_set} (the set event's) to {t_swap - 1}")
    check(t_swap in rows and k_is(7, range(t_swap, max(rows) + 1)), f"k = 7 from tick {t_swap} (the swap's) to the end")
    return log, shown


def read_only(args, browser):
    p, url = start(args, "run", args.graph, "--pace", "--live", "--duration", "60s", "--quiet")
    page = browser.new_page(url)
    page.wait("pneuma.info")
    check(page.eval("document.querySelector('button[data-block=\"amp\"]').disabled") is True,
          "without --live-control the page's set button is disabled")
    page.eval("pneuma.answers.length = 0; ws_send = null;")
    page.eval("""(() => { const w = new WebSocket(`ws://${location.host}/ws?token=` +
        new URLSearchParams(location.search).get('token'));
        w.onmessage = (m) => { const a = JSON.parse(m.data); if (a.type === 'answer') pneuma.answers.push(a); };
        w.onopen = () => w.send(JSON.stringify({op: 'set', id: 1, blocks: {amp: {k: '9'}}})); })()""")
    a = page.wait("pneuma.answers[0]", timeout=20)
    check(a["ok"] is False and "--live-control" in a["error"], f"a set without --live-control is refused: {a['error']}")
    stop(p)


def view(args, browser, log, shown):
    # the CSV log with its events file, then the same run as an MCAP record (events inside)
    record = os.path.splitext(log)[0] + ".mcap"
    c = subprocess.run([args.pneuma, "log", "convert", log, record], capture_output=True, text=True)
    check(c.returncode == 0, f"log convert to MCAP: {c.stderr}")
    for path, what in ((log, "view"), (record, "view of the MCAP record")):
        p, url = start(args, "view", path, "--graph", args.graph)
        page = browser.new_page(url)
        page.wait("pneuma.info && pneuma.info.mode === 'view'")
        check_first_plot(page, what, log_columns(log))
        if path == log:
            check_layout(page, what)
        page.eval("""document.getElementById('addpanel').click();
            const sel = [...document.querySelectorAll('.panel select')].pop(); sel.value = 'amp.y';
            sel.dispatchEvent(new Event('change'));""")
        last = read_log(log)
        n_last = max(last)
        got = page.wait(f"pneuma.last('amp.y') && pneuma.last('amp.y').tick === {n_last} && pneuma.last('amp.y')", timeout=60)
        check(got["y"] == float(last[n_last]["amp.y"]), f"{what}: the last amp.y plotted is the log's last ({got['y']!r})")
        ticks = page.eval("pneuma.series.get('wave.y').map((p) => p.tick)")
        check(ticks == sorted(last), f"{what}: wave.y plotted once per logged row, in order ({len(ticks)} points, {len(last)} rows)")
        kinds = page.wait("pneuma.events.length >= 3 && pneuma.events.map((e) => e.event)", timeout=20)
        check("set" in kinds and "swap" in kinds and "stop" in kinds, f"{what}: the log's events are on the page ({kinds})")
        if path == log:
            page.screenshot(os.path.join(args.out, "view_page.png"))
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=30)
        check(p.returncode == 0, f"{what} ends cleanly on SIGTERM")


def wrist(args, browser):
    """The wrist's closed loop: its drawing, and a first plot of the signals its log section names."""
    log = os.path.join(args.out, "wrist.csv")
    for f in (log, log[:-4] + ".events.csv"):
        if os.path.exists(f):
            os.remove(f)
    p, url = start(args, "run", WRIST, "--pace", "--live", "--log", log, "--duration", "600s", "--quiet")
    page = browser.new_page(url)
    page.wait("pneuma.info", timeout=60)
    drawn(page)
    first = page.eval("pneuma.panels[0].signals")
    check(first != ["plan.theta[0]"] and any(not n.startswith("plan.") for n in first),
          f"wrist: the first plot is more than the planned angles ({first})")
    wait_check(page, "pneuma.panels[0].signals.some((n) => { const s = pneuma.series.get(n) || []; "
               "return s.length > 1 && s.some((q) => q.y !== s[0].y); })",
               "wrist: a signal of the first plot moves (it is not a flat line)")
    check_layout(page, "wrist, live run", os.path.join(args.out, "wrist_layout"))
    stop(p)
    logged = log_columns(log)
    check(set(first) <= set(logged), f"wrist: the first plot's signals {first} are columns of the run's log")
    p, url = start(args, "view", log, "--graph", WRIST)
    page = browser.new_page(url)
    page.wait("pneuma.info && pneuma.info.mode === 'view'", timeout=60)
    check_first_plot(page, "wrist, view", logged)
    check_layout(page, "wrist, view")
    page.screenshot(os.path.join(args.out, "wrist_view_page.png"))
    p.send_signal(signal.SIGTERM)
    p.wait(timeout=30)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pneuma", required=True)
    ap.add_argument("--graph", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if not cdp.find_chromium():
        print("SKIPPED: no chromium browser installed (apt-get install chromium); the live page is not tested")
        return 77
    browser = cdp.Browser()
    try:
        log, shown = live_run(args, browser)
        read_only(args, browser)
        view(args, browser, log, shown)
        wrist(args, browser)
    finally:
        browser.close()
    print(f"screenshots in {args.out}")
    if FAILS:
        print(f"{len(FAILS)} checks failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
