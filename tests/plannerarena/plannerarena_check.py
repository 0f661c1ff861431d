#!/usr/bin/env python3
"""Planner Arena (Debian's ompl-plannerarena) on a `sensorplan benchmark` database, checked in
headless Chromium: its "Overall performance" tab lists OSP, PDFS, RRTConnect and PRM and draws
their plot, its "Progress" tab OSP, PDFS and PRM (OMPL 1.5's RRTConnect records no progress). docs/BENCHMARKS.md ("Planner Arena") describes what appears.

    plannerarena_check.py SENSORPLAN SCRATCH_DIR

Exit 0: both tabs show our planners; 1: they do not (what is missing is printed); 77 (CTest's skip):
ompl-plannerarena, R, its R packages, ompl_benchmark_statistics or chromium is not installed (named).
Chromium is driven over the DevTools protocol on a pipe (--remote-debugging-pipe): Planner Arena is a
Shiny app whose plots arrive over a websocket after the page has loaded, so the page is polled.
"""
import json
import os
import shlex
import shutil
import socket
import subprocess
import sys
import time

APP = os.environ.get("SENSORPLAN_PLANNERARENA_APP", "/usr/share/ompl/plannerarena")  # another copy of the app
PLANNERS = ["OSP", "PDFS", "RRTConnect", "PRM"]
# The planners the Progress tab can show: those that declare progress properties. OMPL 1.5's
# RRTConnect declares none, so it has no progress data and is not offered there.
PROGRESS_PLANNERS = ["OSP", "PDFS", "PRM"]
R_PACKAGES = ["shiny", "shinyjs", "dplyr", "dbplyr", "pool", "tidyr", "ggplot2", "Hmisc", "RSQLite", "markdown", "mgcv"]


def skip(why):
    print("SKIPPED: " + why)
    sys.exit(77)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Browser:
    """Headless chromium over --remote-debugging-pipe: null-terminated JSON messages on fds 3 and 4."""

    def __init__(self, profile):
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()
        env = dict(os.environ, DBUS_SESSION_BUS_ADDRESS="disabled:", DBUS_SYSTEM_BUS_ADDRESS="disabled:")
        # The shell puts the pipe's ends on fds 3 and 4, where chromium expects them.
        command = " ".join([shlex.quote(os.environ.get("SENSORPLAN_CHROMIUM", "chromium")), "--headless",
                            "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
                            shlex.quote("--user-data-dir=" + profile), "--window-size=1400,1000", "about:blank"])
        self.proc = subprocess.Popen(
            ["/bin/sh", "-c", "exec %s 3<&%d 4>&%d" % (command, to_child_r, from_child_w)],
            pass_fds=(to_child_r, from_child_w), env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_child_r)
        os.close(from_child_w)
        self.buffer = b""
        self.next_id = 0
        self.session = None

    def call(self, method, params=None, session=True):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self.to_child, json.dumps(message).encode() + b"\0")
        while True:
            while b"\0" not in self.buffer:
                chunk = os.read(self.from_child, 1 << 16)
                if not chunk:
                    raise RuntimeError("chromium closed its pipe")
                self.buffer += chunk
            raw, self.buffer = self.buffer.split(b"\0", 1)
            reply = json.loads(raw)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(method + ": " + json.dumps(reply["error"]))
                return reply.get("result", {})

    def open(self, url):
        target = self.call("Target.createTarget", {"url": url}, session=False)["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True},
                                 session=False)["sessionId"]

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True})
        return r.get("result", {}).get("value")

    def close(self):
        try:
            self.call("Browser.close", session=False)
        except Exception:
            pass
        self.proc.wait(timeout=20)


# What a tab shows: the planners offered in its planner selection, and whether its plot is an image
# that loaded (Shiny's renderPlot sends a PNG).
TAB_STATE = """(() => {
  const prefix = "%s";
  const planners = Array.from(document.querySelectorAll("#" + prefix + "_planner_select input[type=checkbox]"))
    .filter((i) => i.checked).map((i) => i.value);
  const img = document.querySelector("#" + prefix + "_plot img");
  const error = document.querySelector("#" + prefix + "_plot.shiny-output-error, #" + prefix + "_plot .shiny-output-error");
  return JSON.stringify({planners: planners, plot: !!(img && img.complete && img.naturalWidth > 100),
                         error: error ? error.textContent : "",
                         text: (document.querySelector("#" + prefix + "_plot") || {textContent: ""}).textContent});
})()"""


def wait_for_tab(browser, prefix, planners, seconds):
    state = {}
    deadline = time.time() + seconds
    while time.time() < deadline:
        state = json.loads(browser.evaluate(TAB_STATE % prefix) or "{}")
        if state.get("plot") and all(any(p.endswith(name) for p in state["planners"]) for name in planners):
            return state
        time.sleep(1)
    return state


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    cli, scratch = sys.argv[1], sys.argv[2]
    if not os.path.isfile(os.path.join(APP, "server.R")):
        skip("ompl-plannerarena is not installed (apt-get install -y ompl-plannerarena)")
    for tool in ("Rscript", "ompl_benchmark_statistics", os.environ.get("SENSORPLAN_CHROMIUM", "chromium")):
        if shutil.which(tool) is None:
            skip(tool + " is not installed")
    missing = subprocess.run(
        ["Rscript", "-e", "cat(setdiff(c(%s), rownames(installed.packages())))" %
         ",".join('"%s"' % p for p in R_PACKAGES)], capture_output=True, text=True).stdout.split()
    if missing:
        skip("Planner Arena needs the R packages " + ", ".join(missing) + ", which are not installed (Debian "
             "bookworm packages no r-cran-pool: plannerarena's launcher installs it from CRAN)")
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    log, db = os.path.join(scratch, "arena.log"), os.path.join(scratch, "arena.db")
    # panda-shelf: OSP and PDFS run long enough (about 0.2 s) for the Benchmark's progress samples.
    subprocess.run([cli, "benchmark", "--scene", "panda-shelf", "--planners", ",".join(PLANNERS), "--runs", "2",
                    "--time", "2", "--seed", "1", "--log", log], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["ompl_benchmark_statistics", log, "-d", db], check=True, stdout=subprocess.DEVNULL)
    app = os.path.join(scratch, "app")
    shutil.copytree(APP, app)
    shutil.copy(db, os.path.join(app, "www", "benchmark.db"))  # Planner Arena's default database
    port = free_port()
    server = subprocess.Popen(
        ["Rscript", "-e", 'shiny::runApp(".", host = "127.0.0.1", port = %d, launch.browser = FALSE)' % port],
        cwd=app, stdout=open(os.path.join(scratch, "shiny.log"), "w"), stderr=subprocess.STDOUT)
    browser = None
    try:
        deadline = time.time() + 60
        while time.time() < deadline:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                time.sleep(0.5)
        browser = Browser(os.path.join(scratch, "profile"))
        browser.open("http://127.0.0.1:%d/" % port)
        failures = []
        perf = wait_for_tab(browser, "perf", PLANNERS, 180)
        print("Overall performance:", json.dumps(perf))
        browser.evaluate('document.querySelector("a[data-value=progress]").click()')
        prog = wait_for_tab(browser, "prog", PROGRESS_PLANNERS, 120)
        print("Progress:", json.dumps(prog))
        for name, state, planners in (("Overall performance", perf, PLANNERS), ("Progress", prog, PROGRESS_PLANNERS)):
            for p in planners:
                if not any(x.endswith(p) for x in state.get("planners", [])):
                    failures.append("%s: %s not among the planners shown" % (name, p))
            if not state.get("plot"):
                failures.append("%s: no plot drawn (%s)" % (name, state.get("error") or state.get("text", "")))
        for f in failures:
            print("FAILED: " + f)
        return 1 if failures else 0
    finally:
        if browser:
            browser.close()
        server.terminate()
        server.wait(timeout=20)


if __name__ == "__main__":
    sys.exit(main())
