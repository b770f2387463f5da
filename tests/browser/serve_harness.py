"""The real `rotlab serve` on a free port, a headless Chromium driven by Selenium, and the
classroom's JSON API, for the browser test and the README screenshots."""
import atexit
import ctypes
import json
import os
import queue
import shutil
import signal
import subprocess
import tempfile
import threading
import time
import urllib.error
import urllib.request

SKIP = 77  # CTest's SKIP_RETURN_CODE of the browser tests
CHROMEDRIVER = "/usr/bin/chromedriver"
PHONE = {"width": 390, "height": 844}


def missing_tools():
    """A sentence naming what the browser tests need and this machine lacks, or ''."""
    missing = []
    if not (shutil.which("chromium") or os.path.exists("/usr/bin/chromium")):
        missing.append("chromium (Debian package chromium)")
    if not os.path.exists(CHROMEDRIVER):
        missing.append(f"{CHROMEDRIVER} (Debian package chromium-driver)")
    try:
        import selenium  # noqa: F401
    except ImportError:
        missing.append("selenium (Debian package python3-selenium)")
    return ", ".join(missing)


def _terminate_with_parent():
    """In the child before exec: SIGTERM when the test's process dies (e.g. killed by CTest's
    timeout), so no server outlives its test."""
    libc = ctypes.CDLL("libc.so.6", use_errno=True)
    PR_SET_PDEATHSIG = 1
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


class Server:
    """`rotlab serve --port 0` with a temporary --db; reads its two printed lines."""

    def __init__(self, rotlab, exercises, title=None):
        self.folder = tempfile.mkdtemp(prefix="rotlab-browser-")
        self.db = os.path.join(self.folder, "class.db")
        command = [rotlab, "serve", "--exercises", exercises, "--db", self.db, "--port", "0"]
        if title:
            command += ["--title", title]
        self.stderr_path = os.path.join(self.folder, "stderr.txt")
        with open(self.stderr_path, "w") as stderr:
            self.process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=stderr, text=True,
                                            preexec_fn=_terminate_with_parent)
        atexit.register(self.stop)
        self.lines = queue.Queue()
        threading.Thread(target=self._read_stdout, daemon=True).start()
        self.student_url = self._line("student: ")
        self.teacher_url = self._line("teacher: ")
        self.base = self.student_url.rstrip("/")
        self.teacher_token = self.teacher_url.split("token=", 1)[1]

    def _line(self, prefix, timeout_s=15.0):
        try:
            line = self.lines.get(timeout=timeout_s)
        except queue.Empty:
            line = None
        if line is None or not line.startswith(prefix):
            self.process.kill()
            self.process.wait()
            with open(self.stderr_path) as stderr:
                raise RuntimeError(f"rotlab serve printed no '{prefix}' line (got {line!r}): {stderr.read()}")
        return line[len(prefix):].strip()

    def _read_stdout(self):
        for line in self.process.stdout:
            self.lines.put(line)
        self.lines.put(None)

    def stop(self):
        """SIGTERM, then the exit code (None if it had to be killed after 10 s). Idempotent."""
        if self.process.returncode is not None:
            return self.process.returncode
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
        try:
            code = self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
            code = None
        shutil.rmtree(self.folder, ignore_errors=True)
        return code

    def api(self, path, body=None, token=None, method=None):
        """One JSON request; returns (status, parsed body or None)."""
        data = json.dumps(body).encode() if body is not None else None
        request = urllib.request.Request(self.base + path, data=data, method=method or ("POST" if data else "GET"))
        if data is not None:
            request.add_header("Content-Type", "application/json")
        if token:
            request.add_header("Authorization", "Bearer " + token)
        try:
            with urllib.request.urlopen(request, timeout=10) as response:
                return response.status, json.loads(response.read() or b"null")
        except urllib.error.HTTPError as err:
            text = err.read()
            return err.code, (json.loads(text) if text else None)

    def text(self, path, token):
        """A GET answered with text (e.g. grades.csv)."""
        request = urllib.request.Request(self.base + path, headers={"Authorization": "Bearer " + token})
        with urllib.request.urlopen(request, timeout=10) as response:
            return response.read().decode("utf-8")

    def join(self, name):
        status, body = self.api("/api/join", {"name": name})
        if status != 201:
            raise RuntimeError(f"join {name!r}: {status} {body}")
        return body["token"]

    def answer(self, token, exercise, answer):
        return self.api("/api/answers", {"exercise": exercise, "answer": answer}, token)


def make_driver(width=1280, height=800):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    options = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
                f"--window-size={width},{height}", "--hide-scrollbars",
                # both pages poll once a second, also in a window that is not in front
                "--disable-background-timer-throttling", "--disable-renderer-backgrounding",
                "--disable-backgrounding-occluded-windows", "--lang=en-GB"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)


def emulate(driver, width, height, scale=1, mobile=False):
    """The current window's viewport as a device's (Chromium's own windows are at least 500 px)."""
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": width, "height": height, "deviceScaleFactor": scale, "mobile": mobile})


def wait_for(driver, condition, what, timeout_s=10.0):
    """Polls condition(driver) until it returns something truthy; raises naming `what`."""
    deadline = time.monotonic() + timeout_s
    last_error = None
    while time.monotonic() < deadline:
        try:
            value = condition(driver)
            if value:
                return value
        except Exception as err:  # an element that is not there yet
            last_error = err
        time.sleep(0.1)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}" + (f" ({last_error})" if last_error else ""))
