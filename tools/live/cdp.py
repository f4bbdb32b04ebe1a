"""A small Chrome DevTools Protocol client over --remote-debugging-pipe (Python's
standard library only): no WebSocket library, no npm, no browser download. Drives Debian's
/usr/bin/chromium headless for tests/live and tools/bench/bench_live.py.

The pipe protocol: the browser reads commands on fd 3 and writes answers and events on
fd 4, each a JSON object followed by a NUL byte."""

import base64
import fcntl
import json
import os
import shutil
import subprocess
import tempfile
import threading
import time


def find_chromium():
    """$PNEUMA_CHROMIUM when set (and only it), else Debian's chromium."""
    names = [os.environ["PNEUMA_CHROMIUM"]] if "PNEUMA_CHROMIUM" in os.environ else [
        "/usr/bin/chromium", "chromium", "chromium-browser"]
    for name in names:
        if name and shutil.which(name):
            return shutil.which(name)
    return None


class CdpError(RuntimeError):
    pass


class Browser:
    def __init__(self, chromium=None, width=1400, height=1000):
        self.exe = chromium or find_chromium()
        if not self.exe:
            raise CdpError("no chromium found (apt-get install chromium)")
        self.profile = tempfile.mkdtemp(prefix="pneuma-chromium-")
        cmd_r, cmd_w = os.pipe()  # we write commands, the browser reads fd 3
        out_r, out_w = os.pipe()  # the browser writes fd 4, we read
        # above 10, so that moving them onto 3 and 4 in the child cannot clobber one another
        hi = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (cmd_r, out_w)]
        for fd in (cmd_r, out_w):
            os.close(fd)

        def child():
            os.dup2(hi[0], 3)
            os.dup2(hi[1], 4)

        args = [self.exe, "--headless=new", "--remote-debugging-pipe", "--disable-gpu", "--no-first-run",
                "--no-default-browser-check", "--disable-extensions", "--disable-background-networking",
                f"--user-data-dir={self.profile}", f"--window-size={width},{height}", "about:blank"]
        if os.geteuid() == 0:
            args.insert(1, "--no-sandbox")  # chromium refuses to run as root with its sandbox
        self.proc = subprocess.Popen(args, preexec_fn=child, pass_fds=(3, 4), stdin=subprocess.DEVNULL,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for fd in hi:
            os.close(fd)
        self.w = os.fdopen(cmd_w, "wb", buffering=0)
        self.r = os.fdopen(out_r, "rb", buffering=0)
        self.next_id = 1
        self.answers = {}
        self.events = []
        self.cv = threading.Condition()
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()
        self.width, self.height = width, height
        self.version = self.call("Browser.getVersion", timeout=120)["product"]  # up and answering

    def _read(self):
        buf = b""
        while True:
            chunk = self.r.read(1 << 16)
            if not chunk:
                with self.cv:
                    self.answers[None] = "closed"
                    self.cv.notify_all()
                return
            buf += chunk
            while b"\0" in buf:
                msg, buf = buf.split(b"\0", 1)
                m = json.loads(msg)
                with self.cv:
                    if "id" in m:
                        self.answers[m["id"]] = m
                    else:
                        self.events.append(m)
                    self.cv.notify_all()

    def call(self, method, params=None, session=None, timeout=60):
        with self.cv:
            i = self.next_id
            self.next_id += 1
        m = {"id": i, "method": method, "params": params or {}}
        if session:
            m["sessionId"] = session
        self.w.write(json.dumps(m).encode() + b"\0")
        deadline = time.monotonic() + timeout
        with self.cv:
            while i not in self.answers:
                if None in self.answers:
                    raise CdpError(f"{method}: the browser closed its pipe")
                left = deadline - time.monotonic()
                if left <= 0:
                    raise CdpError(f"{method}: no answer in {timeout} s")
                self.cv.wait(left)
            a = self.answers.pop(i)
        if "error" in a:
            raise CdpError(f"{method}: {a['error']}")
        return a.get("result", {})

    def new_page(self, url="about:blank"):
        t = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        s = self.call("Target.attachToTarget", {"targetId": t, "flatten": True})["sessionId"]
        p = Page(self, s)
        p.call("Page.enable")
        p.call("Runtime.enable")
        p.viewport(self.width, self.height)
        if url != "about:blank":
            p.goto(url)
        return p

    def close(self):
        try:
            self.call("Browser.close", timeout=5)
        except CdpError:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


class Page:
    def __init__(self, browser, session):
        self.b, self.s = browser, session

    def call(self, method, params=None, timeout=60):
        return self.b.call(method, params, self.s, timeout)

    def goto(self, url):
        r = self.call("Page.navigate", {"url": url})
        if r.get("errorText"):
            raise CdpError(f"navigate {url}: {r['errorText']}")
        self.wait("document.readyState === 'complete'", timeout=30)

    def eval(self, expression, timeout=60):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True},
                      timeout)
        if "exceptionDetails" in r:
            d = r["exceptionDetails"]
            raise CdpError(f"{expression[:80]}: {d.get('exception', {}).get('description', d.get('text'))}")
        return r["result"].get("value")

    def wait(self, expression, timeout=30, poll=0.1):
        """Waits until the expression is truthy; returns its value."""
        deadline = time.monotonic() + timeout
        while True:
            v = self.eval(expression)
            if v:
                return v
            if time.monotonic() > deadline:
                raise CdpError(f"timed out after {timeout} s waiting for: {expression}")
            time.sleep(poll)

    def viewport(self, width, height):
        """The page's viewport in CSS pixels (the page lays itself out again)."""
        self.size = (width, height)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def screenshot(self, path):
        """The whole page at the viewport's width: the viewport made as tall as the page for
        the picture (no scroll bar, so the layout is the viewport width's), then put back."""
        width, height = self.size
        full = height
        for _ in range(3):  # the page's height at the new size may differ
            page = min(self.eval("Math.ceil(document.documentElement.scrollHeight)"), 16000)  # a GPU texture's bound
            if page <= full:
                break
            full = page
            self.call("Emulation.setDeviceMetricsOverride",
                      {"width": width, "height": full, "deviceScaleFactor": 1, "mobile": False})
            self.eval("new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() => done(true))))")
        data = self.call("Page.captureScreenshot", {"format": "png"})["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))
        if full != height:
            self.viewport(width, height)
