"""The tutor's web server: Starlette routes, the WebSocket, and a runner for scripts and tests.

Routes::

    /  /light-material  /light-position  /shading  /color   the page (static/index.html)
    /static/...                                            its scripts, styles, pictures
    /api/status                                            JSON: open sessions, frames in flight,
                                                           how far the renderer's warm-up is
    /ws                                                    the tutor socket (see protocol.py)

The server binds to 127.0.0.1 unless told otherwise; binding anywhere else
must be asked for with ``allow_remote=True`` (``--allow-remote``), since the
tutor has no login. Requests whose Host is a name other than this server's
(DNS rebinding: a page on evil.example whose name now resolves here) are
refused on every bind: a loopback bind answers loopback names only, a remote
one also IP addresses, this machine's name and the names given with
``--allow-host``. WebSocket handshakes from another origin are refused too.
"""

from __future__ import annotations

import asyncio
import ipaddress
import logging
import socket
import threading
from collections.abc import Sequence
from pathlib import Path

from starlette.applications import Starlette
from starlette.responses import FileResponse, JSONResponse, PlainTextResponse, Response
from starlette.routing import Route, WebSocketRoute
from starlette.websockets import WebSocket, WebSocketDisconnect

from .protocol import MAX_OBJ_MESSAGE
from .session import Session

__all__ = ["create_app", "TutorServer", "check_host", "STATIC", "PAGES"]

log = logging.getLogger("shadelab.tutor")

STATIC = Path(__file__).with_name("static")
PAGES = {"/": "light_material", "/light-material": "light_material",
         "/light-position": "light_position", "/shading": "shading", "/color": "color"}
_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
          ".css": "text/css; charset=utf-8", ".png": "image/png", ".svg": "image/svg+xml",
          ".ico": "image/x-icon", ".json": "application/json"}
_LOOPBACK_NAMES = {"localhost", "127.0.0.1", "::1", "[::1]"}
_HEADERS = {"Cache-Control": "no-cache", "X-Content-Type-Options": "nosniff",
            "Referrer-Policy": "no-referrer",
            "Content-Security-Policy": "default-src 'self'; img-src 'self' blob: data:; "
                                       "connect-src 'self'; style-src 'self' 'unsafe-inline'; "
                                       "script-src 'self'; "
                                       "frame-ancestors 'none'"}


def is_loopback(host: str) -> bool:
    if host in _LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def check_host(host: str, allow_remote: bool = False) -> str:
    """The host to bind, or ValueError for a non-loopback one not explicitly allowed."""
    if not isinstance(host, str) or not host:
        raise ValueError("host: expected an address such as 127.0.0.1")
    if not is_loopback(host) and not allow_remote:
        raise ValueError(f"refusing to serve on {host!r}: the tutor has no login, so it binds "
                         "to the loopback address only; pass --allow-remote (allow_remote=True) "
                         "to serve other machines")
    return host


def _host_name(value: str) -> str:
    """'127.0.0.1:8000' -> '127.0.0.1', '[::1]:80' -> '::1'."""
    value = value.strip().lower()
    if value.startswith("["):
        return value[1:value.find("]")] if "]" in value else value
    return value.rsplit(":", 1)[0] if value.count(":") == 1 else value


class Stats:
    def __init__(self):
        self.sessions: set = set()
        self.frames = 0

    def json(self):
        from .session import warm_up_status
        return {"sessions": len(self.sessions),
                "in_flight": sum(1 for s in self.sessions if s.inflight is not None),
                "frames": self.frames + sum(s.frames for s in self.sessions),
                "warm_up": warm_up_status()}


def _is_ip(name: str) -> bool:
    try:
        ipaddress.ip_address(name)
        return True
    except ValueError:
        return False


def create_app(*, loopback_only: bool = True, allowed_hosts: Sequence[str] = (),
               model: dict | None = None) -> Starlette:
    """The tutor application. Requests (and WebSocket handshakes) are answered only
    when their Host names this server: a loopback name, and with ``loopback_only``
    False also an IP address, this machine's host name or one of ``allowed_hosts``.
    Any other name is what a DNS-rebinding page sends, so it is refused in every
    mode. ``model``: ``{"name": "x.obj", "text": ...}`` served at ``/api/model``
    (``shadelab view``: a page opened with ``?model`` loads it)."""
    from .session import fix_mmap_threshold, fix_switch_interval
    fix_mmap_threshold()
    fix_switch_interval()
    stats = Stats()
    static_root = STATIC.resolve()
    allowed = {h.lower() for h in allowed_hosts}
    if not loopback_only:
        allowed |= {socket.gethostname().lower(), socket.getfqdn().lower()}

    def host_ok(headers) -> bool:
        name = _host_name(headers.get("host", ""))
        if is_loopback(name):
            return True
        return not loopback_only and (_is_ip(name) or name in allowed)

    async def page(request):
        if not host_ok(request.headers):
            return PlainTextResponse("bad Host header", status_code=400)
        return FileResponse(static_root / "index.html", headers=_HEADERS,
                            media_type=_TYPES[".html"])

    async def static(request):
        if not host_ok(request.headers):
            return PlainTextResponse("bad Host header", status_code=400)
        rel = request.path_params["path"]
        parts = rel.replace("\\", "/").split("/")
        if any(p in ("", ".", "..") or p.startswith(".") or ":" in p for p in parts):
            return PlainTextResponse("not found", status_code=404)
        try:                                   # a name too long, a NUL: not a file of ours
            target = (static_root / Path(*parts)).resolve()
            if static_root not in target.parents or not target.is_file():
                return PlainTextResponse("not found", status_code=404)
        except (OSError, ValueError):
            return PlainTextResponse("not found", status_code=404)
        kind = _TYPES.get(target.suffix.lower())
        if kind is None:
            return PlainTextResponse("not found", status_code=404)
        return FileResponse(target, headers=_HEADERS, media_type=kind)

    async def status(request):
        if not host_ok(request.headers):
            return PlainTextResponse("bad Host header", status_code=400)
        return JSONResponse(stats.json(), headers={"Cache-Control": "no-store"})

    async def model_file(request):
        if not host_ok(request.headers):
            return PlainTextResponse("bad Host header", status_code=400)
        if model is None:
            return PlainTextResponse("no model", status_code=404)
        return JSONResponse(model, headers={"Cache-Control": "no-store"})

    async def favicon(request):
        return Response(status_code=204)

    async def ws_endpoint(ws: WebSocket):
        origin = ws.headers.get("origin")
        host = ws.headers.get("host", "")
        if not host_ok(ws.headers) or (origin is not None and
                                       origin.split("://", 1)[-1].lower() != host.lower()):
            await ws.close(code=1008)
            return
        await ws.accept()
        lock = asyncio.Lock()

        async def send_text(text):
            async with lock:
                await ws.send_text(text)

        async def send_bytes(data):
            async with lock:
                await ws.send_bytes(data)

        session = Session(send_text, send_bytes, stats)
        stats.sessions.add(session)
        renderer = asyncio.create_task(session.render_loop())
        try:
            while True:
                msg = await ws.receive()
                if msg["type"] == "websocket.disconnect":
                    break
                if msg.get("text") is not None:
                    await session.receive(msg["text"])
                else:
                    await session.receive(msg.get("bytes") or b"")
                if renderer.done():
                    break
        except (WebSocketDisconnect, RuntimeError, OSError):
            pass
        finally:
            renderer.cancel()
            # waited for, not awaited: awaiting re-raises the loop's end (cancelled, or a
            # send on a closed socket) through this frame, and the exception's traceback
            # then holds this frame, whose `renderer` holds the exception: a cycle that
            # kept the closed session until the cyclic collector ran
            try:
                await asyncio.wait([renderer])
            finally:                              # the server itself may be cancelling us
                if renderer.done() and not renderer.cancelled():
                    renderer.exception()          # retrieved: no "never retrieved" log
                session.close()
                stats.frames += session.frames
                stats.sessions.discard(session)

    routes = [Route(p, page) for p in PAGES]
    routes += [Route("/static/{path:path}", static), Route("/api/status", status),
               Route("/api/model", model_file),
               Route("/favicon.ico", favicon), WebSocketRoute("/ws", ws_endpoint)]
    app = Starlette(routes=routes)
    app.state.stats = stats
    return app


def uvicorn_config(app, sock_host: str, port: int, **kw):
    import uvicorn
    return uvicorn.Config(app, host=sock_host, port=port, log_level=kw.pop("log_level", "warning"),
                          ws_max_size=MAX_OBJ_MESSAGE + 4096, ws_per_message_deflate=False,
                          lifespan="off", access_log=False, **kw)


class TutorServer:
    """Runs the tutor on a background thread (for scripts, tests and benchmarks).

    The tutors draw on one render thread (``shadelab.tutor.session.RENDERER``).
    :mod:`shadelab.gl` has one current context per process, so in a process that
    runs a server, run other ``shadelab.gl`` code on that thread too
    (``RENDERER.submit(fn)``), as ``tests/tutor`` does.

    >>> with TutorServer() as server:            # doctest: +SKIP
    ...     print(server.url)
    http://127.0.0.1:41233/
    """

    def __init__(self, host: str = "127.0.0.1", port: int = 0, allow_remote: bool = False,
                 allow_hosts: Sequence[str] = (), model: dict | None = None) -> None:
        self.host = check_host(host, allow_remote)
        family = socket.AF_INET6 if ":" in self.host else socket.AF_INET
        # IPPROTO_TCP, so that asyncio turns Nagle off on each connection (TCP_NODELAY):
        # otherwise a frame after a state message waits for a delayed ACK
        self.sock = socket.socket(family, socket.SOCK_STREAM, socket.IPPROTO_TCP)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.sock.bind((self.host.strip("[]"), port))
        self.sock.listen(128)                   # connections wait until the server runs
        self.port = self.sock.getsockname()[1]
        self.app = create_app(loopback_only=is_loopback(self.host), allowed_hosts=allow_hosts,
                              model=model)
        self._server = None
        self._thread = None

    @property
    def url(self) -> str:
        h = f"[{self.host.strip('[]')}]" if ":" in self.host else self.host
        return f"http://{h}:{self.port}/"

    def start(self) -> "TutorServer":
        import uvicorn
        config = uvicorn_config(self.app, self.host, self.port)
        self._server = uvicorn.Server(config)
        self._thread = threading.Thread(target=self._server.run, kwargs={"sockets": [self.sock]},
                                        daemon=True, name="shadelab-tutor")
        self._thread.start()
        import time
        for _ in range(500):
            if self._server.started:
                break
            if not self._thread.is_alive():
                raise RuntimeError("tutor server failed to start")
            time.sleep(0.01)
        return self

    def stop(self) -> None:
        if self._server is not None:
            self._server.should_exit = True
            self._thread.join(timeout=10)
            self._server = None
        try:
            self.sock.close()
        except OSError:
            pass

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()
        return False
