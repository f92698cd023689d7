"""Tutor speed in a real browser: drag-to-frame latency and the frame rate while dragging.

Starts the tutor server, opens the Light & Material tutor in Debian's
Chromium through Playwright, and drags across the 512x512 screen-space view
with the mouse (a move every ~16 ms, as a hand on a 60 Hz display) for a few
seconds. The page stamps each pointer event when it is sent and each frame
when it is on screen (the animation frame after it is drawn); for every drag
event, latency is the time until the first frame that includes it is on
screen. The frame rate is screen-space frames on screen per second of
dragging. The server's own per-frame time (render and JPEG encoding, taken
from the frame headers) is printed beside it as the anchor: the rest is
transport, decoding and painting.

Target: median drag-to-frame at most 50 ms, at least 20 frames per second.

    python -m benchmarks.tutor [--seconds 4] [--tutor light_material] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
PATHS = {"light_material": "light-material", "light_position": "light-position",
         "shading": "shading"}
VIEW = {"light_material": "screen", "light_position": "screen", "shading": "flat"}


def percentile(values, q):
    values = sorted(values)
    if not values:
        return float("nan")
    k = (len(values) - 1) * q
    lo = int(k)
    hi = min(lo + 1, len(values) - 1)
    return values[lo] + (values[hi] - values[lo]) * (k - lo)


def run(seconds: float, tutor: str, warmup: float = 1.0) -> dict:
    from playwright.sync_api import sync_playwright

    from shadelab.tutor.server import TutorServer

    view = VIEW[tutor]
    with TutorServer() as server, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        page = browser.new_page(viewport={"width": 1680, "height": 1050})
        page.goto(server.url + PATHS[tutor])
        page.wait_for_function("() => window.shadelab.meta.views && Object.keys("
                               "window.shadelab.frames).length >= "
                               "window.shadelab.meta.views.length",
                               timeout=300_000)
        box = page.locator(f'canvas[data-view="{view}"]').bounding_box()
        cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2

        def drag(duration):
            page.mouse.move(cx, cy)
            page.mouse.down()
            t0 = time.perf_counter()
            k = 0
            while time.perf_counter() - t0 < duration:
                k += 1
                # a slow circle, 3 px per event: the model keeps turning
                page.mouse.move(cx + 120 * math.cos(k / 25.0),
                                cy + 120 * math.sin(k / 25.0))
                next_t = t0 + k * (1 / 60)
                delay = next_t - time.perf_counter()
                if delay > 0:
                    time.sleep(delay)
            page.mouse.up()
            return k, time.perf_counter() - t0

        drag(warmup)                                  # compile, fill caches
        page.wait_for_timeout(500)
        page.evaluate("() => { const s = window.shadelab; s.latencies = []; s.paintTimes = []; }")
        start = page.evaluate("() => performance.now()")
        events, elapsed = drag(seconds)
        stop = page.evaluate("() => performance.now()")
        page.wait_for_timeout(400)
        lat = page.evaluate("() => window.shadelab.latencies")
        paints = page.evaluate("() => window.shadelab.paintTimes")
        browser.close()
    frames = [p for p in paints if p["view"] == view and start <= p["t"] <= stop]
    others = [p for p in paints if p["view"] != view and start <= p["t"] <= stop]
    fps = len(frames) / ((stop - start) / 1000.0)
    render = [p["render_ms"] + p["encode_ms"] for p in frames]

    def med(k):
        return statistics.median([p[k] for p in frames]) if frames else float("nan")

    return {"tutor": tutor, "view": view, "size": box["width"], "seconds": elapsed,
            "drag_events": events, "frames": len(frames), "fps": fps,
            "other_view_frames": len(others),
            "latency_median_ms": statistics.median(lat) if lat else float("nan"),
            "latency_p90_ms": percentile(lat, 0.9), "latency_samples": len(lat),
            "server_render_median_ms": statistics.median(render) if render else float("nan"),
            "server_median_ms": med("server_ms"), "decode_median_ms": med("decode_ms"),
            "paint_median_ms": med("paint_ms"), "round_median_ms": med("round_ms"),
            "cpus": os.cpu_count(), "load": os.getloadavg()[0]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--tutor", choices=sorted(VIEW), default="light_material")
    ap.add_argument("--json", help="also write the result here")
    args = ap.parse_args(argv)
    if not os.path.exists(CHROMIUM):
        print(f"benchmarks.tutor: needs Debian's chromium at {CHROMIUM} "
              "(apt-get install chromium)", file=sys.stderr)
        return 2
    r = run(args.seconds, args.tutor)
    ok = r["latency_median_ms"] <= 50 and r["fps"] >= 20
    print(f"tutor {r['tutor']}, {r['view']} view {r['size']:.0f}x{r['size']:.0f}, "
          f"{r['drag_events']} drag events in {r['seconds']:.1f} s "
          f"({r['cpus']} CPUs, load {r['load']:.1f})")
    print(f"  drag to frame on screen: median {r['latency_median_ms']:.1f} ms, "
          f"p90 {r['latency_p90_ms']:.1f} ms ({r['latency_samples']} events)")
    print(f"  frames while dragging:   {r['fps']:.1f} per second "
          f"(+{r['other_view_frames']} of the other views)")
    print(f"  anchor, server render+encode per frame: median {r['server_render_median_ms']:.1f} ms "
          f"(latency / render = {r['latency_median_ms'] / r['server_render_median_ms']:.2f})")
    print(f"  per frame (medians): newest input sent to frame received "
          f"{r['round_median_ms']:.1f} ms"
          f" (of which on the server {r['server_median_ms']:.1f} ms), "
          f"decode {r['decode_median_ms']:.1f} ms, to the next animation frame "
          f"{r['paint_median_ms']:.1f} ms")
    print(f"  target (median <= 50 ms, >= 20 fps): {'met' if ok else 'NOT met'}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(r, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
