#!/usr/bin/env python3
"""Measures the app live, as a user drives it: frame time while drawing and while tumbling, and
input-to-ink latency, on a scene of your choice, under Xvfb and software OpenGL.

Usage: scripts/measure_live.py [SCENE] [--skein build/release/cli/skein] [--hz 100] [--right-away]

It starts `skein SCENE` on an Xvfb of its own, waits for the scene to open and (unless
--right-away) for its background work (distance fields, ambient occlusion) to end, then moves the X server's pointer through XTest (as a mouse would; libXtst from Debian, loaded
with ctypes): a 1.5 s stroke along an arc, then a 1.5 s tumble (right drag). It then asks the app
to quit (SIGTERM: unsaved work stays in its journal, in a temporary folder) and prints the app's
own figures (the log's "frame time while drawing", "while navigating", "otherwise" and "input to ink"
lines; app/app.cpp FrameTimes). No figure is computed here.
"""

import argparse
import ctypes
import os
import signal
import subprocess
import sys
import tempfile
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", help="a session or a mesh (default: the bundled scene)")
    parser.add_argument("--skein", default="build/release/cli/skein")
    parser.add_argument("--hz", type=float, default=100.0, help="pointer events a second")
    parser.add_argument("--load-timeout", type=float, default=300.0, help="seconds")
    parser.add_argument("--right-away", action="store_true",
                        help="draw as soon as the scene is open, not once its background work is done")
    args = parser.parse_args()
    skein = os.path.abspath(args.skein)
    scene = [os.path.abspath(args.scene)] if args.scene else []

    x11 = ctypes.CDLL("libX11.so.6")
    xtst = ctypes.CDLL("libXtst.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    for f in (x11.XFlush, x11.XCloseDisplay):
        f.argtypes = [ctypes.c_void_p]
    xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int,
                                          ctypes.c_int, ctypes.c_ulong]
    xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int,
                                          ctypes.c_ulong]

    work = tempfile.mkdtemp(prefix="skein-live-")
    read_fd, write_fd = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1600x1000x24",
                             "-nolisten", "tcp"], pass_fds=[write_fd],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    display = ":" + os.read(read_fd, 64).decode().strip()
    os.close(read_fd)
    log_path = os.path.join(work, "log.txt")
    env = dict(os.environ, DISPLAY=display)
    with open(log_path, "w") as log:
        # The journal in the temporary folder: none is left beside the scene to be recovered.
        app = subprocess.Popen([skein] + scene + ["--on-quit", "keep", "--journal",
                                                  os.path.join(work, "live.journal.jsonl")],
                               cwd=work, env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        dpy = x11.XOpenDisplay(display.encode())
        if not dpy:
            sys.exit("measure_live: cannot open " + display)

        def log_text():
            with open(log_path) as f:
                return f.read()

        # The document open (the window draws while it loads), then, unless --right-away, its
        # background work done (distance fields, ambient occlusion): the figures of a scene at rest.
        t0 = time.time()
        wanted = "opened " if args.right_away else "background work"
        while wanted not in log_text():
            if app.poll() is not None or time.time() - t0 > args.load_timeout:
                sys.exit("measure_live: the app did not open the scene:\n" + log_text())
            time.sleep(0.1)
        load_s = time.time() - t0
        time.sleep(2.0)  # the first frames

        def move(x, y):
            xtst.XTestFakeMotionEvent(dpy, -1, int(x), int(y), 0)
            x11.XFlush(dpy)

        def button(b, down):
            xtst.XTestFakeButtonEvent(dpy, b, 1 if down else 0, 0)
            x11.XFlush(dpy)

        def drag(b, path):
            move(*path[0])
            time.sleep(0.3)
            button(b, True)
            start = time.time()
            for i, p in enumerate(path[1:], 1):
                delay = start + i / args.hz - time.time()
                if delay > 0:
                    time.sleep(delay)
                move(*p)
            button(b, False)

        n = int(1.5 * args.hz)
        # A stroke along an arc right of the panel, then a tumble.
        import math
        arc = [(950 - 420 * math.cos(math.pi * (0.15 + 0.7 * i / n)),
                640 - 380 * math.sin(math.pi * (0.15 + 0.7 * i / n))) for i in range(n + 1)]
        drag(1, arc)
        time.sleep(3.0)
        tumble = [(1000 + 300 * i / n, 500 + 60 * math.sin(3 * i / n)) for i in range(n + 1)]
        drag(3, tumble)
        time.sleep(3.0)
        app.send_signal(signal.SIGTERM)
        app.wait(timeout=120)
        x11.XCloseDisplay(dpy)
    finally:
        if app.poll() is None:
            app.kill()
        xvfb.terminate()
        xvfb.wait()
    print("scene: %s (%s after %.1f s)" % (args.scene or "the bundled default",
                                            "open" if args.right_away else "at rest", load_s))
    for line in log_text().splitlines():
        if line.startswith(("opened ", "background work", "busy frames", "scene drawn")):
            print("  " + line)
    for line in log_text().splitlines():
        if line.startswith(("frame time", "input to ink", "pointer:")):
            print("  " + line)


if __name__ == "__main__":
    main()
