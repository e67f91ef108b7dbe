"""Where a running yade job spends its steps, measured in the live run, without stopping or changing it.

Usage: /usr/bin/python3 benchmarks/live_timing.py log=runs/logs/paper_wet_i.4.log [seconds=60]
Every yade process serves a Python prompt on localhost (yade/remote.py; the port and auth cookie are in
its log's third line). This connects to it, turns on ``O.timingEnabled`` for ``seconds`` of wall time,
reads each engine's ``execTime`` before and after, turns the timing off again and prints, per engine,
ms per DEM step, its share of the window's wall time and its calls. The run goes on as before (the
timing adds two clock reads per engine call); its results do not depend on it. Measurements, not tests:
docs/performance.md, "Inside a study run".
"""
import json
import os
import re
import socket
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))   # the repository (bootstrap.py)
from bootstrap import Option, driver_options, positive  # noqa: E402

__all__ = ["PROMPT", "STATE", "prompt_of", "Prompt", "measure", "table"]

PROMPT = re.compile(r"TCP python prompt on localhost:(\d+), auth cookie `(\w+)'")
STATE = "__import__('yade')._live_timing"     # where the remote side keeps the window's numbers
EXEC_TIMES = "list(map(__import__('operator').attrgetter('execTime'), L['o'].engines))"
REPLY_TIMEOUT_S = 30.0


def prompt_of(log):
    """(port, cookie) of the yade prompt a run's log announces; ValueError naming the log if none."""
    try:
        with open(log, errors="replace") as f:
            head = f.read(4096)
    except OSError as e:
        raise ValueError("%s: cannot read the run's log (%s)" % (log, e.strerror)) from None
    m = PROMPT.search(head)
    if not m:
        raise ValueError("%s: no 'TCP python prompt on localhost:<port>, auth cookie' line: not a yade log" % log)
    return int(m.group(1)), m.group(2)


class Prompt:
    """A yade Python prompt over TCP: one single-line statement at a time, its printed output back."""

    def __init__(self, port, cookie):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=REPLY_TIMEOUT_S)
        self._read("Enter auth cookie: ")
        self.sock.sendall((cookie + "\n").encode())
        self._read(">>> ")

    def _read(self, end):
        out = b""
        while not out.endswith(end.encode()):
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("the prompt closed the connection: it refused the log's cookie, so the "
                                      "log's run has ended and another yade holds its port")
            out += chunk
        return out.decode(errors="replace")[:-len(end)]

    def run(self, statement):
        """Printed output of one statement (an expression statement's value is echoed before it: assign it
        to ``_`` to keep it out); RuntimeError with the remote traceback if it raised."""
        self.sock.sendall((statement + "\n").encode())
        out = self._read(">>> ").rstrip("\n")
        if "Traceback (most recent call last)" in out:
            raise RuntimeError(out)
        return out

    def close(self):
        try:
            self.sock.sendall(b"exit\n")
        finally:
            self.sock.close()


def measure(prompt, seconds):
    """Timing window of ``seconds`` in the live run: dict of steps, wall seconds, bodies, real contacts,
    per engine (name, execTime in ns, calls), and ``read_steps``: the steps the run took while the counters
    were being read (the run does not stop for the prompt, so calls and steps may differ by that many)."""
    start = ("L = %s = {'o': __import__('yade.wrapper').wrapper.Omega()}; L['o'].timingEnabled = True; "
             "L.update(a0=L['o'].iter, e0=%s, "
             "c0=list(map(__import__('operator').attrgetter('execCount'), L['o'].engines)), "
             "i0=L['o'].iter, t0=__import__('time').time())" % (STATE, EXEC_TIMES))
    stop = ("L = %s; L.update(n=L['o'].iter - L['i0'], w=__import__('time').time() - L['t0'], e1=%s, "
            "c1=list(map(__import__('operator').attrgetter('execCount'), L['o'].engines)), i1=L['o'].iter); "
            "L['o'].timingEnabled = False" % (STATE, EXEC_TIMES))
    report = ("L = %s; _ = print(__import__('json').dumps(dict(steps=L['n'], wall_s=L['w'], "
              "bodies=len(L['o'].bodies), contacts=L['o'].interactions.countReal(), "
              "names=list(map(lambda e: e.label or type(e).__name__, L['o'].engines)), "
              "ns=list(map(lambda a, b: b - a, L['e0'], L['e1'])), "
              "calls=list(map(lambda a, b: b - a, L['c0'], L['c1'])), "
              "read_steps=L['i1'] - L['a0'] - L['n'])))" % STATE)
    prompt.run(start)
    try:
        time.sleep(seconds)
    finally:
        prompt.run(stop)
    return json.loads(prompt.run(report))


def table(m):
    """Lines of the per-engine table of a :func:`measure` result."""
    n, wall = m["steps"], m["wall_s"]
    if n <= 0:
        return ["no step in the %.0f s window: the run is paused or waiting" % wall]
    out = ["%d steps in %.1f s: %.3f ms/step (%.0f steps/s); %d bodies, %d real contacts"
           % (n, wall, 1e3 * wall / n, n / wall, m["bodies"], m["contacts"]),
           "| engine | ms/step | share of wall | calls | ms/call |", "|---|---|---|---|---|"]
    for name, ns, calls in zip(m["names"], m["ns"], m["calls"]):
        out.append("| %s | %.3f | %.1f %% | %d | %s |" % (
            name, 1e-6 * ns / n, 100 * 1e-9 * ns / wall, calls, "%.3f" % (1e-6 * ns / calls) if calls else "-"))
    rest = wall - 1e-9 * sum(m["ns"])
    out.append("| (outside the engines) | %.3f | %.1f %% | | |" % (1e3 * rest / n, 100 * rest / wall))
    return out


OPTIONS = (Option("log", str, None, "the run's log (runs/logs/<table>.<line>.log, or yade's output)"),
           Option("seconds", positive, 60.0, "wall-clock seconds of the timing window"))


def main(argv):
    o = driver_options(argv, OPTIONS, "live_timing.py")
    if not o.log:
        raise SystemExit("live_timing.py: log= is required (the running job's log)")
    try:
        port, cookie = prompt_of(o.log)
    except ValueError as e:
        raise SystemExit("live_timing.py: %s" % e)
    try:
        prompt = Prompt(port, cookie)
    except OSError as e:
        raise SystemExit("live_timing.py: %s: port %d: %s" % (o.log, port, e.strerror or e))
    try:
        print("\n".join(table(measure(prompt, o.seconds))))
    finally:
        prompt.close()


if __name__ == "__main__":
    main(sys.argv[1:])
