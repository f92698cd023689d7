"""Tutor under load: N clients dragging at R messages/s for T s over WebSockets.

Starts the tutor server in a process of its own (so that its memory is its
own and the clients do not share its event loop), opens N sockets on the
Light & Material tutor, waits for each page's first frames, then every client
sends ``rotate`` messages over the screen view at R per second for T seconds
while a poller asks ``/api/status`` twice a second. Printed:

- frames per client (min / median / max) and frames per second per client,
- the longest gap between two frames a client received while dragging,
- ``/api/status`` latency (median / max, ms),
- how many frames came at reduced size (the server's overload mode),
- the server's RSS idle before the clients (once its renderer warm-up is done),
  with them, and after they closed (``--rounds`` repeats the whole load to show
  whether memory keeps growing; issue 15: it must come back to within 20 % of idle).

Target (issue 15): 50 clients at 60 messages/s for 30 s, every client at least
2 frames/s, longest gap under 2 s, status under 100 ms.

    python -m benchmarks.tutor_load [--clients 50] [--rate 60] [--seconds 30] [--rounds 1]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import subprocess
import sys
import time

SERVER = """
import sys, time
from shadelab.tutor.server import TutorServer
from shadelab.tutor.session import warm_up
s = TutorServer("127.0.0.1", 0).start()
warm_up(("light_material",))
print(s.port, flush=True)
sys.stdin.read()
s.stop()
"""


def rss_mb(pid: int) -> float:
    import psutil
    return psutil.Process(pid).memory_info().rss / 2 ** 20


async def status(port: int) -> tuple[float, dict]:
    """(/api/status latency in ms, its JSON)."""
    t0 = time.perf_counter()
    r, w = await asyncio.open_connection("127.0.0.1", port)
    w.write(f"GET /api/status HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
            "Connection: close\r\n\r\n".encode())
    await w.drain()
    reply = await r.read()
    w.close()
    return 1000 * (time.perf_counter() - t0), json.loads(reply.split(b"\r\n\r\n", 1)[1])


async def status_latency(port: int) -> float:
    return (await status(port))[0]


async def warmed_up(port: int, timeout: float = 600.0) -> None:
    """Wait for the server's renderer warm-up (its compiles are not the sessions' memory)."""
    end = time.perf_counter() + timeout
    while (await status(port))[1]["warm_up"]["active"] and time.perf_counter() < end:
        await asyncio.sleep(0.5)


async def client(port: int, rate: float, seconds: float, start: asyncio.Event, out: dict):
    import websockets

    from shadelab.tutor.protocol import read_frame
    url = f"ws://127.0.0.1:{port}/ws"
    async with websockets.connect(url, max_size=None, open_timeout=120,
                                  origin=f"http://127.0.0.1:{port}") as ws:
        await ws.send(json.dumps({"type": "hello", "tutor": "light_material"}))
        got = set()
        while len(got) < 2:                       # the page's first frames
            m = await ws.recv()
            if isinstance(m, bytes):
                got.add(read_frame(m)[0]["view"])
        out["ready"] = True
        await start.wait()
        times, reduced, render_ms = [], 0, []
        t_end = time.perf_counter() + seconds

        async def reader():
            nonlocal reduced
            async for m in ws:
                if isinstance(m, bytes):
                    head = read_frame(m)[0]
                    if time.perf_counter() <= t_end:
                        times.append(time.perf_counter())
                        reduced += bool(head.get("reduced"))
                        render_ms.append(head["render_ms"] + head["encode_ms"])

        task = asyncio.create_task(reader())
        k = 0
        t0 = time.perf_counter()
        while time.perf_counter() < t_end:
            k += 1
            await ws.send(json.dumps({"type": "rotate", "view": "screen", "dx": 3, "dy": 1,
                                      "seq": k}))
            await asyncio.sleep(max(0.0, t0 + k / rate - time.perf_counter()))
        await asyncio.sleep(0.2)
        task.cancel()
        gaps = [b - a for a, b in zip([t0] + times, times + [t_end])]
        out.update(frames=len(times), gap=max(gaps), reduced=reduced, sent=k, render_ms=render_ms)


async def round_(port: int, n: int, rate: float, seconds: float) -> dict:
    start = asyncio.Event()
    outs = [{} for _ in range(n)]
    tasks = [asyncio.create_task(client(port, rate, seconds, start, o)) for o in outs]
    while not all(o.get("ready") for o in outs):
        if any(t.done() and t.exception() for t in tasks):
            raise next(t.exception() for t in tasks if t.done() and t.exception())
        await asyncio.sleep(0.2)
    start.set()
    lat = []
    t_end = time.perf_counter() + seconds
    while time.perf_counter() < t_end:
        lat.append(await status_latency(port))
        await asyncio.sleep(0.5)
    await asyncio.gather(*tasks)
    return {"outs": outs, "status_ms": lat}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--clients", type=int, default=50)
    ap.add_argument("--rate", type=float, default=60.0, help="messages per second per client")
    ap.add_argument("--seconds", type=float, default=30.0)
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--json", help="write the figures here")
    a = ap.parse_args(argv)
    env = dict(os.environ)
    proc = subprocess.Popen([sys.executable, "-c", SERVER], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True, env=env)
    try:
        port = int(proc.stdout.readline())
        asyncio.run(warmed_up(port))
        time.sleep(1.0)
        idle = rss_mb(proc.pid)
        results = []
        print(f"server idle RSS {idle:.0f} MB; {a.clients} clients x {a.rate:g} msg/s x "
              f"{a.seconds:g} s, {a.rounds} round(s); load average {os.getloadavg()[0]:.1f}")
        for r in range(a.rounds):
            res = asyncio.run(round_(port, a.clients, a.rate, a.seconds))
            during = rss_mb(proc.pid)
            time.sleep(3.0)                     # sockets closed: the sessions' teardown
            after = rss_mb(proc.pid)
            frames = [o["frames"] for o in res["outs"]]
            gaps = [o["gap"] for o in res["outs"]]
            lat = res["status_ms"]
            row = {"round": r + 1, "frames_min": min(frames),
                   "frames_median": statistics.median(frames), "frames_max": max(frames),
                   "frames_total": sum(frames),
                   "fps_min": min(frames) / a.seconds, "longest_gap_s": max(gaps),
                   "status_median_ms": statistics.median(lat), "status_max_ms": max(lat),
                   "reduced_frames": sum(o["reduced"] for o in res["outs"]),
                   "frame_ms_median": statistics.median(
                       [x for o in res["outs"] for x in o["render_ms"]] or [0.0]),
                   "rss_during_mb": during, "rss_after_mb": after}
            results.append(row)
            print(f"round {r + 1}: frames per client min {row['frames_min']} median "
                  f"{row['frames_median']:g} max {row['frames_max']} (total "
                  f"{row['frames_total']}; min {row['fps_min']:.2f}/s), longest gap "
                  f"{row['longest_gap_s']:.2f} s, status median {row['status_median_ms']:.1f} ms "
                  f"max {row['status_max_ms']:.1f} ms, reduced frames {row['reduced_frames']}, "
                  f"server render+encode median {row['frame_ms_median']:.1f} ms, "
                  f"RSS during {during:.0f} MB after {after:.0f} MB")
        out = {"clients": a.clients, "rate": a.rate, "seconds": a.seconds,
               "rss_idle_mb": idle, "rounds": results}
        if a.json:
            with open(a.json, "w") as f:
                json.dump(out, f, indent=1)
        return out
    finally:
        proc.stdin.close()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()


if __name__ == "__main__":
    main()
