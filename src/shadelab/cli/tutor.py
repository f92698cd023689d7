"""``shadelab tutor``: serve the browser tutors on this machine."""

from __future__ import annotations

import sys

__all__ = ["DEFAULT_PORT", "add_parser", "run"]

DEFAULT_PORT = 8765


def add_parser(subparsers):
    """Add the ``tutor`` subcommand to an argparse ``subparsers``."""
    p = subparsers.add_parser(
        "tutor",
        help="the Light & Material, Light Position, Shading and Colour tutors in a browser",
        description="Start a local web server with the tutors; every picture is computed by "
                    "shadelab in Python and sent to the page.")
    p.add_argument("--port", type=int, default=DEFAULT_PORT,
                   help=f"TCP port (default {DEFAULT_PORT}; 0 picks a free one)")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to bind (default 127.0.0.1, this machine only)")
    p.add_argument("--allow-remote", action="store_true",
                   help="allow a --host other than a loopback address (the tutor has no login)")
    p.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                   help="with --allow-remote: a host name the page may be opened by (repeat; "
                        "IP addresses and this machine's name are allowed, other names refused "
                        "against DNS rebinding)")
    p.add_argument("--open", action="store_true", help="open the page in the default browser")
    p.add_argument("--threads", type=int, default=None,
                   help="Numba threads for rendering (default: the CPU count less one, at most 4)")
    return p


def run(args) -> int:
    """Run ``shadelab tutor`` with parsed ``args``; returns the exit status."""
    from ..tutor.server import TutorServer, uvicorn_config

    if not 0 <= args.port <= 65535:
        print(f"shadelab tutor: error: --port must be 0..65535, got {args.port}", file=sys.stderr)
        return 2
    try:
        server = TutorServer(args.host, args.port, allow_remote=args.allow_remote,
                             allow_hosts=args.allow_host)
    except ValueError as e:
        print(f"shadelab tutor: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"shadelab tutor: error: cannot listen on {args.host}:{args.port}: {e.strerror or e}",
              file=sys.stderr)
        return 2
    from ..tutor.session import set_render_threads, warm_up
    if args.threads is not None:
        set_render_threads(args.threads)
    import time
    t0 = time.perf_counter()

    def ready(done, total):                     # the pages say how far it is meanwhile
        if done == total:
            print(f"shadelab tutor: renderer ready ({time.perf_counter() - t0:.1f} s)",
                  flush=True)
    warm_up(progress=ready)
    import uvicorn

    url = server.url
    print(f"shadelab tutor: serving on {url}  (Ctrl-C to stop)")
    for path, name in (("light-material", "Light & Material"), ("light-position", "Light Position"),
                       ("shading", "Shading"), ("color", "Colour")):
        print(f"  {name:<17} {url}{path}")
    sys.stdout.flush()
    if args.open:
        import threading
        import webbrowser
        threading.Timer(0.5, webbrowser.open, args=(url,)).start()
    uv = uvicorn.Server(uvicorn_config(server.app, server.host, server.port))
    try:
        uv.run(sockets=[server.sock])
    except KeyboardInterrupt:
        pass
    finally:
        server.sock.close()
    return 0
