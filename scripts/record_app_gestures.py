#!/usr/bin/env python3
"""Records labelled gesture and design strokes through the app (tests/data/gestures/app_recorded.json).

The strokes are drawn by scripted pointer input (an input script: the app's own input path, the
mouse's 60 Hz frames, pressure 1) under Xvfb with the `auto` tool, and read back from the app's
journal, so they are the strokes the app records from a mouse. No person drew them: the shapes come
from the seeded generator below, written apart from the corpus generator of
tests/tools/gestures/gesture_corpus.cpp. Usage:
  scripts/record_app_gestures.py build/release/cli/skein tests/data/gestures/app_recorded.json
"""
import json
import math
import os
import random
import subprocess
import sys
import tempfile

W, H = 1600, 1000
FRAME_MS = 16.0  # the input script's time per event


def jitter(rng, p, s):
    return [p[0] + rng.gauss(0, s), p[1] + rng.gauss(0, s)]


def along(rng, path, speed_px_ms, profile="bell"):
    """Resamples a dense path to what the app sees at 60 Hz: at a speed that rises and falls
    (bell), or that rises and keeps up to the end (flick: the pen leaves the paper moving)."""
    arc = [0.0]
    for a, b in zip(path, path[1:]):
        arc.append(arc[-1] + math.dist(a, b))
    total = arc[-1]
    out = [path[0]]
    s, i = 0.0, 0
    while s < total:
        u = s / total if total > 0 else 1.0
        if profile == "flick":
            v = speed_px_ms * (0.5 + 0.5 * min(1.0, 3.0 * u))
        else:
            v = speed_px_ms * (0.35 + 1.3 * math.sin(math.pi * min(max(u, 0.02), 0.98)))
        s += v * FRAME_MS * rng.uniform(0.85, 1.15)
        s = min(s, total)
        while i + 1 < len(arc) and arc[i + 1] < s:
            i += 1
        f = 0.0 if arc[i + 1] == arc[i] else (s - arc[i]) / (arc[i + 1] - arc[i])
        a, b = path[i], path[i + 1]
        out.append([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])])
    return out


def rotate(path, c, ang):
    ca, sa = math.cos(ang), math.sin(ang)
    return [[c[0] + ca * (p[0] - c[0]) - sa * (p[1] - c[1]), c[1] + sa * (p[0] - c[0]) + ca * (p[1] - c[1])] for p in path]


def centre(rng, margin=250):
    return [rng.uniform(margin + 350, W - margin), rng.uniform(margin, H - margin)]


def tap(rng):
    c = centre(rng)
    n = rng.choice([0, 0, 1, 2])
    return [c] + [jitter(rng, c, 0.8) for _ in range(n)] + [c]


def scratch(rng):
    c = centre(rng)
    # As the corpus defines a scratch-out (docs/gestures.md): swings that advance 0.2 to 1.2 x
    # their height in all, so that each reversal turns by well over 135 degrees.
    amp, cusps = rng.uniform(30, 90), rng.randint(4, 9)
    width = rng.uniform(0.2, 1.2) * amp
    pts = []
    for k in range(cusps + 1):
        x = c[0] - width / 2 + width * k / cusps + rng.gauss(0, 4)
        y = c[1] + (amp if k % 2 else -amp) / 2 + rng.gauss(0, 5)
        pts.append([x, y])
    dense = []
    for a, b in zip(pts, pts[1:]):
        for t in range(10):
            dense.append([a[0] + (b[0] - a[0]) * t / 10, a[1] + (b[1] - a[1]) * t / 10])
    dense.append(pts[-1])
    return along(rng, rotate(dense, c, rng.uniform(-0.6, 0.6)), rng.uniform(0.5, 1.2))


def loop(rng, radius, turn, clockwise, lead):
    """A lead-in, a loop turning `turn` radians about a centre, and a lead-out (y down)."""
    c = centre(rng)
    sign = 1.0 if clockwise else -1.0
    a0 = rng.uniform(0, 2 * math.pi)
    dense = []
    steps = 80
    for k in range(steps + 1):
        a = a0 + sign * turn * k / steps
        r = radius * (1 + 0.08 * math.sin(3 * a)) * (1 + rng.gauss(0, 0.01))
        dense.append([c[0] + r * math.cos(a), c[1] + r * math.sin(a)])
    if lead > 0:
        d0 = [dense[0][0] - dense[1][0], dense[0][1] - dense[1][1]]
        n0 = math.hypot(*d0) or 1.0
        head = [[dense[0][0] + d0[0] / n0 * lead * t / 5, dense[0][1] + d0[1] / n0 * lead * t / 5] for t in range(5, 0, -1)]
        d1 = [dense[-1][0] - dense[-2][0], dense[-1][1] - dense[-2][1]]
        n1 = math.hypot(*d1) or 1.0
        tail = [[dense[-1][0] + d1[0] / n1 * lead * t / 5, dense[-1][1] + d1[1] / n1 * lead * t / 5] for t in range(1, 6)]
        dense = head + dense + tail
    return along(rng, dense, rng.uniform(0.5, 1.2))


def roll(rng, clockwise):
    return loop(rng, rng.uniform(15, 35), rng.uniform(1.9, 2.2) * math.pi, clockwise, rng.uniform(20, 50))


def lasso(rng):
    return loop(rng, rng.uniform(30, 80), rng.uniform(2.02, 2.12) * math.pi, rng.random() < 0.5, 0)


def straight(rng, length, speed, profile="bell"):
    c = centre(rng)
    ang = rng.uniform(0, 2 * math.pi)
    bend = rng.uniform(-0.03, 0.03) * length
    dense = []
    for k in range(31):
        t = k / 30 - 0.5
        dense.append([c[0] + t * length, c[1] + bend * (1 - 4 * t * t)])
    return along(rng, rotate(dense, c, ang), speed, profile)


def span(rng):
    return straight(rng, rng.uniform(100, 260), rng.uniform(0.6, 1.2))


def flick(rng):
    return straight(rng, rng.uniform(80, 220), rng.uniform(2.5, 4.5), "flick")


def design(rng):
    """A long smooth stroke: an arc, an S, a wave or a nearly straight line."""
    c = [W / 2 + rng.uniform(-150, 150), H / 2 + rng.uniform(-150, 150)]
    kind = rng.choice(["arc", "s", "line", "wave"])
    length = rng.uniform(350, 900)
    height = {"arc": rng.uniform(60, 220), "s": rng.uniform(40, 120), "wave": rng.uniform(20, 60),
              "line": 0.01 * length}[kind]
    shape = {"arc": lambda t: 1 - 4 * t * t, "s": lambda t: math.sin(2 * math.pi * t),
             "wave": lambda t: math.sin(3 * math.pi * t), "line": lambda t: math.sin(math.pi * t)}[kind]
    dense = [[c[0] + (k / 120 - 0.5) * length, c[1] + height * shape(k / 120 - 0.5)] for k in range(121)]
    return along(rng, rotate(dense, c, rng.uniform(-0.7, 0.7)), rng.uniform(0.6, 1.6))


LABELS = ["tap", "scratch_out", "roll_clockwise", "roll_counter_clockwise", "lasso", "span", "flick", "design"]


def make(rng, label):
    return {"design": design, "tap": tap, "scratch_out": scratch, "roll_clockwise": lambda r: roll(r, True),
            "roll_counter_clockwise": lambda r: roll(r, False), "lasso": lasso, "span": span,
            "flick": flick}[label](rng)


def main():
    skein, out = sys.argv[1], sys.argv[2]
    rng = random.Random(20261214)
    plan = []
    for label in LABELS:
        for _ in range(40 if label == "design" else 15):
            pts = [[round(x, 1), round(y, 1)] for x, y in make(rng, label)]
            # A span is drawn to a stop: the pointer rests 2 to 5 frames before the release.
            rest = rng.randint(2, 5) if label == "span" else 0
            plan.append((label, pts, rest))
    rng.shuffle(plan)
    events = [{"type": "key", "key": "6"}]
    for _, pts, rest in plan:
        events.append({"type": "mouse_down", "x": pts[0][0], "y": pts[0][1], "button": "left"})
        for p in pts[1:]:
            events.append({"type": "mouse_move", "x": p[0], "y": p[1]})
        if rest:
            events.append({"type": "wait", "frames": rest})
        events.append({"type": "mouse_up", "x": pts[-1][0], "y": pts[-1][1], "button": "left"})
        events.append({"type": "wait", "frames": 20})
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "script.json")
        with open(script, "w") as f:
            json.dump({"skein_input": 1, "events": events}, f)
        journal = os.path.join(tmp, "journal.jsonl")
        subprocess.run(["xvfb-run", "-a", "-s", f"-screen 0 {W}x{H}x24", skein, "--input-script", script,
                        "--journal", journal, "--on-quit", "keep"], cwd=tmp, check=True,
                       stdout=subprocess.DEVNULL)
        strokes = []
        with open(journal) as f:
            for line in f:
                e = json.loads(line)
                if e.get("type") == "stroke":
                    strokes.append(e["points"])
    if len(strokes) != len(plan):
        sys.exit(f"the journal holds {len(strokes)} strokes, {len(plan)} were drawn")
    counts = {}
    rows = []
    for (label, _, _), pts in zip(plan, strokes):
        counts[label] = counts.get(label, 0) + 1
        rows.append({"id": f"{label}-app-{counts[label]:02d}", "label": label,
                     "after_lasso": label in ("span", "flick"), "variation": "app-recorded",
                     "points": pts})
    with open(out, "w") as f:
        f.write('{"skein_gesture_corpus": 1, "label": "app_recorded", "viewport": [%d, %d],\n' % (W, H))
        f.write(' "generator": "scripts/record_app_gestures.py",\n "strokes": [\n')
        f.write(",\n".join("  " + json.dumps(r, separators=(",", ":")) for r in rows))
        f.write("\n ]}\n")
    print(f"wrote {len(rows)} strokes to {out}")


if __name__ == "__main__":
    main()
