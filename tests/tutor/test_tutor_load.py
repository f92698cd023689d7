"""The tutor server with many sessions: fair turns on the render thread, reduced frames
under overload, ``/api/status`` never behind a render, nothing kept after sessions
close, and the byte caps on uploads."""

from __future__ import annotations

import asyncio
import gc
import http.client
import os
import threading
import time
import weakref

from shadelab.tutor import gltutor, protocol, session
from tests.tutor.tutor_helpers import Client

TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"


def test_turns_are_round_robin_and_count_the_line():
    """Three sessions that each want three frames draw A B C A B C A B C: none draws
    twice while another waits (a plain lock taken in a loop would let A barge in)."""
    order, seen_waiting = [], []

    async def main():
        turns = session.Turns()

        async def one(name):
            for _ in range(3):
                async with turns:
                    seen_waiting.append(turns.waiting)
                    order.append(name)
                    await asyncio.sleep(0.001)      # the frame on the render thread
        await asyncio.gather(one("A"), one("B"), one("C"))
    asyncio.run(main())
    assert "".join(order) == "ABCABCABC"
    assert max(seen_waiting) == 2 and session.OVERLOAD_WAITING >= 2


def _status(server):
    c = http.client.HTTPConnection("127.0.0.1", server.port, timeout=30)
    t0 = time.perf_counter()
    c.request("GET", "/api/status")
    body = c.getresponse().read()
    return time.perf_counter() - t0, body


def test_status_is_not_behind_a_render(server, client, monkeypatch):
    """While a frame takes 3 s on the render thread, /api/status still answers at once
    (it used to take 29 s under load)."""
    client.hello("light_material")
    client.frame("screen")
    client.frame("world")
    slow = threading.Event()
    real = session._draw

    def slow_draw(*a):
        slow.set()
        time.sleep(3.0)
        return real(*a)
    monkeypatch.setattr(session, "_draw", slow_draw)
    seq = client.send({"type": "rotate", "view": "screen", "dx": 5, "dy": 0})
    assert slow.wait(60)
    took, body = _status(server)
    assert b'"in_flight":1' in body.replace(b" ", b"")
    assert took < 1.0, f"/api/status took {took:.2f} s behind a render"
    monkeypatch.setattr(session, "_draw", real)
    client.frame("screen", seq)


def test_overload_draws_the_screen_at_half_size_and_says_so(server, monkeypatch):
    monkeypatch.setattr(session, "OVERLOAD_WAITING", 1)     # one other session waiting
    a, b = Client(server.url), Client(server.url)
    try:
        for c in (a, b):
            c.hello("light_material")
        for c in (a, b):
            c.frame("screen")
        heads = []
        for _ in range(4):
            qa = a.send({"type": "rotate", "view": "screen", "dx": 4, "dy": 0})
            qb = b.send({"type": "rotate", "view": "screen", "dx": 4, "dy": 0})
            heads += [a.frame("screen", qa)[0], b.frame("screen", qb)[0]]
        reduced = [h for h in heads if h["reduced"]]
        assert reduced, heads
        assert all(h["width"] == gltutor.SCREEN_SIZE // 2 for h in reduced)
        assert all(h["width"] == gltutor.SCREEN_SIZE for h in heads if not h["reduced"])
    finally:
        a.close()
        b.close()
    monkeypatch.setattr(session, "OVERLOAD_WAITING", 10 ** 6)
    c = Client(server.url)
    try:
        c.hello("light_material")
        head, _ = c.frame("screen")
        assert not head["reduced"] and head["width"] == gltutor.SCREEN_SIZE
    finally:
        c.close()


def _wait(pred, timeout=30.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        gc.collect()
        if pred():
            return True
        time.sleep(0.1)
    return False


def test_closed_sessions_keep_nothing(server):
    """Tutors, their GL contexts and framebuffers, uploaded meshes and files are all
    released when the sockets close (the retained objects, which unlike RSS do not
    depend on the allocator or the machine's load)."""
    stats = server.app.state.stats
    before = len(stats.sessions)
    clients = [Client(server.url) for _ in range(3)]
    for c in clients:
        c.hello("light_material")
    for c in clients:
        c.frame("screen")
        c.frame("world")
    seq = clients[0].send({"type": "obj", "name": "tri.obj", "text": TRI})
    clients[0].frame("screen", seq)
    assert _wait(lambda: len(stats.sessions) == before + 3)
    ours = [s for s in list(stats.sessions) if s.kind == "light_material" and s.tutor]
    refs = []
    for s in ours:
        refs.append(weakref.ref(s.tutor))
        views = s.tutor.views
        if views is not None:
            refs += [weakref.ref(views), weakref.ref(views.screen_ctx),
                     weakref.ref(views.world_ctx), weakref.ref(views.screen_ctx.color)]
    folders = [s.tutor._tmp for s in ours if s.tutor._tmp]
    assert folders and gltutor.upload_bytes() >= len(TRI)
    del ours, s, views
    for c in clients:
        c.close()
    assert _wait(lambda: len(stats.sessions) == before)
    # the render thread's current context is the one GL context kept: draw elsewhere
    session.RENDERER.submit(lambda: __import__("shadelab.gl").gl.Context(1, 1)).result()
    assert _wait(lambda: all(r() is None for r in refs)), \
        [type(r()).__name__ for r in refs if r() is not None]
    assert not gltutor._MESHES and gltutor.upload_bytes() == 0
    assert not any(os.path.exists(f) for f in folders)


def _upload(client, name, text):
    seq = client.send({"type": "obj", "name": name, "text": text})
    kind, head, _ = client.until(lambda k, a, b: (a.get("seq") or 0) >= seq and (
        k == "frame" or a.get("type") == "error"))
    return head if kind == "text" else None


def test_upload_byte_caps_and_replacement(server, monkeypatch):
    big = TRI + "# " + "x" * 3000 + "\n"
    monkeypatch.setattr(protocol, "UPLOAD_BYTES_TOTAL", len(big) + len(TRI) // 2)
    monkeypatch.setattr(protocol, "UPLOAD_BYTES_SESSION", 2 * len(big))
    a, b = Client(server.url), Client(server.url)
    try:
        a.hello("light_material")
        b.hello("light_material")
        assert _upload(a, "one.obj", TRI) is None
        sa = next(s for s in server.app.state.stats.sessions if s.tutor and s.tutor._tmp)
        folder = sa.tutor._tmp
        assert _upload(a, "two.obj", TRI) is None               # replaces one.obj
        assert os.listdir(folder) == ["two.obj"]
        assert gltutor.upload_bytes() == len(TRI)
        err = _upload(b, "big.obj", big)                        # TRI + big > the total
        assert err is not None and "space for uploads is full" in err["message"]
        assert gltutor.upload_bytes() == len(TRI)
        err = _upload(b, "huge.obj", TRI + "#" * (2 * len(big)))
        assert err is not None and "at most" in err["message"]
        a.close()
        assert _wait(lambda: gltutor.upload_bytes() == 0)
        assert not os.path.exists(folder)
        assert _upload(b, "big.obj", big) is None               # room again
        assert gltutor.upload_bytes() == len(big)
    finally:
        a.close()
        b.close()
    assert _wait(lambda: gltutor.upload_bytes() == 0)


def _rss_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20


def _round(server, n, rotates=3):
    """n pages at once: hello, both first frames, a short drag with every frame awaited."""
    clients = [Client(server.url) for _ in range(n)]
    try:
        for c in clients:
            c.hello("light_material")
        for c in clients:
            c.frame("screen")
            c.frame("world")
        for _ in range(rotates):
            seqs = [c.send({"type": "rotate", "view": "screen", "dx": 7, "dy": 2}) for c in clients]
            for c, q in zip(clients, seqs):
                c.frame("screen", q)
        for c, q in zip(clients, seqs):
            c.frame("world", q)
    finally:
        for c in clients:
            c.close()


def _closed(stats, before, timeout=30.0):
    """Wait (without the cyclic collector) for the server to end every session."""
    end = time.monotonic() + timeout
    while len(stats.sessions) != before:
        if time.monotonic() > end:
            return False
        time.sleep(0.05)
    session.RENDERER.submit(lambda: None).result()    # a close after a frame in flight
    return True


def test_closed_sessions_are_freed_without_the_cyclic_collector(server, monkeypatch):
    """A closed page's tutor and framebuffers go when its socket's end runs, by reference
    count. A reference cycle (the tutor and its views pointed at each other; the socket's
    end re-raised the render loop's exception through a frame that held the task) kept
    them until Python's next full collection, which a server that allocates few objects
    puts off for many sessions: its RSS grew ~130 MB a round of ten pages and stayed."""
    monkeypatch.setattr(session, "OVERLOAD_WAITING", 1)     # the reduced context too
    stats = server.app.state.stats
    before = len(stats.sessions)
    gc.collect()
    gc.disable()
    try:
        clients = [Client(server.url) for _ in range(3)]
        for c in clients:
            c.hello("light_material")
        for c in clients:
            c.frame("screen")
            c.frame("world")
        ours = [s for s in list(stats.sessions) if s.kind == "light_material" and s.tutor]
        refs = [weakref.ref(s) for s in ours] + [weakref.ref(s.tutor) for s in ours]
        refs += [weakref.ref(s.tutor.views.screen_ctx) for s in ours if s.tutor.views]
        assert len(refs) == 9
        del ours
        # the last one closes while a frame may be in flight; nobody reads the others'
        seqs = [c.send({"type": "rotate", "view": "screen", "dx": 5, "dy": 0}) for c in clients]
        clients[0].frame("screen", seqs[0])
        for c in clients:
            c.close()
        assert _closed(stats, before)
        session.RENDERER.submit(lambda: __import__("shadelab.gl").gl.Context(1, 1)).result()
        left = [type(r()).__name__ for r in refs if r() is not None]
        assert not left, f"kept until a collection: {left}"
    finally:
        gc.enable()


def test_rss_returns_to_idle_after_sessions_close(server, monkeypatch):
    """Three rounds of five pages (each ~16 MB of framebuffers: the screen view, its
    half-size context under overload, the world view): after each round has closed,
    RSS is within 20 % of the idle level measured after a warm-up round (so that
    kernel compiles and first-use caches are not counted). The cyclic collector is
    off for the test: what a closed session holds must go by its close alone."""
    import pytest
    if not os.path.exists("/proc/self/statm"):
        pytest.skip("RSS is read from /proc/self/statm (Linux)")
    monkeypatch.setattr(session, "OVERLOAD_WAITING", 2)     # reduced frames on the way
    stats = server.app.state.stats
    before = len(stats.sessions)
    _round(server, 3)                                       # warm-up: compiles, first uses
    assert _closed(stats, before)
    gc.collect()
    gc.disable()
    try:
        session.release_memory()
        idle = _rss_mb()
        after = []
        for _ in range(3):
            _round(server, 5)
            assert _closed(stats, before)
            session.release_memory()                        # as the server does on close
            after.append(_rss_mb())
    finally:
        gc.enable()
    figures = f"idle {idle:.0f} MB, after each round {', '.join(f'{a:.0f}' for a in after)} MB"
    assert max(after) <= 1.2 * idle, figures
