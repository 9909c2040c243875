#!/usr/bin/python3
"""The 3D replay page and the live dashboard in a real browser: headless Chromium (software
WebGL: ANGLE on SwiftShader) driven through chromedriver's W3C WebDriver protocol, standard
library only (Pillow reads the screenshots).

  1. scripts/replay.py on a 3 s `eros eval --trace`, served from a temporary folder: the page
     draws (window.erosReplay.ready), frame 0 and frame 2/3 of the way through are not blank,
     the robot stands out from the ground and sky at the middle of the view (the camera
     follows the torso), the two frames differ, no errors on the page or SEVERE console
     messages.
  2. scripts/dashboard.py following an events file that grows: the first generations of a
     real 6-generation evolution, then the rest. window.erosDashboard shows the generations
     written, then the larger count, then the current best's replay; no errors, no SEVERE
     console messages.

    /usr/bin/python3 tests/scripts/browser_check.py EROS [--screenshots DIR]   (CTest: browser_check)

--screenshots DIR keeps the PNGs (replay_start.png, replay_later.png, dashboard.png). Prints
what it checked and "browser_check: ok", or exits 1 naming what failed; exits 77 (CTest:
skipped) without chromium, chromedriver or Pillow. Everything it starts (chromedriver and
its browser, the servers) is stopped and its temporary files removed, also on failure;
the whole check stops after DEADLINE_S.
"""
import argparse
import base64
import functools
import http.server
import importlib.util
import io
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request

ROOT = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..")
SCRIPTS = os.path.join(ROOT, "scripts")
SKIP = 77
DEADLINE_S = 240          # the whole check (CTest's TIMEOUT is above it)
REQUEST_S = 60            # one WebDriver request
CHROMIUM = "/usr/bin/chromium"
WINDOW = (1200, 800)
DASHBOARD_HEIGHT = 1300   # the dashboard's window: its first panel whole, the 3D view too
# Headless Chromium with WebGL and no GPU: ANGLE on SwiftShader, software Vulkan. Without
# --enable-unsafe-swiftshader, Chromium 1xx still falls back to it but warns that the
# fallback is deprecated (and a later Chromium will refuse WebGL). --no-sandbox: Chromium's
# sandbox does not start as root or in most containers.
CHROMIUM_ARGS = ["--headless=new", "--no-sandbox", f"--window-size={WINDOW[0]},{WINDOW[1]}",
                 "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-dev-shm-usage", "--no-first-run", "--no-default-browser-check", "--disable-extensions",
                 "--disable-background-networking", "--mute-audio", "--hide-scrollbars", "--force-device-scale-factor=1"]
# SEVERE console messages that are no fault of the pages, each (what, test of the message):
# the browser asks every server for /favicon.ico, and a server without one answers 404.
# Every other SEVERE message fails the check; note that the browser logs every answer it
# fetches that is not 2xx/3xx as SEVERE (a network error), even one the page expects.
IGNORED_CONSOLE = [
    ("a missing /favicon.ico", lambda m: "/favicon.ico" in m),
]


def ignorable(entry):
    """What an ignorable console message is (IGNORED_CONSOLE), or None."""
    message = str(entry.get("message", ""))
    if entry.get("source", "network") != "network":
        return None
    return next((what for what, test in IGNORED_CONSOLE if test(message)), None)


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def say(message):
    print(f"browser_check: {message}", flush=True)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(condition, seconds, what, poll_s=0.1):
    """Polls condition() until it returns a true value (returned); Failure after `seconds`."""
    deadline = time.monotonic() + seconds
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise Failure(f"timed out after {seconds} s waiting for {what}")
        time.sleep(poll_s)


def run(command, what, timeout=120):
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        raise Failure(f"{what} took over {timeout} s: {' '.join(command)}") from None
    check(done.returncode == 0, f"{what} failed (exit {done.returncode}): {' '.join(command)}\n{done.stderr[-2000:]}")
    return done


class Processes:
    """The processes the check starts, each in its own process group, so that stopping one
    stops what it started (chromedriver's browser)."""

    def __init__(self):
        self.started = []

    def start(self, command, log_path, env=None):
        log = open(log_path, "wb")
        try:
            process = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT,
                                       env=env, start_new_session=True)
        finally:
            log.close()
        self.started.append(process)
        return process

    def stop(self, process, grace_s=5):
        if process.poll() is None:
            try:
                os.killpg(process.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                process.wait(timeout=grace_s)
            except subprocess.TimeoutExpired:
                pass
        try:  # what is left of its group (the browser's helpers), at once
            os.killpg(process.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        try:
            process.wait(timeout=grace_s)
        except subprocess.TimeoutExpired:
            pass

    def stop_all(self):
        for process in reversed(self.started):
            self.stop(process)


def tail(path, characters=2000):
    try:
        with open(path, errors="replace") as f:
            return f.read()[-characters:]
    except OSError:
        return ""


# --- a static server for the replay page ------------------------------------------------------

class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass

    def do_GET(self):
        if self.path.split("?")[0] == "/favicon.ico":
            self.send_response(204)
            self.end_headers()
            return
        super().do_GET()


class StaticServer:
    def __init__(self, folder):
        handler = functools.partial(QuietHandler, directory=folder)
        self.server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.server.daemon_threads = True
        self.port = self.server.server_address[1]
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)
        self.thread.start()

    def close(self):
        self.server.shutdown()
        self.server.server_close()
        self.thread.join(timeout=5)


# --- WebDriver ---------------------------------------------------------------------------------

class WebDriverError(Failure):
    def __init__(self, what, error, message):
        self.error = error
        super().__init__(f"WebDriver {what}: {error}: {message}")


class Browser:
    """One chromedriver and one headless Chromium session, over the W3C WebDriver protocol."""

    def __init__(self, processes, chromedriver, tmp):
        self.processes, self.session, self.console = processes, None, []
        self.log_path = os.path.join(tmp, "chromedriver.log")
        port = free_port()
        # The browser's profile and scratch files go to the check's temporary folder.
        env = dict(os.environ, TMPDIR=tmp)
        self.process = processes.start([chromedriver, f"--port={port}", "--allowed-ips=127.0.0.1"],
                                       self.log_path, env)
        self.base = f"http://127.0.0.1:{port}"

        def ready():
            if self.process.poll() is not None:
                raise Failure(f"chromedriver exited {self.process.returncode}: {tail(self.log_path)}")
            try:
                return self.request("GET", "/status", timeout=2).get("ready")
            except (OSError, Failure):
                return False

        wait_for(ready, 20, "chromedriver to be ready")
        capabilities = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": CHROMIUM, "args": CHROMIUM_ARGS},
            "goog:loggingPrefs": {"browser": "ALL"},
            "timeouts": {"pageLoad": 30000, "script": 30000, "implicit": 0},
            "unhandledPromptBehavior": "dismiss"}}}
        answer = self.request("POST", "/session", capabilities)
        self.session = answer["sessionId"]
        self.version = answer.get("capabilities", {}).get("browserVersion", "?")

    def request(self, method, path, body=None, timeout=REQUEST_S):
        data = json.dumps(body).encode() if body is not None else None
        request = urllib.request.Request(self.base + path, data=data, method=method,
                                         headers={"Content-Type": "application/json; charset=utf-8"})
        try:
            with urllib.request.urlopen(request, timeout=timeout) as response:
                answer = json.load(response)
        except urllib.error.HTTPError as e:
            try:
                answer = json.load(e)
            except ValueError:
                raise Failure(f"WebDriver {method} {path}: HTTP {e.code}") from None
            value = answer.get("value") if isinstance(answer, dict) else None
            if isinstance(value, dict) and "error" in value:
                raise WebDriverError(f"{method} {path}", value["error"], str(value.get("message", ""))[:1500]) from None
            raise Failure(f"WebDriver {method} {path}: HTTP {e.code}: {str(answer)[:500]}") from None
        return answer.get("value")

    def command(self, method, path, body=None, timeout=REQUEST_S):
        return self.request(method, f"/session/{self.session}{path}", body, timeout)

    def go(self, url):
        self.command("POST", "/url", {"url": url})

    def js(self, script, *args):
        return self.command("POST", "/execute/sync", {"script": script, "args": list(args)})

    def screenshot(self):
        return base64.b64decode(self.command("GET", "/screenshot"))

    def logs(self):
        """The browser's console messages since the last call (kept in self.console too)."""
        try:
            entries = self.command("POST", "/se/log", {"type": "browser"})
        except WebDriverError as e:
            if e.error != "unknown command":
                raise
            entries = self.command("POST", "/log", {"type": "browser"})  # the pre-W3C endpoint
        self.console.extend(entries or [])
        return entries or []

    def severe(self, since=0):
        return [e for e in self.console[since:] if e.get("level") == "SEVERE" and not ignorable(e)]

    def close(self):
        if self.session is not None:
            try:
                self.request("DELETE", f"/session/{self.session}", timeout=15)
            except (OSError, Failure):
                pass
            self.session = None
        self.processes.stop(self.process)


# --- pictures ----------------------------------------------------------------------------------

def image(png):
    from PIL import Image
    return Image.open(io.BytesIO(png)).convert("RGB")


def picture_stats(picture):
    """(distinct colours, mean standard deviation of the channels)."""
    from PIL import ImageStat
    colours = picture.getcolors(maxcolors=picture.size[0] * picture.size[1])  # (not 2**24: slow)
    return len(colours), sum(ImageStat.Stat(picture).stddev) / 3


def changed_pixels(a, b, threshold=24):
    """The fraction of pixels that differ by more than threshold in some channel."""
    from PIL import ImageChops
    if a.size != b.size:
        return 1.0
    difference = ImageChops.difference(a, b).convert("L").point(lambda v: 255 if v > threshold // 3 else 0)
    histogram = difference.histogram()
    return histogram[255] / (a.size[0] * a.size[1])


def figure_fraction(picture):
    """The fraction of the middle of the picture (the middle 12 % of its width, 25-80 % of its
    height) that is unlike the background of its row (the median of the row's outer 8 % on
    both sides): where the follow camera keeps the robot."""
    w, h = picture.size
    pixels = picture.load()
    edge = max(1, int(w * 0.08))
    x0, x1 = int(w * 0.44), int(w * 0.56)
    unlike = total = 0
    for y in range(int(h * 0.25), int(h * 0.80), 2):
        row_edges = [pixels[x, y] for x in list(range(edge)) + list(range(w - edge, w))]
        background = tuple(sorted(p[c] for p in row_edges)[len(row_edges) // 2] for c in range(3))
        for x in range(x0, x1, 2):
            p = pixels[x, y]
            total += 1
            if sum(abs(p[c] - background[c]) for c in range(3)) > 60:
                unlike += 1
    return unlike / max(1, total)


def canvas_png(browser):
    """The pixels of the page's largest WebGL canvas (the viewer draws with
    preserveDrawingBuffer, so they are there to read), PNG: the 3D view without the page's
    text around and over it."""
    url = browser.js("""
        const canvases = Array.from(document.querySelectorAll('canvas')).filter((c) => {
          try { return !!(c.getContext('webgl') || c.getContext('experimental-webgl')); } catch (e) { return false; }
        });
        if (!canvases.length) return null;
        canvases.sort((a, b) => b.width * b.height - a.width * a.height);
        canvases[0].scrollIntoView({block: 'center'});
        return canvases[0].toDataURL('image/png');""")
    check(isinstance(url, str) and url.startswith("data:image/png;base64,"), "no WebGL canvas on the page")
    return base64.b64decode(url.split(",", 1)[1])


def keep(png, name, folder):
    if folder:
        with open(os.path.join(folder, name), "wb") as f:
            f.write(png)


# --- the checks --------------------------------------------------------------------------------

def check_replay(browser, eros, tmp, shots, blank):
    site = os.path.join(tmp, "site")
    os.makedirs(site)
    trace = os.path.join(tmp, "walk.trace")
    run([eros, "eval", "--seconds", "3", "--trace", trace], "eros eval --trace")
    run([sys.executable, os.path.join(SCRIPTS, "replay.py"), trace, "--out", os.path.join(site, "walk.html")],
        "replay.py")
    server = StaticServer(site)
    try:
        start = len(browser.console)
        browser.go(f"http://127.0.0.1:{server.port}/walk.html")
        hook = "return window.erosReplay ? {ready: window.erosReplay.ready === true, frames: window.erosReplay.frames, " \
               "errors: window.erosReplay.errors} : null"
        state = wait_for(lambda: (lambda s: s if s and (s["ready"] or s["errors"]) else None)(browser.js(hook)),
                         30, "window.erosReplay.ready")
        check(not state["errors"], f"replay page errors: {state['errors']}")
        frames = state["frames"]
        check(isinstance(frames, int) and frames > 10, f"erosReplay.frames is {frames!r}")
        browser.js("window.erosReplay.pause();")
        check(browser.js("return window.erosReplay.playing;") is False, "erosReplay.pause() did not stop it")
        pictures = {}
        for name, index in (("start", 0), ("later", frames * 2 // 3)):
            browser.js("window.erosReplay.seek(arguments[0]);", index)
            now = browser.js("return window.erosReplay.frame;")
            check(now == index, f"seek({index}) left erosReplay.frame at {now!r}")
            png = browser.screenshot()
            keep(png, f"replay_{name}.png", shots)
            canvas = image(canvas_png(browser))
            shot = image(png)
            colours, spread = picture_stats(canvas)
            figure = figure_fraction(canvas)
            say(f"replay frame {index}/{frames}: canvas {canvas.size[0]}x{canvas.size[1]}, {colours} colours, "
                f"pixel spread {spread:.1f} (blank page: {blank[0]} colours, {blank[1]:.1f}); "
                f"{figure:.0%} of the middle unlike the background")
            check(colours > blank[0] + 100 and spread > blank[1] + 10,
                  f"the replay's frame {index} is blank or nearly: {colours} colours, spread {spread:.1f}")
            check(figure > 0.10, f"frame {index}: no robot in the middle of the view ({figure:.0%} unlike the "
                                 "background)")
            check(picture_stats(shot)[0] > blank[0] + 100, f"the screenshot at frame {index} is blank")
            pictures[name] = canvas
        moved = changed_pixels(pictures["start"], pictures["later"])
        say(f"replay: {moved:.1%} of the canvas changed between frame 0 and frame {frames * 2 // 3}")
        check(moved > 0.01, f"frames 0 and {frames * 2 // 3} look the same ({moved:.2%} of the pixels changed)")
        later = frames * 2 // 3
        play = browser.js("window.erosReplay.play(); return window.erosReplay.playing;")
        check(play is True, "erosReplay.play() did not start it")
        wait_for(lambda: browser.js("return window.erosReplay.frame;") != later, 15, "play() to move to another frame")
        browser.js("window.erosReplay.pause();")
        errors = browser.js("return window.erosReplay.errors;")
        check(errors == [], f"replay page errors: {errors}")
        browser.logs()
        severe = browser.severe(start)
        check(not severe, f"SEVERE console messages on the replay page: {severe}")
    finally:
        server.close()
    return frames


def check_replay_fall(browser, eros, tmp):
    """A walk that falls (the paper's gait on ±1 cm bumps): the replay's fall button is shown
    and jumps to the onset the result gives."""
    site = os.path.join(tmp, "fall_site")
    os.makedirs(site)
    trace = os.path.join(tmp, "fall.trace")
    settings = json.dumps({"terrain": {"roughness_m": 0.01, "seed": 90001}})
    run([eros, "eval", "--seconds", "6", "--settings", settings, "--trace", trace], "eros eval --trace (a fall)")
    result = json.loads(open(trace, encoding="utf-8").read().strip().splitlines()[-1])
    check(result.get("fell") is True and result.get("fall"), "the rough-ground walk for the fall check did not fall")
    onset = result["fall"]["onset_s"]
    run([sys.executable, os.path.join(SCRIPTS, "replay.py"), trace, "--out", os.path.join(site, "fall.html")],
        "replay.py (a fall)")
    server = StaticServer(site)
    try:
        browser.go(f"http://127.0.0.1:{server.port}/fall.html")
        wait_for(lambda: browser.js("return window.erosReplay && window.erosReplay.ready === true;"), 30,
                 "the fall replay's erosReplay.ready")
        hidden = browser.js("return document.querySelector('.er-fall').hidden;")
        check(hidden is False, "the replay of a fall shows no fall button")
        browser.js("document.querySelector('.er-fall').click();")
        shown_s = browser.js("return window.erosReplay.data.frames.t[window.erosReplay.frame];")
        say(f"replay: the fall button showed t = {shown_s:.3f} s, the fall's onset is {onset:.3f} s")
        check(abs(shown_s - onset) <= 0.021, f"the fall button showed t = {shown_s} s, not the onset {onset} s")
        check(browser.js("return window.erosReplay.playing;") is False, "the fall button left the replay playing")
    finally:
        server.close()


def generation_lines(path):
    """Each line of the events file, with the generation its `generation` event closes for
    run 0 (None for every other line)."""
    out = []
    with open(path) as f:
        for line in f:
            event = json.loads(line)
            closes = event.get("event") == "generation" and event.get("run_id") == 0
            out.append((line, event.get("generation") if closes else None))
    return out


def check_dashboard(browser, processes, eros, tmp, shots):
    full = os.path.join(tmp, "full.jsonl")
    run([eros, "evolve", "--seed", "3", "--generations", "6", "--population", "8", "--offspring", "2",
         "--threads", "2", "--out", full, "--overwrite", "--quiet"], "eros evolve")
    lines = generation_lines(full)
    cut = max(i for i, (_, g) in enumerate(lines) if g == 2) + 1  # up to generation 2's line
    followed = os.path.join(tmp, "followed.jsonl")
    with open(followed, "w") as f:
        f.writelines(line for line, _ in lines[:cut])
    # The dashboard's `generations`: the generation records it has read (0, 1, 2: three).
    first = sum(1 for _, g in lines[:cut] if g is not None)
    last = sum(1 for _, g in lines if g is not None)
    port = free_port()
    log = os.path.join(tmp, "dashboard.log")
    server = processes.start([sys.executable, os.path.join(SCRIPTS, "dashboard.py"), followed, "--port", str(port),
                              "--eros", eros], log)
    url = f"http://127.0.0.1:{port}/"

    def listening():
        if server.poll() is not None:
            raise Failure(f"dashboard.py exited {server.returncode}: {tail(log)}")
        try:
            with urllib.request.urlopen(url, timeout=2) as response:
                return response.status == 200
        except OSError:
            return False

    try:
        wait_for(listening, 30, f"dashboard.py to answer on {url}")
        start = len(browser.console)
        browser.command("POST", "/window/rect", {"width": WINDOW[0], "height": DASHBOARD_HEIGHT})
        browser.go(url)
        hook = "const d = window.erosDashboard; return d ? {runs: d.runs, updates: d.updates, errors: d.errors} : null"

        def shows(generations):
            def test():
                state = browser.js(hook)
                if state and state.get("errors"):
                    raise Failure(f"dashboard errors: {state['errors']}")
                runs = state and state.get("runs")
                return state if runs and runs[0].get("generations") == generations else None
            return test

        try:
            state = wait_for(shows(first), 30, f"erosDashboard.runs[0].generations == {first}", poll_s=0.25)
        except Failure:
            raise Failure(f"the dashboard does not show {first} generations: {browser.js(hook)}") from None
        say(f"dashboard: {first} generations shown after {state['updates']} polls")
        with open(followed, "a") as f:
            f.writelines(line for line, _ in lines[cut:])
        try:
            state = wait_for(shows(last), 30, f"erosDashboard.runs[0].generations == {last}", poll_s=0.25)
        except Failure:
            raise Failure(f"the dashboard did not follow the file to {last} generations: {browser.js(hook)}") from None
        say(f"dashboard: followed the appended lines to {last} generations (poll {state['updates']})")
        try:
            state = wait_for(lambda: (lambda s: s if s and s["runs"] and s["runs"][0].get("replay_ready") else None)(
                browser.js(hook)), 60, "erosDashboard.runs[0].replay_ready", poll_s=0.25)
        except Failure:
            raise Failure(f"the best's replay did not come: {browser.js(hook)}; dashboard.py: {tail(log)}") from None
        run0 = state["runs"][0]
        check(os.path.basename(str(run0.get("file"))) == "followed.jsonl" and run0.get("run_id") == 0,
              f"runs[0] is {run0}")
        best = run0.get("best_total")
        check(isinstance(best, (int, float)) and 0 < best < 10, f"runs[0].best_total is {best!r}")
        time.sleep(0.5)  # the replay's first frames drawn
        view = image(canvas_png(browser))  # (and scrolled into the window)
        png = browser.screenshot()
        keep(png, "dashboard.png", shots)
        colours, spread = picture_stats(image(png))
        view_colours, view_spread = picture_stats(view)
        figure = figure_fraction(view)
        say(f"dashboard: best total {best:.4f}, replay ready; screenshot {colours} colours, spread {spread:.1f}; "
            f"its 3D view {view.size[0]}x{view.size[1]}, {view_colours} colours, spread {view_spread:.1f}, "
            f"{figure:.0%} of the middle unlike the background")
        check(colours > 300, f"the dashboard's screenshot is nearly blank ({colours} colours)")
        check(view_colours > 100 and view_spread > 10 and figure > 0.05,
              f"the dashboard's 3D view is blank or shows no robot ({view_colours} colours, spread {view_spread:.1f}, "
              f"{figure:.0%} of the middle unlike the background)")
        errors = browser.js("return window.erosDashboard.errors;")
        check(errors == [], f"dashboard errors: {errors}")
        browser.go("about:blank")  # before the server stops: the page's next poll would fail
        browser.logs()
        severe = browser.severe(start)
        check(not severe, f"SEVERE console messages on the dashboard: {severe}")
        check(server.poll() is None, f"dashboard.py exited {server.returncode}: {tail(log)}")
    except Failure as e:
        raise Failure(f"{e}\ndashboard.py's output: {tail(log, 1500)}") from None
    finally:
        processes.stop(server)
    return first, last


def on_deadline(signum, frame):
    raise Failure(f"the check took over {DEADLINE_S} s (its deadline)")


def on_terminate(signum, frame):
    raise Failure(f"stopped by signal {signum}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("eros", help="the eros binary")
    parser.add_argument("--screenshots", metavar="DIR", help="keep the screenshots (PNG) in DIR")
    a = parser.parse_args()
    eros = os.path.abspath(a.eros)
    if not (os.path.isfile(eros) and os.access(eros, os.X_OK)):
        sys.exit(f"browser_check: {a.eros}: no eros binary")
    chromedriver = shutil.which("chromedriver")
    if not os.access(CHROMIUM, os.X_OK) or chromedriver is None:
        print(f"browser_check: skipped: needs {CHROMIUM} and chromedriver (Debian: apt-get install chromium "
              "chromium-driver)")
        sys.exit(SKIP)
    if importlib.util.find_spec("PIL") is None:
        print("browser_check: skipped: needs Pillow to read the screenshots (Debian: apt-get install python3-pil)")
        sys.exit(SKIP)
    for script in ("replay.py", "dashboard.py"):
        check_file = os.path.join(SCRIPTS, script)
        if not os.path.isfile(check_file):
            sys.exit(f"browser_check: {check_file}: missing")
    shots = os.path.abspath(a.screenshots) if a.screenshots else None
    if shots:
        os.makedirs(shots, exist_ok=True)

    began = time.monotonic()
    processes = Processes()
    browser = None
    signal.signal(signal.SIGALRM, on_deadline)
    signal.signal(signal.SIGTERM, on_terminate)
    signal.alarm(DEADLINE_S)
    tmp = tempfile.mkdtemp(prefix="browser_check.")
    try:
        browser = Browser(processes, chromedriver, tmp)
        say(f"Chromium {browser.version}, headless, {' '.join(CHROMIUM_ARGS[3:6])}")
        renderer = browser.js("""
            const gl = document.createElement('canvas').getContext('webgl');
            if (!gl) return null;
            const info = gl.getExtension('WEBGL_debug_renderer_info');
            return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);""")
        check(renderer, "no WebGL in the headless browser")
        say(f"WebGL: {renderer}")
        browser.go("data:text/html,<html><body></body></html>")
        blank = picture_stats(image(browser.screenshot()))
        frames = check_replay(browser, eros, tmp, shots, blank)
        check_replay_fall(browser, eros, tmp)
        first, last = check_dashboard(browser, processes, eros, tmp, shots)
        browser.logs()
        levels, ignored = {}, {}
        for entry in browser.console:
            what = ignorable(entry) if entry.get("level") == "SEVERE" else None
            if what:
                ignored[what] = ignored.get(what, 0) + 1
            else:
                levels[entry.get("level")] = levels.get(entry.get("level"), 0) + 1
            if entry.get("level") == "WARNING":
                say(f"console warning: {str(entry.get('message'))[:200]}")
        say(f"console: {', '.join(f'{n} {level}' for level, n in sorted(levels.items())) or 'no messages'}; "
            "no SEVERE" + "".join(f"; ignored {n} SEVERE about {what}" for what, n in sorted(ignored.items())))
        say(f"checked the replay ({frames} frames) and the dashboard ({first} -> {last} generations) "
            f"in {time.monotonic() - began:.1f} s" + (f"; screenshots in {shots}" if shots else ""))
    except Failure as e:
        signal.alarm(0)
        if browser is not None and browser.session is not None:
            try:
                browser.logs()
            except (OSError, Failure):
                pass
            for entry in browser.console[-20:]:
                print(f"browser_check: console {entry.get('level')}: {str(entry.get('message'))[:300]}",
                      file=sys.stderr)
        print(f"browser_check: FAILED: {e}", file=sys.stderr)
        if browser is not None:
            print(f"browser_check: chromedriver's log ends: {tail(browser.log_path, 800)}", file=sys.stderr)
        code = 1
    else:
        code = 0
    finally:
        signal.alarm(0)
        try:
            if browser is not None:
                browser.close()
        finally:
            processes.stop_all()
            shutil.rmtree(tmp, ignore_errors=True)
    if code == 0:
        print("browser_check: ok")
    sys.exit(code)


if __name__ == "__main__":
    main()
