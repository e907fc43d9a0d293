#!/usr/bin/env python3
"""A bounded load test of `pulleygen serve` on 127.0.0.1 (standard library only).

Usage: scripts/serve_load.py BINARY [--quick]

Starts `BINARY serve configs/optimal.yaml --port 0`, then the load: ANALYZE concurrent
POST /api/analyze (configs/optimal.yaml, each on its own connection) and HALF_OPEN connections
that send half a request header and then nothing. During it, two rounds of searches, each of
SEARCHES searches of configs/envelope-optimal.yaml (≈ 12 s each on an idle core), every one with
its own `x-pulleygen-client` id ("rotating"), and the page's own search (configs/optimal.yaml,
polled every 250 ms as the page polls): (a) the page's search first, then the rotating ones;
(b) the rotating ones first, then the page's, retried once a second while it is refused (as a
user clicking again). Meanwhile it samples the server's RSS, threads and open files from /proc
every 100 ms and asks POST /api/live every 250 ms on a fresh connection, timing the answer.
At the end it posts four analyses of 20 000 samples and, a second later, sends SIGINT and times
the exit.

Prints the figures: peak RSS (and VmHWM), threads, open files; the analyze answers by status;
how many half-open connections the server closed; each round's rotating searches by status and
the page's search (its first answer, attempts, end state, sets done, seconds); /api/live's
latency (median, p95, max) and failures during the load. Exits 1 when a page's search did not
complete, /api/live failed or answered slower than LIVE_SLOW, the server held more than
RSS_LIMIT, or it did not stop within STOP_LIMIT of SIGINT.

--quick (CI, well under a minute): 12 analyze requests (fewer than the queue holds, so none waits
for the deadline), 300 half-open connections, 10 searches a round.
"""
import http.client
import json
import os
import re
import resource
import signal
import socket
import statistics
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
QUICK = "--quick" in sys.argv
ANALYZE, HALF_OPEN, SEARCHES = (12, 300, 10) if QUICK else (200, 1100, 30)
LIVE_SLOW = 5.0  # s: the slowest /api/live answer the run accepts
RSS_LIMIT = 1 << 30  # bytes
STOP_LIMIT = 3.0  # s from SIGINT to exit
SEARCH_LIMIT = 240.0  # s: the page's search must end within this
SPEC = open(os.path.join(ROOT, "configs/optimal.yaml"), "rb").read()
SLOW_SPEC = open(os.path.join(ROOT, "configs/envelope-optimal.yaml"), "rb").read()


class Server:
    def __init__(self, binary):
        self.proc = subprocess.Popen([binary, "serve", "configs/optimal.yaml", "--port", "0"], cwd=ROOT,
                                     stdout=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        m = re.search(r"http://([0-9.]+):([0-9]+)/", line)
        if not m:
            raise SystemExit("serve_load: no address in %r" % line)
        self.host, self.port = m.group(1), int(m.group(2))
        self.origin = "http://%s:%d" % (self.host, self.port)

    def request(self, method, path, body=None, headers=None, timeout=120):
        """(status, JSON or bytes, seconds); a fresh connection each time."""
        start = time.monotonic()
        c = http.client.HTTPConnection(self.host, self.port, timeout=timeout)
        try:
            c.request(method, path, body=body, headers=headers or {})
            r = c.getresponse()
            data = r.read()
            kind = r.getheader("content-type") or ""
            value = json.loads(data) if kind.startswith("application/json") else data
            return r.status, value, time.monotonic() - start
        finally:
            c.close()


class Sampler(threading.Thread):
    """The server's RSS, threads and open files every 100 ms."""

    def __init__(self, pid):
        super().__init__(daemon=True)
        self.pid, self.stop = pid, threading.Event()
        self.rss = self.threads = self.fds = self.hwm = 0

    def run(self):
        while not self.stop.is_set():
            try:
                status = open("/proc/%d/status" % self.pid).read()
                kb = lambda key: int(re.search(key + r":\s+(\d+)", status).group(1))
                self.rss = max(self.rss, kb("VmRSS") * 1024)
                self.hwm = max(self.hwm, kb("VmHWM") * 1024)
                self.threads = max(self.threads, kb("Threads"))
                self.fds = max(self.fds, len(os.listdir("/proc/%d/fd" % self.pid)))
            except (OSError, AttributeError):
                pass
            time.sleep(0.1)


class LiveProbe(threading.Thread):
    """POST /api/live every 250 ms on a fresh connection, as a page whose connection was closed."""

    def __init__(self, server):
        super().__init__(daemon=True)
        self.server, self.stop = server, threading.Event()
        self.times, self.failures = [], []

    def run(self):
        while not self.stop.is_set():
            try:
                status, _, seconds = self.server.request("POST", "/api/live", SPEC, self.server.page_headers(), 30)
                if status == 200:
                    self.times.append(seconds)
                else:
                    self.failures.append("status %d" % status)
            except (OSError, http.client.HTTPException) as e:
                self.failures.append(repr(e))
            time.sleep(0.25)


def page_headers(server):
    return {"Origin": server.origin, "Sec-Fetch-Site": "same-origin", "Content-Type": "text/plain;charset=UTF-8"}


Server.page_headers = page_headers


def page_search(server, result, retry):
    """The page's "search around here": start (once a second while refused, with `retry`), poll
    every 250 ms until it ends."""
    start = time.monotonic()
    headers = dict(server.page_headers(), **{"x-pulleygen-client": "page"})
    result["attempts"] = 0
    while True:
        status, body, _ = server.request("POST", "/api/search", SPEC, headers)
        result["attempts"] += 1
        result.setdefault("first_answer", "%d %s" % (status, body.get("error", "") if isinstance(body, dict) else ""))
        if status == 202 or not retry or time.monotonic() - start > SEARCH_LIMIT:
            break
        time.sleep(1)
    if status != 202:
        result["state"] = "refused"
        return
    while time.monotonic() - start < SEARCH_LIMIT:
        _, s, _ = server.request("GET", "/api/search/%d" % body["id"], timeout=30)
        if s["state"] not in ("running", "queued"):
            result.update(state=s["state"], message=s.get("message"), done=s["done"], total=s["total"],
                          seconds=round(time.monotonic() - start, 2), run_ms=s["elapsed_ms"])
            return
        time.sleep(0.25)
    result["state"] = "still running after %d s" % SEARCH_LIMIT


def rotating(server, n):
    """n searches, each with its own client id: their statuses and the ids of those accepted."""
    statuses, ids = [], []
    for i in range(n):
        try:
            status, body, _ = server.request("POST", "/api/search", SLOW_SPEC, {"x-pulleygen-client": "rotating-%d" % i})
            statuses.append(status)
            if status == 202:
                ids.append(body["id"])
        except (OSError, http.client.HTTPException) as e:
            statuses.append(type(e).__name__)
    return statuses, ids


def search_rounds(server, out):
    """(a) the page's search, then the rotating ones; (b) the rotating ones, then the page's."""
    a = {}
    page = threading.Thread(target=page_search, args=(server, a, False))
    page.start()
    time.sleep(0.2)
    a_rotating, ids = rotating(server, SEARCHES)
    page.join()
    for i in ids:
        server.request("DELETE", "/api/search/%d" % i)
    b_rotating, ids = rotating(server, SEARCHES)
    b = {}
    page_search(server, b, True)
    for i in ids:
        server.request("DELETE", "/api/search/%d" % i)
    out.update(a=a, a_rotating=a_rotating, b=b, b_rotating=b_rotating)


def half_open(server, n):
    """n connections, each with half a request header."""
    socks = []
    for _ in range(n):
        try:
            s = socket.create_connection((server.host, server.port), timeout=5)
            s.sendall(b"GET /api/spec HTTP/1.1\r\nHost: 127.0.0.1\r\n")
            socks.append(s)
        except OSError:
            break
    return socks


def closed_count(socks):
    closed = 0
    for s in socks:
        s.setblocking(False)
        try:
            closed += s.recv(1) == b""
        except BlockingIOError:
            pass
        except OSError:
            closed += 1
        s.close()
    return closed


def counts(statuses):
    out = {}
    for s in statuses:
        out[s] = out.get(s, 0) + 1
    return ", ".join("%s: %d" % (k, v) for k, v in sorted(out.items(), key=str))


def main():
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    resource.setrlimit(resource.RLIMIT_NOFILE, (min(hard, max(soft, 4096)), hard))
    server = Server(os.path.abspath(sys.argv[1]))
    sampler = Sampler(server.proc.pid)
    sampler.start()
    quiet = [server.request("POST", "/api/live", SPEC)[2] for _ in range(5)]
    probe = LiveProbe(server)
    probe.start()
    load_start = time.monotonic()
    analyze = []

    def one_analyze():
        try:
            analyze.append(server.request("POST", "/api/analyze", SPEC, timeout=180)[0])
        except (OSError, http.client.HTTPException) as e:
            analyze.append(type(e).__name__)

    workers = [threading.Thread(target=one_analyze) for _ in range(ANALYZE)]
    for w in workers:
        w.start()
    socks = half_open(server, HALF_OPEN)
    searches = {}
    search_rounds(server, searches)
    for w in workers:
        w.join()
    load_seconds = time.monotonic() - load_start
    probe.stop.set()
    probe.join()
    closed = closed_count(socks)
    sampler.stop.set()
    sampler.join()

    def heavy():
        try:
            server.request("POST", "/api/analyze", SPEC + b"tolerances: {samples: 20000}\n", timeout=60)
        except (OSError, http.client.HTTPException):
            pass

    for _ in range(4):  # work in flight when SIGINT comes
        threading.Thread(target=heavy, daemon=True).start()
    time.sleep(1)
    server.proc.send_signal(signal.SIGINT)
    stop_start = time.monotonic()
    try:
        server.proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        server.proc.kill()
        server.proc.wait()
    stopped = time.monotonic() - stop_start

    live = sorted(probe.times)
    p95 = live[min(len(live) - 1, int(0.95 * len(live)))] if live else float("inf")
    print("serve_load: %d analyze, %d half-open connections, %d rotating searches%s"
          % (ANALYZE, HALF_OPEN, SEARCHES, " (--quick)" if QUICK else ""))
    print("  server RSS peak %.0f MB (VmHWM %.0f MB), %d threads, %d open files"
          % (sampler.rss / 1e6, sampler.hwm / 1e6, sampler.threads, sampler.fds))
    print("  /api/analyze: %s (the load took %.1f s)" % (counts(analyze), load_seconds))
    print("  half-open: %d opened, %d closed by the server by the end" % (len(socks), closed))
    print("  /api/live quiet: median %.3f s; under load: %d answers, median %.3f s, p95 %.3f s, max %.3f s, "
          "%d failures%s" % (statistics.median(quiet), len(live), statistics.median(live) if live else float("nan"),
                             p95, live[-1] if live else float("nan"), len(probe.failures),
                             (" (" + "; ".join(sorted(set(probe.failures))[:3]) + ")") if probe.failures else ""))
    print("  (a) the page's search, then %d rotating: rotating %s; the page's %s"
          % (SEARCHES, counts(searches["a_rotating"]), json.dumps(searches["a"], sort_keys=True)))
    print("  (b) %d rotating, then the page's: rotating %s; the page's %s"
          % (SEARCHES, counts(searches["b_rotating"]), json.dumps(searches["b"], sort_keys=True)))
    print("  SIGINT to exit: %.2f s" % stopped)
    problems = []
    for r in "ab":
        if searches[r].get("state") != "done":
            problems.append("the page's search (%s) did not complete" % r)
    if probe.failures or p95 > LIVE_SLOW or not live:
        problems.append("/api/live failed or was slow")
    if sampler.rss > RSS_LIMIT:
        problems.append("RSS over %d MB" % (RSS_LIMIT >> 20))
    if stopped > STOP_LIMIT:
        problems.append("took %.1f s to stop" % stopped)
    print("serve_load: " + ("; ".join(problems) if problems else "all bounds held"))
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
