#!/usr/bin/env python3
"""Planner Arena (Debian's ompl-plannerarena) on a `sensorplan benchmark` database, checked in
headless Chromium: its "Overall performance" tab lists OSP, PDFS, RRTConnect and PRM and draws
their plot, its "Progress" tab OSP and PDFS, and PRM when one of its runs lasted long enough to have
progress rows (OMPL 1.5's RRTConnect records no progress). docs/BENCHMARKS.md ("Planner Arena")
describes what appears.

    plannerarena_check.py SENSORPLAN SCRATCH_DIR

Exit 0: both tabs show our planners; 1: they do not (what is missing is printed); 77 (CTest's skip):
ompl-plannerarena, R, its R packages, ompl_benchmark_statistics or chromium is not installed (named).
SENSORPLAN_PLANNERARENA_DIR points at a copy of the app (say one extracted with `apt-get download
ompl-plannerarena && dpkg -x`) instead of /usr/share/ompl/plannerarena. Debian packages no R `pool`,
which the app loads: when it is not installed, the copy in vendor/pool (CRAN's pool 1.0.1, see
vendor/README.md) is installed into the scratch directory's R library for the app (R_LIBS).
Chromium is driven over the DevTools protocol on a pipe (--remote-debugging-pipe): Planner Arena is a
Shiny app whose plots arrive over a websocket after the page has loaded, so the page is polled.
"""
import json
import os
import shlex
import shutil
import socket
import sqlite3
import subprocess
import sys
import time

APP = os.environ.get("SENSORPLAN_PLANNERARENA_DIR", "/usr/share/ompl/plannerarena")  # another copy of the app
VENDORED_POOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "vendor", "pool")
PLANNERS = ["OSP", "PDFS", "RRTConnect", "PRM"]
# The planners the Progress tab can show: those that declare progress properties. OMPL 1.5's
# RRTConnect declares none, so it has no progress data and is not offered there. The tab offers only
# planners with progress rows, sampled every 0.05 s while a run lasts: OSP and PDFS on panda-shelf run
# about 0.2 s (a deterministic search) and always have some; PRM stops at its first solution, after a
# few to a few hundred milliseconds as its threads' timing falls, so it is expected only when it has rows.
PROGRESS_PLANNERS = ["OSP", "PDFS", "PRM"]
ALWAYS_PROGRESS = ["OSP", "PDFS"]
# What the app loads (server.R, global.R; ggplot2's gam smoothing needs mgcv), pool aside ...
R_PACKAGES = ["shiny", "shinyjs", "dplyr", "dbplyr", "tidyr", "ggplot2", "Hmisc", "RSQLite", "markdown", "mgcv"]
# ... and what the vendored pool imports (its DESCRIPTION), all Debian packages (r-cran-dbi, ...).
POOL_IMPORTS = ["DBI", "later", "R6", "rlang", "withr"]


def skip(why):
    print("SKIPPED: " + why)
    sys.exit(77)


def missing_r_packages(names):
    """The packages among names that R cannot find in its libraries."""
    return subprocess.run(
        ["Rscript", "-e", "cat(setdiff(c(%s), rownames(installed.packages())))" % ",".join('"%s"' % p for p in names)],
        capture_output=True, text=True).stdout.split()


def planners_with_progress(db):
    """The planners (their names without OMPL's "geometric_") that have rows in the progress table."""
    with sqlite3.connect(db) as con:
        rows = con.execute("SELECT DISTINCT plannerConfigs.name FROM progress JOIN runs ON progress.runid = runs.id "
                           "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id").fetchall()
    return [name.split("_", 1)[-1] for (name,) in rows]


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
        skip("ompl-plannerarena is not installed (apt-get install -y ompl-plannerarena), nor does "
             "SENSORPLAN_PLANNERARENA_DIR point at a copy of its app (no server.R in %s)" % APP)
    for tool in ("Rscript", "ompl_benchmark_statistics", os.environ.get("SENSORPLAN_CHROMIUM", "chromium")):
        if shutil.which(tool) is None:
            skip(tool + " is not installed")
    have_pool = missing_r_packages(["pool"]) == []
    missing = missing_r_packages(R_PACKAGES + ([] if have_pool else POOL_IMPORTS))
    if missing:
        skip("Planner Arena needs the R packages " + ", ".join(missing) + ", which are not installed (apt-get "
             "install -y " + " ".join("r-cran-" + p.lower() for p in missing) + ")")
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    env = dict(os.environ)
    if not have_pool:
        rlib = os.path.join(scratch, "rlib")
        os.makedirs(rlib)
        install = subprocess.run(["R", "CMD", "INSTALL", "--no-docs", "-l", rlib, VENDORED_POOL],
                                 capture_output=True, text=True)
        if install.returncode != 0:
            print(install.stdout + install.stderr)
            print("FAILED: R CMD INSTALL of the vendored pool (%s)" % VENDORED_POOL)
            return 1
        env["R_LIBS"] = rlib + os.pathsep + env["R_LIBS"] if env.get("R_LIBS") else rlib
        print("pool: the vendored copy, installed into " + rlib)
    log, db = os.path.join(scratch, "arena.log"), os.path.join(scratch, "arena.db")
    # panda-shelf: OSP and PDFS run long enough (about 0.2 s) for the Benchmark's progress samples.
    subprocess.run([cli, "benchmark", "--scene", "panda-shelf", "--planners", ",".join(PLANNERS), "--runs", "2",
                    "--time", "2", "--seed", "1", "--log", log], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["ompl_benchmark_statistics", log, "-d", db], check=True, stdout=subprocess.DEVNULL)
    with_progress = planners_with_progress(db)
    progress_planners = [p for p in PROGRESS_PLANNERS if p in ALWAYS_PROGRESS or p in with_progress]
    for p in PROGRESS_PLANNERS:
        if p not in progress_planners:
            print("Progress: %s has no progress rows in this database (its runs were shorter than 0.05 s), so "
                  "the tab cannot offer it" % p)
    app = os.path.join(scratch, "app")
    shutil.copytree(APP, app)
    shutil.copy(db, os.path.join(app, "www", "benchmark.db"))  # Planner Arena's default database
    port = free_port()
    server = subprocess.Popen(
        ["Rscript", "-e", 'shiny::runApp(".", host = "127.0.0.1", port = %d, launch.browser = FALSE)' % port],
        cwd=app, env=env, stdout=open(os.path.join(scratch, "shiny.log"), "w"), stderr=subprocess.STDOUT)
    browser = None
    try:
        deadline = time.time() + 60
        while time.time() < deadline:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                if server.poll() is not None:
                    break
                time.sleep(0.5)
        if server.poll() is not None:
            print(open(os.path.join(scratch, "shiny.log")).read())
            print("FAILED: the Shiny app exited (%d) before serving" % server.returncode)
            return 1
        browser = Browser(os.path.join(scratch, "profile"))
        browser.open("http://127.0.0.1:%d/" % port)
        failures = []
        perf = wait_for_tab(browser, "perf", PLANNERS, 180)
        print("Overall performance:", json.dumps(perf))
        browser.evaluate('document.querySelector("a[data-value=progress]").click()')
        prog = wait_for_tab(browser, "prog", progress_planners, 120)
        print("Progress:", json.dumps(prog))
        for name, state, planners in (("Overall performance", perf, PLANNERS), ("Progress", prog, progress_planners)):
            for p in planners:
                if not any(x.endswith(p) for x in state.get("planners", [])):
                    failures.append("%s: %s not among the planners shown" % (name, p))
            if not state.get("plot"):
                failures.append("%s: no plot drawn (%s)" % (name, state.get("error") or state.get("text", "")))
        # What R said while drawing (ggplot2's warnings, say a smoothing it could not fit), for the reader.
        lines = open(os.path.join(scratch, "shiny.log"), errors="replace").read().splitlines()
        for i, line in enumerate(lines):
            if "Computation failed" in line or line.startswith("Error"):
                print("shiny.log: " + " ".join(lines[i:i + 3]))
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
