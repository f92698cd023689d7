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

import pytest

from shadelab.tutor import gltutor, protocol, session
from tests.tutor.tutor_helpers import Client, decode

TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"


def _turn_order(depth, names="ABC", rounds=3):
    order, seen_waiting = [], []

    async def main():
        turns = session.Turns(depth)

        async def one(name):
            for _ in range(rounds):
                async with turns:
                    seen_waiting.append(turns.waiting)
                    order.append(name)
                    await asyncio.sleep(0.001)      # the frame on the render thread
        await asyncio.gather(*(one(n) for n in names))
    asyncio.run(main())
    return "".join(order), seen_waiting


def test_turns_are_round_robin_and_count_the_line():
    """Three sessions that each want three frames draw A B C A B C A B C: none draws
    twice while another waits (a plain lock taken in a loop would let A barge in)."""
    order, seen_waiting = _turn_order(1)
    assert order == "ABCABCABC"
    assert max(seen_waiting) == 2 and session.OVERLOAD_WAITING >= 2


def test_pipelined_turns_stay_round_robin():
    """With two turns held at once (one frame drawing, the next queued behind it) four
    sessions still take turns A B C D A B C D ..., and ``waiting`` counts only those
    without a turn."""
    order, seen_waiting = _turn_order(2, "ABCD", 4)
    assert order == "ABCD" * 4
    assert max(seen_waiting) == 2


def test_turns_cancelled_in_line_pass_their_turn_on():
    """A session that closes while in line leaves it; one cancelled just as the turn came
    passes the turn on (else the line would stall for good)."""
    async def main():
        turns = session.Turns(1)
        got = []
        await turns.__aenter__()
        waiter = asyncio.ensure_future(turns.__aenter__())
        other = asyncio.ensure_future(turns.__aenter__())
        await asyncio.sleep(0)
        assert turns.waiting == 2
        await turns.__aexit__(None, None, None)    # the turn goes to `waiter` ...
        waiter.cancel()                             # ... which is cancelled before it runs
        await asyncio.sleep(0)
        await asyncio.wait_for(other, 5)            # so `other` gets it
        got.append(turns.waiting)
        await turns.__aexit__(None, None, None)
        assert turns.free == 1
        return got
    assert asyncio.run(main()) == [0]


def test_reduced_sizes_shrink_with_the_line():
    assert [session.scale_for(w) for w in (0, session.OVERLOAD_WAITING - 1)] == [1, 1]
    assert session.scale_for(session.OVERLOAD_WAITING) == 2
    assert session.scale_for(session.QUARTER_WAITING - 1) == 2
    assert session.scale_for(session.QUARTER_WAITING) == 4
    assert session.scale_for(1000) == 4
    side = gltutor.screen_side
    assert side({"reduced": False, "scale": 4}) == gltutor.SCREEN_SIZE
    assert side({"reduced": True, "scale": 2}) == gltutor.SCREEN_SIZE // 2
    assert side({"reduced": True, "scale": 4}) == max(gltutor.SCREEN_SIZE // 4,
                                                      gltutor.REDUCED_MIN)
    assert side({"reduced": True, "scale": 64}) == gltutor.REDUCED_MIN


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


def _thresholds(monkeypatch, half, quarter):
    monkeypatch.setattr(session, "OVERLOAD_WAITING", half)
    monkeypatch.setattr(session, "QUARTER_WAITING", quarter)


def test_overload_draws_the_screen_smaller_and_says_so(server, monkeypatch):
    """Thresholds at 0 waiting: every screen frame is drawn at half, then a quarter of the
    side, says so, and shows the same picture as the full-size frame at that size."""
    _thresholds(monkeypatch, 0, 10 ** 6)
    a = Client(server.url)
    try:
        a.hello("light_material")
        half, _ = a.frame("screen")
        assert half["reduced"] and half["width"] == gltutor.SCREEN_SIZE // 2
        assert half["scale"] == 0.5
        _thresholds(monkeypatch, 0, 0)
        q = a.send({"type": "rotate", "view": "screen", "dx": 4, "dy": 0})
        quarter, data = a.frame("screen", q)
        side = max(gltutor.SCREEN_SIZE // 4, gltutor.REDUCED_MIN)
        assert quarter["reduced"] and quarter["width"] == quarter["height"] == side
        assert quarter["scale"] == side / gltutor.SCREEN_SIZE
        small = decode(data).astype(float)
        # the full-size frame of the same state, averaged down to the quarter's side
        _thresholds(monkeypatch, 10 ** 6, 10 ** 6)
        q = a.send({"type": "set", "params": {"material_Se": 10.25}})
        a.frame("screen", q)
        q = a.send({"type": "set", "params": {"material_Se": 10.0}})
        full, data = a.frame("screen", q)
        assert not full["reduced"] and full["width"] == gltutor.SCREEN_SIZE
        k = gltutor.SCREEN_SIZE // side
        big = decode(data).astype(float).reshape(side, k, side, k, 3).mean((1, 3))
        lit = big.max(-1) > 40
        assert lit.mean() > 0.1 and (small.max(-1) > 40).mean() > 0.1
        assert abs(small[lit].mean() - big[lit].mean()) < 20     # the same torus, smaller
    finally:
        a.close()


def test_reduced_frames_come_back_at_full_size(server, monkeypatch):
    """A view last sent at reduced size is drawn again at full size once the line is
    short, with no new message from the page (else a burst would leave small pictures
    until the next drag)."""
    _thresholds(monkeypatch, 0, 0)
    a = Client(server.url)
    try:
        a.hello("light_material")
        q = a.send({"type": "rotate", "view": "screen", "dx": 4, "dy": 0})
        head, _ = a.frame("screen", q)
        assert head["reduced"]
        _thresholds(monkeypatch, 10 ** 6, 10 ** 6)            # the load has gone
        head, _ = a.frame("screen", q, timeout=30)
        while head["reduced"]:
            head, _ = a.frame("screen", q, timeout=30)
        assert head["width"] == gltutor.SCREEN_SIZE and head["seq"] == q
        a.drop()
        with pytest.raises(TimeoutError):                     # and then nothing more
            a.frame("screen", timeout=3 * session.RESTORE_AFTER + 1)
    finally:
        a.close()


def test_unchanged_views_are_not_drawn_or_sent(server, client):
    """A message that leaves a view's picture as it was (a value set to what it is; the
    world camera, which the screen view does not show) sends no frame of it; the frames
    that do come carry the newer seq. A format message asks for the pictures again."""
    client.hello("light_material")
    client.frame("screen")
    client.frame("world")
    ours = [s for s in server.app.state.stats.sessions if s.kind == "light_material"]
    skipped = sum(s.skipped for s in ours)
    q1 = client.send({"type": "set", "params": {"material_Se": 10.0}})     # the default
    q2 = client.send({"type": "set", "params": {"world[0]": 40.0}})        # world view only
    head, _ = client.frame("world", q2)
    assert head["seq"] == q2
    assert sum(s.skipped for s in ours) >= skipped + 1
    q3 = client.send({"type": "set", "params": {"material_Se": 11.0}})
    screen, _ = client.frame("screen", q3)
    frames = [a for k, a, b in client.backlog if k == "frame"]
    assert not [h for h in frames if h["view"] == "screen" and h["seq"] < q3], frames
    assert screen["seq"] == q3 and q1 < q2 < q3
    q4 = client.send({"type": "format", "value": "jpeg"})                  # as it was
    for view in ("screen", "world"):
        assert client.frame(view, q4)[0]["seq"] == q4


def test_every_dragging_client_gets_frames(server, monkeypatch):
    """Fairness: four pages that drag without waiting for frames (as a busy class does)
    each get frames, none starved; with a threshold of one waiting they come reduced."""
    _thresholds(monkeypatch, 1, 3)
    clients = [Client(server.url) for _ in range(4)]
    try:
        for c in clients:
            c.hello("light_material")
        for c in clients:
            c.frame("screen")
            c.frame("world")
            c.drop()
        end = time.monotonic() + 6.0
        while time.monotonic() < end:
            for c in clients:
                c.send({"type": "rotate", "view": "screen", "dx": 3, "dy": 1})
            time.sleep(0.05)
        last = [c.seq for c in clients]
        counts = []
        for c, q in zip(clients, last):
            c.frame("screen", q)                          # the last drag's frame comes
            counts.append(sum(1 for k, a, b in c.backlog if k == "frame"
                              and a["view"] == "screen"))
        assert min(counts) >= 2, counts
        assert max(counts) <= 3 * min(counts) + 2, counts
    finally:
        for c in clients:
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
