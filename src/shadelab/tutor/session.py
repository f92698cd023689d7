"""One browser tab's tutor: its state, its messages and its render loop.

Messages change the tutor's state at once (on the event loop) and mark the
views they affect as stale. A render loop per socket draws stale views one
at a time on the shared render thread, always from the state as it is when
the frame starts, so a burst of drag messages costs one frame, not a queue
of them: at most one frame per socket is ever in flight, and the latest
parameters win. Sessions take turns on the render thread in the order they
asked (:class:`Turns`: round robin, each session at most one frame a turn),
and a frame's state is read when its turn comes, not when it joined the
queue (:data:`PIPELINE` sessions hold a turn at once). With :data:`OVERLOAD_WAITING` or more
sessions waiting, views that can be (``Tutor.REDUCED``) are drawn at half
the side, with :data:`QUARTER_WAITING` or more at a quarter (never below the
tutor's smallest readable side); the frame says so (``"reduced": true``,
``"scale"``: its side over the full side; the page enlarges it and shows a
notice), and a view whose last frame was reduced is drawn again at the size
the load allows once it has been still for :data:`RESTORE_AFTER` seconds.
A view whose picture would be the same as the one last sent (the tutor's
``view_key``: the values it depends on, its size and format) is neither drawn
nor sent. While a drag keeps the first view (the one being dragged) busy,
the other views are drawn at most every :data:`SECONDARY_INTERVAL` seconds
(times one plus the sessions waiting), and as soon as the drag pauses
(:data:`DRAG_PAUSE`).
"""

from __future__ import annotations

import asyncio
import collections
import io
import json
import logging
import time
from collections.abc import Awaitable, Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np

from .protocol import ProtocolError, frame, parse

__all__ = ["Session", "RENDERER", "encode", "set_render_threads", "warm_up", "warm_up_status"]

log = logging.getLogger("shadelab.tutor")



def default_render_threads() -> int:
    """Numba threads for rendering: one core is left to the browser and the event loop
    (``SHADELAB_TUTOR_THREADS`` overrides)."""
    import os
    env = os.environ.get("SHADELAB_TUTOR_THREADS")
    if env:
        return max(1, int(env))
    return max(1, min(4, (os.cpu_count() or 2) - 1))


def _init_render_thread():
    try:
        import numba
        numba.set_num_threads(min(default_render_threads(), numba.config.NUMBA_NUM_THREADS))
    except Exception:                                 # pragma: no cover
        pass


RENDERER = ThreadPoolExecutor(max_workers=1, thread_name_prefix="shadelab-render",
                              initializer=_init_render_thread)
"""The one thread every tutor draws on (GL contexts and Numba kernels are used from it only)."""

UPLOADS = ThreadPoolExecutor(max_workers=2, thread_name_prefix="shadelab-upload")
"""Threads that wait for uploads' loader processes (see ``GLTutor.load_obj``)."""

JPEG_QUALITY = 85
SECONDARY_INTERVAL = 0.5
"""While the first view is being dragged, the others are drawn at most this often (s)."""
DRAG_PAUSE = 0.12
"""A drag whose last event is older than this (s) has paused: the other views catch up."""


OVERLOAD_WAITING = 3
"""Sessions waiting for the render thread at which frames are drawn at half the side."""
QUARTER_WAITING = 10
"""Sessions waiting at which frames are drawn at a quarter of the side."""
RESTORE_AFTER = 0.5
"""A view last sent at reduced size is drawn again after this long (s) without changes,
at the size the load then allows (so full-size pictures come back after a burst)."""
PIPELINE = 1
"""Sessions holding a turn at once. With 2, the next frame waits on the render thread
behind the one drawing (its state read then, a frame early): measured under load, it
gave no more frames (the render thread is short of CPU, not of work) and later
pictures (drag-to-frame median 146 against 63 ms with 50 clients), so 1."""


def scale_for(waiting: int) -> int:
    """The divisor of a reduced view's side with ``waiting`` sessions in line: 1, 2 or 4."""
    if waiting >= QUARTER_WAITING:
        return 4
    if waiting >= OVERLOAD_WAITING:
        return 2
    return 1


class Turns:
    """Round-robin turns on the render thread for the sessions of one event loop.

    ``async with turns:`` waits for this session's turn. Waiters are woken first
    come, first served, and a session that has drawn joins the back of the line,
    so no session draws twice while another waits. ``depth`` sessions hold a turn
    at once (:data:`PIPELINE`; their frames queue on the one render thread).
    ``waiting`` counts the sessions in line (what overload is measured by)."""

    def __init__(self, depth: int | None = None):
        self.free = PIPELINE if depth is None else depth
        self.line: collections.deque = collections.deque()

    @property
    def waiting(self) -> int:
        return len(self.line)

    async def __aenter__(self):
        if self.free > 0 and not self.line:
            self.free -= 1
            return self
        fut = asyncio.get_running_loop().create_future()
        self.line.append(fut)
        try:
            await fut
        except asyncio.CancelledError:
            if fut.done() and not fut.cancelled():
                self._release()                 # handed the turn as we were cancelled
            else:
                self.line.remove(fut)
            raise
        return self

    async def __aexit__(self, *exc):
        self._release()
        return False

    def _release(self):
        while self.line:
            fut = self.line.popleft()
            if not fut.done():
                fut.set_result(None)            # the turn passes straight to the next in line
                return
        self.free += 1

    @property
    def overloaded(self) -> bool:
        return self.waiting >= OVERLOAD_WAITING

    @property
    def scale(self) -> int:
        return scale_for(self.waiting)


_TURNS: dict = {}


def turns() -> Turns:
    """The :class:`Turns` of the running event loop."""
    loop = asyncio.get_running_loop()
    t = _TURNS.get(loop)
    if t is None:
        for old in [k for k in _TURNS if k.is_closed()]:
            del _TURNS[old]
        t = _TURNS[loop] = Turns()
    return t


def release_memory() -> bool:
    """Give the C heap's free pages back to the system (glibc ``malloc_trim``); False
    where there is no glibc.

    A closed session's framebuffers and display lists are freed when it closes
    (by reference count: nothing of a session may sit in a reference cycle, or
    it waits for Python's next full collection, as ~16 MB a page once did), but
    glibc may keep the pages: after it frees one large ``mmap``-ed array it
    raises its ``mmap`` threshold, so the next frames' 1-3 MB arrays come from
    the heap arenas of the render and Numba threads, whose free space it does
    not return by itself."""
    global _TRIM
    if _TRIM is None:
        try:
            import ctypes
            _TRIM = ctypes.CDLL("libc.so.6").malloc_trim
        except (OSError, AttributeError):
            _TRIM = False
    if not _TRIM:
        return False
    _TRIM(0)
    return True


_TRIM = None
M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD = 256 * 1024
"""Arrays from this size (bytes) always get pages of their own (see :func:`fix_mmap_threshold`)."""


def fix_mmap_threshold() -> bool:
    """Keep glibc's ``mmap`` threshold at :data:`MMAP_THRESHOLD` (``mallopt``), so that
    framebuffers and per-frame arrays are mapped and unmapped by themselves instead
    of fragmenting the heap once the threshold has drifted up; False without glibc."""
    try:
        import ctypes
        return bool(ctypes.CDLL("libc.so.6").mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD))
    except (OSError, AttributeError):
        return False


SWITCH_INTERVAL = 0.0005
"""Seconds the render thread may hold the GIL while the event loop waits for it
(``sys.setswitchinterval``; Python's default is 0.005)."""


def fix_switch_interval() -> None:
    """Let the event loop take the GIL back from the render thread within
    :data:`SWITCH_INTERVAL`. Every socket read, write and ``epoll`` change releases the
    GIL; with Python's default of 5 ms the loop waited that long for it again behind a
    frame's Python work, some 3000 times a second with 50 pages dragging (a profile of
    10 pages: 1.6 s of its 19 s in ``recv`` and 1.8 s in ``epoll`` register/unregister,
    calls of microseconds)."""
    import sys
    if sys.getswitchinterval() > SWITCH_INTERVAL:
        sys.setswitchinterval(SWITCH_INTERVAL)


def set_render_threads(n: int) -> None:
    """Use ``n`` Numba threads for the kernels the render thread runs."""
    import numba
    n = max(1, min(int(n), numba.config.NUMBA_NUM_THREADS))
    RENDERER.submit(numba.set_num_threads, n).result()


def encode(rgb: np.ndarray, fmt: str) -> tuple[bytes, str]:
    """(H, W, 3) uint8 -> (file bytes, MIME type), with Pillow."""
    from PIL import Image
    buf = io.BytesIO()
    img = Image.fromarray(rgb, "RGB")
    if fmt == "png":
        img.save(buf, "PNG", compress_level=1)
        return buf.getvalue(), "image/png"
    img.save(buf, "JPEG", quality=JPEG_QUALITY, subsampling="4:2:0")
    return buf.getvalue(), "image/jpeg"


WARM_UP_ORDER = ("light_material", "shading", "color")
"""The tutors :func:`warm_up` draws, most likely first (the index page opens the first)."""


_WARM_UP = {"active": False, "fraction": 1.0, "tutor": None}


def warm_up_status() -> dict:
    """How far :func:`warm_up` is: ``{"active": bool, "fraction": 0..1, "tutor":
    the kind being warmed or None}`` (the page shows "preparing the renderer, 40 %"
    from it until its first frame arrives)."""
    return dict(_WARM_UP)


def warm_up(kinds: Sequence[str] = WARM_UP_ORDER,
            progress: Callable[[str], Any] | None = None) -> None:
    """Draw one small frame of each tutor of ``kinds`` on the render thread, in the
    background, so that a page does not wait for kernels to load. One tutor per
    task, each submitted behind what is queued by then: a page that asks for its
    frame waits for at most the one tutor being warmed, not for all of them.
    :func:`warm_up_status` reports how far it is after each view drawn, and
    ``progress(done, total)``, if given, is called then too (views of all kinds)."""
    kinds = list(kinds)
    n = len(kinds)
    if not n:
        return
    _WARM_UP.update(active=True, fraction=0.0, tutor=kinds[0])

    def step(i, j, views):
        _WARM_UP["fraction"] = (i + j / max(views, 1)) / n
        if progress is not None:
            progress(round(1000 * _WARM_UP["fraction"]), 1000)

    def run():
        i = n - len(kinds)
        kind = kinds.pop(0)
        _WARM_UP["tutor"] = kind
        try:
            t = make_tutor(kind)
            job = t.job(set(t.VIEWS))
            for j, view in enumerate(t.VIEWS, 1):
                t.render(job, view)
                step(i, j, len(t.VIEWS))
            t.close()
        except Exception:                        # a warm-up is only a head start
            log.debug("warm-up of %s failed", kind, exc_info=True)
        step(i + 1, 0, 1)
        if kinds:
            RENDERER.submit(run)                 # behind any page's frame queued meanwhile
        else:
            _WARM_UP.update(active=False, fraction=1.0, tutor=None)
    RENDERER.submit(run)


def make_tutor(kind: str):
    if kind in ("light_material", "light_position"):
        from .gltutor import GLTutor
        return GLTutor(kind)
    if kind == "shading":
        from .shading import ShadingTutor
        return ShadingTutor()
    if kind == "color":
        from .colortutor import ColorTutor
        return ColorTutor()
    raise ValueError(f"unknown tutor {kind!r}")


def _draw(tutor, job, view, fmt):
    """Render thread: one view -> (header fields, bytes)."""
    t0 = time.perf_counter()
    rgb = tutor.render(job, view)
    t1 = time.perf_counter()
    data, mime = encode(rgb, fmt)
    t2 = time.perf_counter()
    return {"view": view, "mime": mime, "width": int(rgb.shape[1]), "height": int(rgb.shape[0]),
            "render_ms": round(1000 * (t1 - t0), 2), "encode_ms": round(1000 * (t2 - t1), 2)}, data


class Session:
    """A connected page. ``send_text``/``send_bytes`` are the socket's coroutines."""

    def __init__(self, send_text: Callable[[str], Awaitable[Any]],
                 send_bytes: Callable[[bytes], Awaitable[Any]], registry: Any = None) -> None:
        self.send_text = send_text
        self.send_bytes = send_bytes
        self.registry = registry
        self.tutor = None
        self.kind = None
        self.format = "jpeg"
        self.stale: set = set()
        self.state_stale = False
        self.drawn_at: dict = {}
        self.input_at = -1e9             # when the dragged view last had input
        self._later = None
        self.last_input = 0.0
        self.code_shape = None
        self.first_view = None
        self.seq = 0
        self.wake = asyncio.Event()
        self.inflight = None
        self.frames = 0
        self.skipped = 0                 # views not drawn: the same picture as last sent
        self.sent_keys: dict = {}        # view -> view_key of the picture last sent
        self.sent_scale: dict = {}       # view -> the divisor of its side it was last sent at
        self.epoch = 0                   # part of every key: a format message renews it
        self._restore = None
        self.closed = False

    # -- messages ------------------------------------------------------------------------
    async def error(self, message: str, seq: int | None = None) -> None:
        await self.send_text(json.dumps({"type": "error", "message": message, "seq": seq}))

    async def receive(self, data: str | bytes) -> None:
        """Handle one message from the page; a bad one gets an error reply."""
        seq = None
        try:
            msg = parse(data)
            seq = msg.get("seq")
            await self._dispatch(msg)
        except ProtocolError as e:
            await self.error(str(e), e.seq if e.seq is not None else seq)
        except ValueError as e:
            await self.error(str(e), seq)
        except Exception as e:                    # never let one message end the socket
            log.exception("tutor message failed")
            await self.error(f"internal error: {type(e).__name__}: {e}", seq)

    def _mark(self, views, first=None):
        if views:
            self.stale |= set(views)
            if first:
                self.first_view = first
                self.input_at = time.perf_counter()
        self.state_stale = True
        self.wake.set()

    async def _dispatch(self, msg):
        kind = msg["type"]
        seq = msg.get("seq")
        if kind == "ping":
            await self.send_text(json.dumps({"type": "pong", "seq": seq}))
            return
        if kind == "hello":
            if self.tutor is not None:
                self._close_tutor()
            self.tutor = make_tutor(msg["tutor"])
            self.kind = msg["tutor"]
            self.stale = set()
            self.sent_keys = {}
            self.sent_scale = {}
            self.code_shape = None
            await self.send_text(json.dumps({"type": "hello", "tutor": self.kind,
                                             "specs": self.tutor.specs(), **self.tutor.meta(),
                                             "seq": seq}))
            self._advance(seq)
            self._mark(self.tutor.VIEWS)
            return
        if self.tutor is None:
            raise ProtocolError("send a hello message first", seq)
        t = self.tutor
        if kind == "set":
            views = t.set(msg["params"])
            first = None
        elif kind == "rotate":
            views = t.rotate(msg["view"], float(msg["dx"]), float(msg["dy"]))
            first = msg["view"]
        elif kind == "click":
            views = t.click(msg["view"], float(msg["u"]), float(msg["v"]))
            first = msg["view"]
        elif kind == "model":
            views = t.set_model(msg["name"])
            first = None
        elif kind == "preset":
            views = t.preset(msg["name"])
            first = None
        elif kind == "page":
            views = t.set_page(msg["name"])
            first = None
        elif kind == "reset":
            views = t.reset()
            first = None
        elif kind == "obj":
            loop = asyncio.get_running_loop()
            # not on the render thread: the upload's own worker process does the work
            views = await loop.run_in_executor(UPLOADS, t.load_obj, msg["name"], msg["text"])
            first = None
        elif kind == "script":
            text = t.script()
            await self.send_text(json.dumps({"type": "script", "text": text, "seq": seq}))
            return
        elif kind == "format":
            self.format = msg["value"]
            self.epoch += 1                       # the page asks for its pictures again
            views = set(t.VIEWS)
            first = None
        else:                                      # pragma: no cover (parse() refuses it)
            raise ProtocolError(f"unknown type {kind!r}", seq)
        self._advance(seq)
        self._mark(views, first)

    def _advance(self, seq):
        if seq is not None:
            self.seq = max(self.seq, seq)
        self.last_input = time.perf_counter()

    # -- frames ---------------------------------------------------------------------------
    def _order(self):
        order = list(self.tutor.VIEWS)
        first = [v for v in self.tutor.primary(self.first_view) if v in order]
        order = first + [v for v in order if v not in first]
        return [v for v in order if v in self.stale]

    async def render_loop(self) -> None:
        loop = asyncio.get_running_loop()
        while True:
            await self.wake.wait()
            self.wake.clear()
            if self.tutor is None:
                continue
            if self.state_stale:
                self.state_stale = False
                state = self.tutor.state()
                code = state.get("code")
                if code is not None:
                    # the page redraws the numbers from the values; the lines only
                    # travel when the program's text around them changed
                    shape = json.dumps([[p if isinstance(p, str) else p[:2] for p in line]
                                        for line in code])
                    if shape == self.code_shape:
                        del state["code"]
                    self.code_shape = shape
                await self.send_text(json.dumps({"type": "state", "seq": self.seq, **state}))
            views = self._order()
            if not views:
                continue
            self.stale -= set(views)
            tutor = self.tutor
            job = None
            primary = set(tutor.primary(self.first_view)) if self.first_view else set()
            deferred = set()
            turn = turns()
            for view in views:
                now = time.perf_counter()
                dragging = bool(primary & self.stale) or now - self.input_at < DRAG_PAUSE
                # with others waiting for the render thread, the dragged views come first:
                # the others wait a turn of the whole line more
                interval = SECONDARY_INTERVAL * (1 + turn.waiting)
                if (primary and view not in primary and dragging
                        and now - self.drawn_at.get(view, -1e9) < interval):
                    # the first view is being dragged: keep drawing it, and this one
                    # when the drag pauses (or SECONDARY_INTERVAL has passed)
                    deferred.add(view)
                    continue
                if self._same_as_sent(tutor, tutor.job({view}), view, fmt=self.format,
                                      scale=turn.scale):
                    self.skipped += 1              # nothing it shows has changed
                    continue
                async with turn:
                    if tutor is not self.tutor:
                        break
                    if job is None:                # the state as it is now, when the turn came
                        seq, fmt, since = self.seq, self.format, self.last_input
                        job = tutor.job(set(views))
                        job["scale"] = turn.scale
                        job["reduced"] = job["scale"] > 1
                    if self._same_as_sent(tutor, job, view, fmt):
                        self.skipped += 1
                        continue
                    key = self._key(tutor, job, view, fmt)
                    self.drawn_at[view] = time.perf_counter()
                    self.inflight = loop.run_in_executor(RENDERER, _draw, tutor, job, view, fmt)
                    try:
                        header, data = await self.inflight
                    except Exception as e:         # a frame that fails is reported, not fatal
                        if not isinstance(e, ValueError):
                            log.exception("tutor frame failed")
                        await self.error(f"{view}: {type(e).__name__}: {e}", seq)
                        continue
                    finally:
                        self.inflight = None
                if tutor is not self.tutor:
                    break
                reduced = bool(job.get("reduced")) and view in tutor.REDUCED
                header["reduced"] = reduced
                full = tutor.full_width(view) if reduced else None
                header["scale"] = round(header["width"] / full, 4) if full else 1.0
                header["seq"] = seq
                # from the newest message in this frame to its bytes leaving (ms)
                header["server_ms"] = round(1000 * (time.perf_counter() - since), 2)
                await self.send_bytes(frame(header, data))
                self.sent_keys[view] = key
                self.sent_scale[view] = job["scale"] if reduced else 1
                self.frames += 1
                if reduced:
                    self._restore_later()
            if deferred:
                self.stale |= deferred
                if self._later is not None:
                    self._later.cancel()
                self._later = loop.call_later(DRAG_PAUSE, self.wake.set)
            if self.stale - deferred:
                self.wake.set()

    def _key(self, tutor, job, view, fmt):
        key = tutor.view_key(job, view)
        return None if key is None else (key, fmt, self.epoch)

    def _same_as_sent(self, tutor, job, view, fmt, scale=None):
        """Whether ``view`` drawn from ``job`` (at reduced ``scale``, if given) is the
        picture last sent."""
        if scale is not None:
            job["scale"] = scale
            job["reduced"] = scale > 1
        key = self._key(tutor, job, view, fmt)
        return key is not None and self.sent_keys.get(view) == key

    def _restore_later(self):
        """Mark the reduced views stale again in RESTORE_AFTER s (they are drawn then if the
        load allows a larger size; otherwise the key check skips them and this repeats)."""
        if self._restore is not None:
            self._restore.cancel()

        def again():
            self._restore = None
            if self.closed or self.tutor is None:
                return
            small = [v for v, scale in self.sent_scale.items() if scale > 1]
            if small:
                self.stale |= set(small)
                self.wake.set()
                self._restore_later()
        self._restore = asyncio.get_running_loop().call_later(RESTORE_AFTER, again)

    # -- teardown -------------------------------------------------------------------------
    def _close_tutor(self):
        t, self.tutor = self.tutor, None
        if t is None:
            return
        fut = self.inflight

        def close(_f=None):
            t.close()
            UPLOADS.submit(release_memory)      # off the event loop: it walks the heap
        if fut is not None and not fut.done():
            fut.add_done_callback(close)                     # after the frame in flight
        else:
            close()

    def close(self) -> None:
        self.closed = True
        if self._later is not None:
            self._later.cancel()
        if self._restore is not None:
            self._restore.cancel()
            self._restore = None
        self._close_tutor()
