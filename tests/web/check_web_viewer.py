#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The browser viewer (web/) end to end: compiles the office sample, simulates its walk, replays
it natively (floor-localize replay --seed S --json), serves web/ with the WebAssembly runtime, the
bundle and the log from a local port, opens the page in headless Chromium (DevTools protocol),
waits for the replay in the Web Worker and a route, and checks that the page's error figures equal
the native ones. Saves a screenshot of the page. Prints SKIPPED when the WebAssembly module was not
built (no Emscripten) or Chromium is missing.

Standard library only: a small DevTools-protocol client over a WebSocket."""

import argparse
import base64
import csv
import functools
import http.server
import json
import os
import re
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request


def skip(reason):
    print(f"SKIPPED: {reason}")
    sys.exit(0)


def fail(message):
    print(f"FAILED: {message}", file=sys.stderr)
    sys.exit(1)


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        fail(f"{' '.join(command)}: exit {result.returncode}\n{result.stdout}\n{result.stderr}")
    return result.stdout


class DevTools:
    """A WebSocket client (RFC 6455, text frames, client-masked) speaking the DevTools protocol."""

    def __init__(self, ws_url):
        match = re.match(r"ws://([^:/]+):(\d+)(/.*)", ws_url)
        self.sock = socket.create_connection((match.group(1), int(match.group(2))), timeout=30)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {match.group(3)} HTTP/1.1\r\nHost: {match.group(1)}:{match.group(2)}\r\n"
                           f"Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                           "Sec-WebSocket-Version: 13\r\n\r\n").encode())
        response = b""
        while b"\r\n\r\n" not in response:
            chunk = self.sock.recv(4096)
            if not chunk:
                fail("DevTools: the WebSocket handshake was cut off")
            response += chunk
        if b" 101 " not in response.split(b"\r\n", 1)[0]:
            fail(f"DevTools: WebSocket handshake refused: {response[:200]!r}")
        self.buffer = response.split(b"\r\n\r\n", 1)[1]
        self.next_id = 0

    def _read(self, n):
        while len(self.buffer) < n:
            chunk = self.sock.recv(1 << 16)
            if not chunk:
                fail("DevTools: the connection closed")
            self.buffer += chunk
        data, self.buffer = self.buffer[:n], self.buffer[n:]
        return data

    def _send(self, text):
        payload = text.encode()
        header = bytes([0x81])
        n = len(payload)
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 1 << 16:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        self.sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload)))

    def _receive(self):
        message = b""
        while True:
            first, second = self._read(2)
            n = second & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            data = self._read(n)
            opcode = first & 0x0F
            if opcode in (0x1, 0x2, 0x0):
                message += data
                if first & 0x80:
                    return json.loads(message)
            elif opcode == 0x8:
                fail("DevTools: the browser closed the connection")

    def call(self, method, **params):
        self.next_id += 1
        self._send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            reply = self._receive()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    fail(f"DevTools {method}: {reply['error']}")
                return reply.get("result", {})

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        return result.get("result", {}).get("value")


def serve(directory):
    handler = functools.partial(QuietHandler, directory=directory)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)  # port 0: a free one
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, ".wasm": "application/wasm",
                      ".js": "text/javascript"}

    def log_message(self, format, *args):
        pass


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--wasm-dir", required=True, help="where floor_web.js and floor_web.wasm are")
    parser.add_argument("--mapcompiler", required=True)
    parser.add_argument("--floor-localize", required=True)
    parser.add_argument("--chromium", default="")
    parser.add_argument("--out-dir", required=True)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=240.0)
    args = parser.parse_args()

    module = [os.path.join(args.wasm_dir, f) for f in ("floor_web.js", "floor_web.wasm")]
    if not all(os.path.exists(f) for f in module):
        skip(f"no WebAssembly runtime at {args.wasm_dir} (Emscripten's emcmake was not found at configure time; "
             "scripts/install-deps.sh installs Debian's emscripten)")
    chromium = args.chromium if args.chromium and not args.chromium.endswith("NOTFOUND") else None
    chromium = chromium or shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium or not os.path.exists(chromium):
        skip("no chromium to open the viewer in (scripts/install-deps.sh installs Debian's chromium)")

    out = args.out_dir
    shutil.rmtree(out, ignore_errors=True)
    site = os.path.join(out, "site")
    os.makedirs(site)
    for name in ("index.html", "viewer.js", "replay_worker.js"):
        shutil.copy(os.path.join(args.source_dir, "web", name), site)
    for f in module:
        shutil.copy(f, site)

    # The office sample and its simulated walk (the same as runtime.floor_localize_simulate's).
    bundle = os.path.join(site, "office.floorbundle")
    log = os.path.join(site, "walk.log")
    run([args.mapcompiler, "build", os.path.join(args.source_dir, "samples/office/office.floorplan.json"), "-o", bundle,
         "--no-timings"])
    run([args.floor_localize, "simulate", "--bundle", bundle, "--waypoints",
         os.path.join(args.source_dir, "tests/runtime/simulation/office.waypoints"), "--seed", "3", "-o", log])
    started = time.monotonic()
    native_csv = os.path.join(out, "native_track.csv")
    native = json.loads(run([args.floor_localize, "replay", "--bundle", bundle, "--log", log, "--seed", str(args.seed),
                             "--json", "-o", native_csv]))
    with open(native_csv) as f:
        rows = list(csv.DictReader(f))
    native_track = [(int(r["t_ms"]), float(r["x"]), float(r["y"]), int(r["floor"])) for r in rows]
    native_seconds = time.monotonic() - started

    server = serve(site)
    port = server.server_address[1]
    profile = tempfile.mkdtemp(prefix="chromium-", dir=out)
    browser = subprocess.Popen([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                f"--user-data-dir={profile}", "--remote-debugging-port=0", "--window-size=1400,900",
                                "about:blank"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        ws_browser = None
        deadline = time.monotonic() + 60
        while ws_browser is None and time.monotonic() < deadline:
            line = browser.stderr.readline()
            if not line and browser.poll() is not None:
                fail(f"{chromium} exited with {browser.returncode} before it listened for DevTools")
            match = re.search(r"DevTools listening on (ws://\S+)", line)
            if match:
                ws_browser = match.group(1)
        if ws_browser is None:
            fail(f"{chromium} did not say where DevTools listen within 60 s")
        # Keep reading the browser's stderr so that it never blocks on a full pipe.
        threading.Thread(target=lambda: [None for _ in browser.stderr], daemon=True).start()
        debug_port = re.match(r"ws://[^:]+:(\d+)/", ws_browser).group(1)
        with urllib.request.urlopen(f"http://127.0.0.1:{debug_port}/json/list", timeout=30) as response:
            page = next(t for t in json.load(response) if t.get("type") == "page")
        tools = DevTools(page["webSocketDebuggerUrl"])
        tools.call("Emulation.setDeviceMetricsOverride", width=1400, height=900, deviceScaleFactor=1, mobile=False)
        # A route from the main entrance's corridor on the ground floor to the far end of the first
        # floor's corridor (stairs or elevator), drawn once the replay is done.
        url = (f"http://127.0.0.1:{port}/index.html?bundle=office.floorbundle&log=walk.log&seed={args.seed}"
               f"&particles=5000&route=2,7.5,0,27,7.5,1")
        tools.call("Page.navigate", url=url)
        started = time.monotonic()
        state = None
        while time.monotonic() - started < args.timeout:
            state = tools.evaluate("document.body && document.body.dataset.state")
            if state in ("done", "error"):
                break
            time.sleep(0.5)
        web_seconds = time.monotonic() - started
        status = tools.evaluate("document.getElementById('status').textContent")
        if state != "done":
            fail(f"the page did not finish within {args.timeout:.0f} s (state {state!r}): {status}")
        page_figures = json.loads(tools.evaluate("document.getElementById('result').textContent"))
        route_text = tools.evaluate("document.getElementById('route').textContent")
        web_track = [tuple(u) for u in json.loads(tools.evaluate(
            "JSON.stringify(state.updates.map((u) => [u.estimate.t_ms, u.estimate.x, u.estimate.y, u.estimate.floor]))"))]
        shot = tools.call("Page.captureScreenshot", format="png")
        screenshot = os.path.join(out, "web_viewer.png")
        with open(screenshot, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
    finally:
        browser.terminate()
        try:
            browser.wait(timeout=20)
        except subprocess.TimeoutExpired:
            browser.kill()
        server.shutdown()

    print(f"page: {status}")
    print(f"route: {route_text}")
    print(f"screenshot: {screenshot}")
    print(f"native replay: {native_seconds:.1f} s; in the browser (load, replay, route): {web_seconds:.1f} s")
    # Both print millimetres: the same double gives the same text.
    agreeing = next((i for i, (a, b) in enumerate(zip(native_track, web_track)) if a != b), min(len(native_track), len(web_track)))
    print(f"estimates: {len(web_track)} updates in the browser, {len(native_track)} natively; the first {agreeing} agree to the millimetre")
    if agreeing < len(native_track):
        print(f"  update {agreeing + 1}: native {native_track[agreeing]}, browser {web_track[agreeing]}")
    keys = ("points", "points_before_fix", "median_m", "p75_m", "p90_m", "mean_m", "max_m", "floor_hit_rate", "lost_share")
    print("figure          native   browser")
    for key in keys:
        print(f"{key:14} {native['ground_truth'][key]!s:>8} {page_figures['ground_truth'][key]!s:>9}")
    for key in ("events", "updates", "lost_updates"):
        print(f"{key:14} {native[key]!s:>8} {page_figures[key]!s:>9}")

    if not route_text or not re.match(r"\d+(\.\d+)? m, ", route_text):
        fail(f"the page drew no route: {route_text!r}")
    # What must be the same on every platform: the log as read, the filter's update times, the
    # scored truth points.
    for key in ("events", "updates"):
        if native[key] != page_figures[key]:
            fail(f"{key}: {native[key]} natively, {page_figures[key]} in the browser")
    if native["ground_truth"]["points"] != page_figures["ground_truth"]["points"]:
        fail("the browser scored another number of ground-truth points")
    if [t[0] for t in native_track] != [t[0] for t in web_track]:
        fail("the browser's filter updated at other times")
    if agreeing < len(native_track) or len(native_track) != len(web_track):
        fail(f"the estimates part at update {agreeing + 1}: the runtime gives the same bits on every platform "
             "(docs/web-viewer.md, \"Native and browser figures\")")
    differing = [k for k in keys if native["ground_truth"][k] != page_figures["ground_truth"][k]]
    if differing:
        fail(f"the error figures differ: {', '.join(differing)}")
    print("the browser's estimates and error figures equal floor-localize replay's")


if __name__ == "__main__":
    main()
