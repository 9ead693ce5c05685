"""Test helper: open a page in the operating system's headless Chromium and look at it as a person would.

Drives Chromium over the DevTools protocol on a pipe (``--remote-debugging-pipe``: file descriptors
3 and 4, NUL-terminated JSON), so no driver or Python package is needed.  ``inspect_page`` loads a
file, waits for its media, evaluates a JavaScript expression in it, collects every console message
and uncaught exception, and takes a screenshot.
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--mute-audio", "--hide-scrollbars", "--window-size=1280,1600"]


def chromium_binary() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        found = shutil.which(name)
        if found:
            return found
    raise RuntimeError("headless Chromium is needed for the report test: apt-get install -y chromium "
                       "(.ci/run installs it)")


@dataclass
class PageResult:
    value: Any
    console: list[str] = field(default_factory=list)  # every console message and exception, with its level
    screenshot: bytes = b""


class _Pipe:
    def __init__(self, write_fd: int, read_fd: int):
        self.w, self.r = write_fd, read_fd
        self.buffer = b""
        self.next_id = 0
        self.events: list[dict[str, Any]] = []

    def send(self, method: str, params: dict[str, Any] | None = None, session: str | None = None,
             timeout: float = 60.0) -> dict[str, Any]:
        self.next_id += 1
        message: dict[str, Any] = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.w, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            reply = self._read()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)
        raise TimeoutError(method)

    def wait_event(self, method: str, timeout: float = 60.0) -> None:
        deadline = time.monotonic() + timeout
        if any(e.get("method") == method for e in self.events):
            return
        while time.monotonic() < deadline:
            event = self._read()
            self.events.append(event)
            if event.get("method") == method:
                return
        raise TimeoutError(method)

    def _read(self) -> dict[str, Any]:
        while b"\0" not in self.buffer:
            chunk = os.read(self.r, 1 << 20)
            if not chunk:
                raise RuntimeError("Chromium closed the DevTools pipe")
            self.buffer += chunk
        raw, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(raw)


def inspect_page(path: Path, expression: str, wait_expression: str = "true") -> PageResult:
    """Load ``path``; once ``wait_expression`` holds (or 20 s passed) evaluate ``expression``."""
    to_chrome_r, to_chrome_w = os.pipe()
    from_chrome_r, from_chrome_w = os.pipe()
    profile = tempfile.mkdtemp(prefix="tmp-idan-chromium-")

    def child_fds() -> None:  # Chromium reads commands on fd 3 and writes replies on fd 4
        # via fresh copies: a pipe end may itself be fd 3 or 4, and dup2 onto itself keeps close-on-exec
        read_end, write_end = os.dup(to_chrome_r), os.dup(from_chrome_w)
        os.dup2(read_end, 3)
        os.dup2(write_end, 4)

    proc = subprocess.Popen([chromium_binary(), *FLAGS, "--remote-debugging-pipe", f"--user-data-dir={profile}",
                             "about:blank"], preexec_fn=child_fds, close_fds=False,  # fds 3, 4 made in child_fds
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(to_chrome_r)
    os.close(from_chrome_w)
    pipe = _Pipe(to_chrome_w, from_chrome_r)
    try:
        target = pipe.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = pipe.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            pipe.send(f"{domain}.enable", session=session)
        pipe.send("Page.navigate", {"url": Path(path).resolve().as_uri()}, session=session)
        pipe.wait_event("Page.loadEventFired")
        wait = f"new Promise(r => {{ const t0 = Date.now(); (function poll() {{ if (({wait_expression}) || " \
               f"Date.now() - t0 > 20000) r(true); else setTimeout(poll, 100); }})(); }})"
        pipe.send("Runtime.evaluate", {"expression": wait, "awaitPromise": True}, session=session)
        value = pipe.send("Runtime.evaluate", {"expression": f"JSON.stringify({expression})", "returnByValue": True},
                          session=session)["result"]["value"]
        shot = pipe.send("Page.captureScreenshot", {"format": "png"}, session=session)["data"]
        console = []
        for e in pipe.events:
            method, params = e.get("method"), e.get("params", {})
            if method == "Runtime.consoleAPICalled":
                console.append(f"{params['type']}: " + " ".join(str(a.get('value', a.get('description'))) for a in params["args"]))
            elif method == "Runtime.exceptionThrown":
                console.append(f"exception: {params['exceptionDetails'].get('text')}")
            elif method == "Log.entryAdded":
                console.append(f"{params['entry']['level']}: {params['entry']['text']}")
        pipe.send("Browser.close")
        return PageResult(json.loads(value), console, base64.b64decode(shot))
    finally:
        os.close(to_chrome_w)
        os.close(from_chrome_r)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        shutil.rmtree(profile, ignore_errors=True)
