"""Tutor under load: N clients dragging at R messages/s for T s over WebSockets.

Starts the tutor server in a process of its own (so that its memory is its
own and the clients do not share its event loop), opens N sockets on the
Light & Material tutor, waits for each page's first frames, then every client
sends ``rotate`` messages over the screen view at R per second for T seconds
(each client its own dx, so that no two ask for the same picture) while a
poller asks ``/api/status`` twice a second.

The clients are made cheap, since they share the machine with the server: one
asyncio process, a hand-written WebSocket client (:class:`RawSocket`: no
library framing, no image decoded, only each frame's JSON header read) and
one ticker that writes every client's message of a tick (not one timer per
client). Printed:

- frames per client (min / median / max) and frames per second per client,
- the longest gap between two frames a client received while dragging,
- the median time from a drag message to the screen frame that shows it,
- ``/api/status`` latency (median / max, ms),
- how many frames came at reduced size, and their widths,
- the server's RSS idle before the clients (once its renderer warm-up is done),
  with them, and after they closed (``--rounds`` repeats the whole load to show
  whether memory keeps growing; issue 15: it must come back to within 20 % of idle),
- CPU seconds over the round: the server's (its render thread and its event
  loop apart) beside the clients'.

Target (issue 15): 50 clients at 60 messages/s for 30 s, every client at least
2 frames/s, longest gap under 2 s, status under 100 ms; one client alone, a
median latency of at most 50 ms.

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
import threading
from shadelab.tutor.session import RENDERER, warm_up
s = TutorServer("127.0.0.1", 0).start()
warm_up(("light_material",))
print(s.port, RENDERER.submit(threading.get_native_id).result(), s._thread.native_id, flush=True)
sys.stdin.read()
s.stop()
"""


def cpu_s(pid: int) -> float:
    """CPU seconds (user + system) a process has used so far, all its threads."""
    import psutil
    t = psutil.Process(pid).cpu_times()
    return t.user + t.system


def thread_cpu(pid: int) -> dict:
    """{native thread id: CPU seconds} of a process."""
    import psutil
    return {t.id: t.user_time + t.system_time for t in psutil.Process(pid).threads()}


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


class RawSocket:
    """The least a WebSocket client can do (RFC 6455), so that the clients' CPU is not
    what the benchmark measures: a hand-written handshake, text frames masked with an
    integer XOR, and of each binary frame only the JSON header read (no image decoded).
    Pings are answered; text frames (state messages) are skipped."""

    def __init__(self, reader, writer):
        self.r, self.w = reader, writer
        self.key = os.urandom(4)
        self.mask = int.from_bytes(self.key * 16, "big")     # 64 bytes of the key

    @classmethod
    async def connect(cls, port: int) -> RawSocket:
        import base64
        r, w = await asyncio.open_connection("127.0.0.1", port)
        key = base64.b64encode(os.urandom(16)).decode()
        w.write(f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
                f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                f"Sec-WebSocket-Version: 13\r\nOrigin: http://127.0.0.1:{port}\r\n\r\n".encode())
        head = await r.readuntil(b"\r\n\r\n")
        if b" 101 " not in head.split(b"\r\n", 1)[0]:
            raise RuntimeError(f"WebSocket handshake refused: {head[:200]!r}")
        return cls(r, w)

    def _send(self, opcode: int, data: bytes) -> None:
        n = len(data)
        if n < 126:
            head = bytes((0x80 | opcode, 0x80 | n))
        elif n < 65536:
            head = bytes((0x80 | opcode, 0x80 | 126)) + n.to_bytes(2, "big")
        else:
            head = bytes((0x80 | opcode, 0x80 | 127)) + n.to_bytes(8, "big")
        m = (self.mask >> (8 * (64 - n)) if n <= 64 else
             int.from_bytes((self.key * (n // 4 + 1))[:n], "big"))
        body = (int.from_bytes(data, "big") ^ m).to_bytes(n, "big")
        self.w.write(head + self.key + body)

    def send(self, text: str) -> None:
        self._send(0x1, text.encode())

    async def recv(self) -> tuple[int, bytes]:
        """The next (opcode, payload) frame from the server (unmasked, unfragmented)."""
        while True:
            b0, b1 = await self.r.readexactly(2)
            n = b1 & 0x7F
            if n == 126:
                n = int.from_bytes(await self.r.readexactly(2), "big")
            elif n == 127:
                n = int.from_bytes(await self.r.readexactly(8), "big")
            data = await self.r.readexactly(n)
            op = b0 & 0x0F
            if op == 0x9:                         # ping
                self._send(0xA, data)
                continue
            if op == 0x8:
                raise ConnectionError("closed by the server")
            return op, data

    def close(self) -> None:
        try:
            self._send(0x8, (1000).to_bytes(2, "big"))
        except (ConnectionError, RuntimeError):
            pass
        self.w.close()


def header(data: bytes) -> dict:
    """A binary frame's JSON header (the picture after it is not looked at)."""
    n = int.from_bytes(data[:4], "big")
    return json.loads(data[4:4 + n])


async def client(i: int, port: int, out: dict):
    """One page: hello, its first frames, then frames read until the round ends; the
    rotate messages are written by :func:`round_`'s one ticker for all clients."""
    ws = await RawSocket.connect(port)
    ws.send(json.dumps({"type": "hello", "tutor": "light_material"}))
    got = set()
    while len(got) < 2:                           # the page's first frames
        op, data = await ws.recv()
        if op == 0x2:
            got.add(header(data)["view"])
    out.update(ws=ws, ready=True, sent_at=[0.0], times=[], reduced=0, render_ms=[],
               latency=[], sizes=[])
    times, sent_at = out["times"], out["sent_at"]
    try:
        while True:
            op, data = await ws.recv()
            if op != 0x2:
                continue
            now = time.perf_counter()
            if out.get("t_end") is None or now > out["t_end"]:
                continue
            head = header(data)
            times.append(now)
            out["sizes"].append(head["width"])
            out["reduced"] += bool(head.get("reduced"))
            out["render_ms"].append(head["render_ms"] + head["encode_ms"])
            seq = head.get("seq") or 0
            if head.get("view") == "screen" and 0 < seq < len(sent_at):
                out["latency"].append(now - sent_at[seq])
    except (ConnectionError, asyncio.IncompleteReadError, asyncio.CancelledError):
        pass


async def round_(port: int, n: int, rate: float, seconds: float) -> dict:
    outs = [{} for _ in range(n)]
    readers = [asyncio.create_task(client(i, port, o)) for i, o in enumerate(outs)]
    while not all(o.get("ready") for o in outs):
        if any(t.done() and t.exception() for t in readers):
            raise next(t.exception() for t in readers if t.done() and t.exception())
        await asyncio.sleep(0.2)
    # each client drags its own way (dx 2..8), so that no two sessions ask for one picture
    msgs = [f'{{"type":"rotate","view":"screen","dx":{2 + i % 7},"dy":1,"seq":'.encode()
            for i in range(n)]

    async def ticker():
        k = 0
        t0 = time.perf_counter()
        for o in outs:
            o["t0"], o["t_end"] = t0, t0 + seconds
        while time.perf_counter() < t0 + seconds:
            k += 1
            now = time.perf_counter()
            for o, m in zip(outs, msgs):
                o["sent_at"].append(now)
                o["ws"]._send(0x1, m + b"%d}" % k)
            await asyncio.sleep(max(0.0, t0 + k / rate - time.perf_counter()))
        for o in outs:
            o["sent"] = k
    tick = asyncio.create_task(ticker())
    lat = []
    await asyncio.sleep(0)
    while not tick.done():
        lat.append(await status_latency(port))
        await asyncio.sleep(0.5)
    await tick
    await asyncio.sleep(0.2)
    for t, o in zip(readers, outs):
        t.cancel()
        o["ws"].close()
    await asyncio.gather(*readers, return_exceptions=True)
    for o in outs:
        times = o["times"]
        gaps = [b - a for a, b in zip([o["t0"]] + times, times + [o["t_end"]])]
        o.update(frames=len(times), gap=max(gaps))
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
        port, render_tid, loop_tid = map(int, proc.stdout.readline().split())
        asyncio.run(warmed_up(port))
        time.sleep(1.0)
        idle = rss_mb(proc.pid)
        results = []
        print(f"server idle RSS {idle:.0f} MB; {a.clients} clients x {a.rate:g} msg/s x "
              f"{a.seconds:g} s, {a.rounds} round(s); load average {os.getloadavg()[0]:.1f}")
        for r in range(a.rounds):
            cpu0, own0, wall0 = cpu_s(proc.pid), time.process_time(), time.perf_counter()
            threads0 = thread_cpu(proc.pid)
            res = asyncio.run(round_(port, a.clients, a.rate, a.seconds))
            during = rss_mb(proc.pid)
            server_cpu, client_cpu = cpu_s(proc.pid) - cpu0, time.process_time() - own0
            threads = {k: v - threads0.get(k, 0.0) for k, v in thread_cpu(proc.pid).items()}
            render_cpu, loop_cpu = threads.get(render_tid, 0.0), threads.get(loop_tid, 0.0)
            wall = time.perf_counter() - wall0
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
                   "latency_median_ms": 1000 * statistics.median(
                       [x for o in res["outs"] for x in o["latency"]] or [0.0]),
                   "sizes": sorted({w for o in res["outs"] for w in o["sizes"]}),
                   "frame_ms_median": statistics.median(
                       [x for o in res["outs"] for x in o["render_ms"]] or [0.0]),
                   "rss_during_mb": during, "rss_after_mb": after,
                   "server_cpu_s": server_cpu, "render_thread_cpu_s": render_cpu,
                   "event_loop_cpu_s": loop_cpu, "client_cpu_s": client_cpu, "wall_s": wall,
                   "messages_sent": sum(o["sent"] for o in res["outs"])}
            results.append(row)
            print(f"round {r + 1}: frames per client min {row['frames_min']} median "
                  f"{row['frames_median']:g} max {row['frames_max']} (total "
                  f"{row['frames_total']}; min {row['fps_min']:.2f}/s), longest gap "
                  f"{row['longest_gap_s']:.2f} s, drag-to-screen-frame latency median "
                  f"{row['latency_median_ms']:.0f} ms, status median {row['status_median_ms']:.1f} ms "
                  f"max {row['status_max_ms']:.1f} ms, reduced frames {row['reduced_frames']} "
                  f"(widths {row['sizes']}), "
                  f"server render+encode median {row['frame_ms_median']:.1f} ms, "
                  f"RSS during {during:.0f} MB after {after:.0f} MB; CPU over {wall:.0f} s: "
                  f"server {server_cpu:.1f} s (render thread {render_cpu:.1f}, event loop "
                  f"{loop_cpu:.1f}, others {server_cpu - render_cpu - loop_cpu:.1f}), clients {client_cpu:.1f} s "
                  f"({row['messages_sent']} messages); load average {os.getloadavg()[0]:.1f}")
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
