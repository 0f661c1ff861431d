#!/usr/bin/env python3
"""Planner Arena (Debian's ompl-plannerarena) on a `sensorplan benchmark` database, checked in
headless Chromium. The database holds two experiments: panda-shelf (OSP, PDFS, RRTConnect and PRM,
runs of 0.1-0.3 s), whose "Overall performance" tab must list the four planners and draw their
plot, and ur5-pillar-unreachable (OSP, PDFS and PRM; the goal is unreachable, so every run lasts its
whole 2 s limit and has about 40 progress samples), which the check selects on the "Progress" tab:
it must list the three planners and draw curves (OMPL 1.5's RRTConnect records no progress). Curves
are checked twice: the plot image must have coloured pixels (ggplot2's grey theme, its axes, grid and
text, have none; a plot whose smoothing failed has none), and the app's log, from the moment the
problem was selected, must have no "Computation failed" line (geom_smooth's gam fit failing).
docs/BENCHMARKS.md ("Planner Arena") describes what appears.

    plannerarena_check.py SENSORPLAN SCRATCH_DIR

Exit 0: both tabs show our planners and the progress plot has curves; 1: not (what is missing is
printed); 77 (CTest's skip): ompl-plannerarena, R, its R packages, ompl_benchmark_statistics or
chromium is not installed (named). SENSORPLAN_PLANNERARENA_DIR points at a copy of the app (say one
extracted with `apt-get download ompl-plannerarena && dpkg -x`) instead of
/usr/share/ompl/plannerarena. Debian packages no R `pool`, which the app loads: when it is not
installed, the copy in vendor/pool (CRAN's pool 1.0.1, see vendor/README.md) is installed into the
scratch directory's R library for the app (R_LIBS). Chromium is driven over the DevTools protocol on
a pipe (--remote-debugging-pipe): Planner Arena is a Shiny app whose plots arrive over a websocket
after the page has loaded, so the page is polled.
"""
import base64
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
# The Overall performance tab's problem: solved in 0.1-0.3 s by every planner.
PERF_SCENE = "panda-shelf"
# The Progress tab's problem. Planner Arena smooths each planner's progress samples (taken every
# 0.05 s while a run lasts) with geom_smooth(method = "gam"), which needs more than 10 distinct times
# per planner, and its x axis runs to trunc(max(time)): sub-second runs give no curves. The goal of
# ur5-pillar-unreachable cannot be reached, so every planner runs its whole limit (PROGRESS_TIME s,
# about 40 samples each).
PROGRESS_SCENE = "ur5-pillar-unreachable"
PROGRESS_TIME = "2"
# The planners the Progress tab offers: those with progress rows. OMPL 1.5's RRTConnect declares no
# progress properties, so it is left out of that experiment.
PROGRESS_PLANNERS = ["OSP", "PDFS", "PRM"]
# Pixels of a plot image with some colour in them: ggplot2's default theme (grey panel, white grid,
# black and grey text) has none, so a plot without curves has (next to) none; one smoothed curve
# with its confidence band covers tens of thousands of pixels.
MIN_CURVE_PIXELS = 2000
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


def rename_clashing_progress_columns(db):
    """Renames the progress table's columns that a runs column shares (NAME to NAME_progress) and
    returns the old names. Planner Arena joins runs to progress with suffix = c("", ".progress") and
    plots the column named like the attribute, so for such a name it plots the run's final value, one
    constant per run, where geom_smooth's gam fails ("NA/NaN/Inf in foreign function call"): all of
    our progress properties (moves, failed moves, marks, motion checks) are run properties too, and
    so are PRM's (best cost, edge count, iterations, milestone count). docs/BENCHMARKS.md gives this
    as the workaround."""
    with sqlite3.connect(db) as con:
        runs = {row[1] for row in con.execute("PRAGMA table_info(runs)")}
        clashing = [row[1] for row in con.execute("PRAGMA table_info(progress)")
                    if row[1] in runs and row[1] not in ("runid", "time")]
        for name in clashing:
            con.execute('ALTER TABLE progress RENAME COLUMN "%s" TO "%s_progress"' % (name, name))
    return clashing


def progress_rows(db, experiment):
    """{planner (without OMPL's "geometric_"): [progress rows, distinct times]} of one experiment."""
    with sqlite3.connect(db) as con:
        rows = con.execute("SELECT plannerConfigs.name, COUNT(*), COUNT(DISTINCT progress.time) FROM progress "
                           "JOIN runs ON progress.runid = runs.id JOIN plannerConfigs ON runs.plannerid = "
                           "plannerConfigs.id JOIN experiments ON runs.experimentid = experiments.id "
                           "WHERE experiments.name = ? GROUP BY plannerConfigs.name", (experiment,)).fetchall()
    return {name.split("_", 1)[-1]: [n, times] for name, n, times in rows}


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


# What a tab shows: the problem selected, the planners offered in its planner selection, whether its
# plot is an image that loaded (Shiny's renderPlot sends a PNG, as a data: URL) and which image it
# is (its URL's length and tail), and whether Shiny is still computing.
TAB_STATE = """(() => {
  const prefix = "%s";
  const planners = Array.from(document.querySelectorAll("#" + prefix + "_planner_select input[type=checkbox]"))
    .filter((i) => i.checked).map((i) => i.value);
  const img = document.querySelector("#" + prefix + "_plot img");
  const error = document.querySelector("#" + prefix + "_plot.shiny-output-error, #" + prefix + "_plot .shiny-output-error");
  const problem = document.getElementById(prefix + "_problem");
  return JSON.stringify({problem: problem ? problem.value : "", planners: planners,
                         plot: !!(img && img.complete && img.naturalWidth > 100),
                         image: img ? img.src.length + ":" + img.src.slice(-24) : "",
                         busy: document.documentElement.classList.contains("shiny-busy") ||
                               !!document.querySelector(".recalculating"),
                         error: error ? error.textContent : "",
                         text: (document.querySelector("#" + prefix + "_plot") || {textContent: ""}).textContent});
})()"""

# Selects a problem in a tab's problem menu (a selectize input, or a plain select).
SELECT_PROBLEM = """(() => {
  const select = document.getElementById("%s_problem");
  if (!select) return false;
  if (select.selectize) select.selectize.setValue("%s");
  else { select.value = "%s"; select.dispatchEvent(new Event("change", {bubbles: true})); }
  return true;
})()"""

# The pixels of a tab's plot image with colour in them (channels more than 40 apart): the curves,
# their confidence bands and their legend; ggplot2's grey theme has none.
COLOURED_PIXELS = """(() => {
  const img = document.querySelector("#%s_plot img");
  if (!img || !img.complete || !img.naturalWidth) return -1;
  const canvas = document.createElement("canvas");
  canvas.width = img.naturalWidth;
  canvas.height = img.naturalHeight;
  const context = canvas.getContext("2d");
  context.drawImage(img, 0, 0);
  const d = context.getImageData(0, 0, canvas.width, canvas.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4)
    if (Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 40) n++;
  return n;
})()"""


def wait_for_tab(browser, prefix, planners, seconds, problem=None, not_image=None):
    """The tab's state once its plot has loaded with the planners offered (and the problem selected,
    and an image other than not_image, or the same one after 10 s: two plots without curves can be
    the same image) and Shiny is idle, or the last state seen after seconds."""
    state = {}
    start = time.time()
    while time.time() < start + seconds:
        state = json.loads(browser.evaluate(TAB_STATE % prefix) or "{}")
        if (state.get("plot") and not state.get("busy") and (problem is None or state.get("problem") == problem)
                and (not_image is None or state.get("image") != not_image or time.time() > start + 10)
                and all(any(p.endswith(name) for p in state["planners"]) for name in planners)):
            return state
        time.sleep(0.5)
    return state


def save_plot(browser, prefix, path):
    """Writes a tab's plot image (a data: URL) to path, for a reader to look at."""
    src = browser.evaluate('(document.querySelector("#%s_plot img") || {src: ""}).src' % prefix) or ""
    if src.startswith("data:image/png;base64,"):
        with open(path, "wb") as f:
            f.write(base64.b64decode(src.split(",", 1)[1]))


START = time.time()


def elapsed():
    """Seconds since the check started, for the reader of its output (R and chromium start slowly)."""
    return "[%.0f s]" % (time.time() - START)


def log_size(path):
    return os.path.getsize(path) if os.path.exists(path) else 0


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
    db = os.path.join(scratch, "arena.db")
    logs = []
    for scene, planners, runs, limit in ((PERF_SCENE, PLANNERS, "2", "2"),
                                         (PROGRESS_SCENE, PROGRESS_PLANNERS, "1", PROGRESS_TIME)):
        logs.append(os.path.join(scratch, scene + ".log"))
        subprocess.run([cli, "benchmark", "--scene", scene, "--planners", ",".join(planners), "--runs", runs,
                        "--time", limit, "--seed", "1", "--log", logs[-1]], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["ompl_benchmark_statistics"] + logs + ["-d", db], check=True, stdout=subprocess.DEVNULL)
    print("Progress columns renamed NAME_progress (their names are runs columns too): " +
          ", ".join(rename_clashing_progress_columns(db)))
    print("%s progress rows of %s: %s" % (elapsed(), PROGRESS_SCENE, json.dumps(progress_rows(db, PROGRESS_SCENE))))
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
        print(elapsed(), "the app serves on port %d" % port)
        browser = Browser(os.path.join(scratch, "profile"))
        browser.open("http://127.0.0.1:%d/" % port)
        failures = []
        perf = wait_for_tab(browser, "perf", PLANNERS, 180)
        print(elapsed(), "Overall performance:", json.dumps(perf))
        if perf.get("problem") != PERF_SCENE:
            failures.append("Overall performance: the problem shown is %r, not %s" % (perf.get("problem"), PERF_SCENE))
        browser.evaluate('document.querySelector("a[data-value=progress]").click()')
        # The Progress tab first draws the database's first problem (panda-shelf, whose sub-second runs
        # give no curves: the baseline); what the app logs after that is for PROGRESS_SCENE.
        first = wait_for_tab(browser, "prog", [], 120)
        baseline = browser.evaluate(COLOURED_PIXELS % "prog")
        print("Progress, %s (baseline): %s coloured pixels" % (first.get("problem"), baseline))
        shiny_log = os.path.join(scratch, "shiny.log")
        time.sleep(1)
        offset = log_size(shiny_log)
        if not browser.evaluate(SELECT_PROBLEM % ("prog", PROGRESS_SCENE, PROGRESS_SCENE)):
            failures.append("Progress: no problem menu")
        prog = wait_for_tab(browser, "prog", PROGRESS_PLANNERS, 120, PROGRESS_SCENE, first.get("image"))
        time.sleep(1)  # R's warnings reach the log after the plot
        coloured = browser.evaluate(COLOURED_PIXELS % "prog")
        save_plot(browser, "prog", os.path.join(scratch, "progress.png"))
        print(elapsed(), "Progress:", json.dumps(prog))
        print("Progress, %s: %s coloured pixels (at least %d wanted)" % (PROGRESS_SCENE, coloured, MIN_CURVE_PIXELS))
        for name, state, planners in (("Overall performance", perf, PLANNERS), ("Progress", prog, PROGRESS_PLANNERS)):
            for p in planners:
                if not any(x.endswith(p) for x in state.get("planners", [])):
                    failures.append("%s: %s not among the planners shown" % (name, p))
            if not state.get("plot"):
                failures.append("%s: no plot drawn (%s)" % (name, state.get("error") or state.get("text", "")))
        if prog.get("problem") != PROGRESS_SCENE:
            failures.append("Progress: the problem shown is %r, not %s" % (prog.get("problem"), PROGRESS_SCENE))
        if not isinstance(coloured, int) or coloured < MIN_CURVE_PIXELS:
            failures.append("Progress: the plot of %s has no curves (%s coloured pixels)" % (PROGRESS_SCENE, coloured))
        # What R said while drawing (ggplot2's warnings, say a smoothing it could not fit): printed, and
        # a failure when it was for PROGRESS_SCENE's plot.
        with open(shiny_log, "rb") as f:
            before, after = f.read(offset).decode(errors="replace"), f.read().decode(errors="replace")
        for text, ours in ((before, False), (after, True)):
            lines = text.splitlines()
            for i, line in enumerate(lines):
                if "Computation failed" in line or line.startswith("Error"):
                    print("shiny.log%s: %s" % (" (%s)" % PROGRESS_SCENE if ours else "", " ".join(lines[i:i + 3])))
                    if ours:
                        failures.append("Progress: the app failed drawing %s's plot: %s" % (PROGRESS_SCENE, line))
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
