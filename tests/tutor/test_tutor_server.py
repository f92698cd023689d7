"""The tutor server over real sockets: bad messages, closed sockets, static files, binding."""

import json
import socket
import time

import numpy as np
import pytest

from tests.tutor.tutor_helpers import Client, decode


def _status(server):
    import httpx
    return httpx.get(server.url + "api/status", timeout=10).json()


def test_pages_and_static_files(server):
    import httpx
    for path in ("", "light-material", "light-position", "shading", "color"):
        r = httpx.get(server.url + path, timeout=10)
        assert r.status_code == 200 and "tutor.js" in r.text
        assert r.headers["content-type"].startswith("text/html")
        assert "default-src 'self'" in r.headers["content-security-policy"]
    r = httpx.get(server.url + "static/tutor.js", timeout=10)
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/javascript")
    assert httpx.get(server.url + "static/nope.js", timeout=10).status_code == 404


def _raw_get(server, target, host=None):
    with socket.create_connection(("127.0.0.1", server.port), timeout=10) as s:
        s.sendall(f"GET {target} HTTP/1.1\r\nHost: {host or f'127.0.0.1:{server.port}'}\r\n"
                  "Connection: close\r\n\r\n".encode())
        data = b""
        while chunk := s.recv(65536):
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    return int(head.split()[1]), body


@pytest.mark.parametrize("target", [
    "/static/../server.py", "/static/..%2fserver.py", "/static/%2e%2e/server.py",
    "/static/%2e%2e%2f%2e%2e%2f__init__.py", "/static/../../../../etc/passwd",
    "/static/%2e%2e%2f%2e%2e%2f%2e%2e%2f%2e%2e%2f%2e%2e%2fetc%2fpasswd", "/static//etc/passwd",
    "/static/.%2e/server.py", "/static/..\\server.py", "/static/%5c..%5cserver.py",
    "/static/./tutor.js/../../server.py", "/../src/shadelab/tutor/server.py",
    "/static/.hidden", "/static/C:/Windows/win.ini",
    "/static/" + "a" * 8000 + ".js", "/static/tutor%00.js", "/static/%00",
])
def test_static_files_refuse_path_traversal(server, target):
    status, body = _raw_get(server, target)
    assert status in (400, 404), (target, status)
    assert b"import" not in body and b"root:" not in body


def test_requests_for_another_host_are_refused(server):
    # a page on another site resolving its name to 127.0.0.1 (DNS rebinding)
    status, _ = _raw_get(server, "/", host="evil.example:80")
    assert status == 400
    status, _ = _raw_get(server, "/", host=f"localhost:{server.port}")
    assert status == 200


def test_websocket_from_another_origin_is_refused(server):
    from websockets.exceptions import InvalidStatus
    with pytest.raises((InvalidStatus, OSError, Exception)) as e:
        c = Client(server.url, origin="http://evil.example")
        c.hello("color")
    assert "403" in str(e.value) or "1008" in str(e.value) or "closed" in str(e.value).lower()


def test_bad_messages_get_an_error_reply_and_the_server_keeps_serving(server, client):
    client.send_raw("{not json")
    assert "not JSON" in client.text("error")["message"]
    client.send_raw(json.dumps({"type": "set", "params": {"a": 1}}))
    assert "hello" in client.text("error")["message"]
    client.hello("light_material")
    head, _ = client.frame("screen")
    bad = [
        ({"type": "set", "params": {"material_Kd[0]": 7}}, "out of range"),
        ({"type": "set", "params": {"light_pos": [1, 2]}}, "list of 4"),
        ({"type": "set", "params": {"spot_cutoff": 120}}, "0..90 or 180"),
        ({"type": "set", "params": {"no_such": 1}}, "unknown parameter"),
        ({"type": "set", "params": {"material_Se": "shiny"}}, "a number"),
        ({"type": "model", "name": "bunny"}, "model: expected one of"),
        ({"type": "preset", "name": "unobtainium"}, "unknown material"),
        ({"type": "page", "name": "nope"}, "page: expected one of"),
        ({"type": "rotate", "view": "screen", "dx": "x", "dy": 0}, "rotate.dx"),
        ({"type": "click", "view": "diagram", "u": 0.5, "v": 0.5}, "not part of"),
        ({"type": "obj", "name": "../../evil.txt", "text": "v 0 0 0"}, ".obj"),
        ({"type": "obj", "name": "broken.obj", "text": "v 0 0\nf 1 2 3\n"}, "broken.obj"),
    ]
    for msg, says in bad:
        seq = client.send(msg)
        err = client.text("error", seq)
        assert says in err["message"] and err["seq"] == seq, (msg, err)
    # oversized, binary and deeply nested messages
    client.send_raw(json.dumps({"type": "set", "params": {"x": "y" * 100_000}}))
    assert "too large" in client.text("error")["message"]
    client.send_raw(b"\x89PNG")
    assert "binary" in client.text("error")["message"]
    client.send_raw("[" * 50_000)
    assert "not JSON" in client.text("error")["message"]
    # a bad set changes nothing, even the values beside the bad one
    seq = client.send({"type": "set", "params": {"material_Se": 50, "material_Ka[0]": 9}})
    client.text("error", seq)
    seq = client.send({"type": "set", "params": {"material_Ks[0]": 0.9}})
    st = client.text("state", seq)
    assert st["values"]["material_Se"] == 10.0 and st["values"]["material_Ks"][0] == 0.9
    head, _ = client.frame("screen", seq)
    assert head["seq"] >= seq
    # and a fresh connection is served too
    other = Client(server.url)
    try:
        other.hello("color")
        other.frame("diagram")
    finally:
        other.close()


def test_socket_closed_mid_frame_is_cleaned_up(server):
    base = _status(server)["sessions"]
    for _ in range(3):
        c = Client(server.url)
        c.send({"type": "hello", "tutor": "light_material"})
        c.send({"type": "rotate", "view": "screen", "dx": 30, "dy": 5})
        time.sleep(0.05)                    # the first frame is being drawn
        c.ws.socket.close()                 # no close handshake: a vanished tab
    end = time.monotonic() + 60
    while time.monotonic() < end:
        st = _status(server)
        if st["sessions"] == base and st["in_flight"] == 0:
            break
        time.sleep(0.1)
    assert st["sessions"] == base and st["in_flight"] == 0, st
    c = Client(server.url)
    try:
        c.hello("light_position")
        head, data = c.frame("screen")
        assert decode(data).shape == (512, 512, 3)
    finally:
        c.close()


def test_two_sockets_have_their_own_state(server):
    a, b = Client(server.url), Client(server.url)
    try:
        a.hello("light_material")
        b.hello("light_material")
        a.frame("screen")
        _, before = b.frame("screen")
        seq = a.send({"type": "preset", "name": "ruby"})
        st = a.text("state", seq)
        assert st["values"]["material_Kd"][:3] == [0.61, 0.04, 0.04]
        a.frame("screen", seq)
        seq_b = b.send({"type": "ping"})
        b.text("pong", seq_b)
        seq_b = b.send({"type": "format", "value": "jpeg"})
        st_b = b.text("state", seq_b)
        assert st_b["values"]["material_Kd"][:3] == [0.43, 0.47, 0.54]
        _, after = b.frame("screen", seq_b)
        assert np.abs(decode(after).astype(int) - decode(before).astype(int)).max() <= 8
    finally:
        a.close()
        b.close()


def test_drag_bursts_do_not_queue_frames(server, client):
    """Thirty drag messages at once are answered by a few frames, the last with the last seq."""
    client.hello("light_material")
    client.frame("screen")
    client.frame("world")
    last = 0
    for k in range(30):
        last = client.send({"type": "rotate", "view": "screen", "dx": 3, "dy": 1})
    frames = []
    while True:
        head, _ = client.frame("screen")
        frames.append(head["seq"])
        if head["seq"] >= last:
            break
    assert len(frames) <= 6, frames
    st = client.text("state", last)
    assert st["values"]["spin"] == [20.0 + 15.0, -30.0 + 45.0]


def test_non_loopback_bind_needs_to_be_asked_for():
    from shadelab.tutor.server import TutorServer, check_host
    for host in ("0.0.0.0", "::", "192.168.1.10", "example.org"):
        with pytest.raises(ValueError, match="allow-remote"):
            TutorServer(host, 0)
    for host in ("127.0.0.1", "localhost", "::1", "127.0.0.2"):
        assert check_host(host) == host
    assert check_host("0.0.0.0", allow_remote=True) == "0.0.0.0"


def test_cli_refuses_non_loopback_and_prints_the_url(capsys):
    import argparse

    from shadelab.tutor import cli
    p = argparse.ArgumentParser()
    sub = p.add_subparsers(dest="command")
    cli.add_parser(sub)
    args = p.parse_args(["tutor", "--host", "0.0.0.0", "--port", "0"])
    assert cli.run(args) == 2
    assert "--allow-remote" in capsys.readouterr().err
    args = p.parse_args(["tutor", "--port", "70000"])
    assert cli.run(args) == 2
    from shadelab.cli import build_parser
    args = build_parser().parse_args(["tutor", "--port", "0", "--open"])
    assert args.command == "tutor" and args.open and args.host == "127.0.0.1"


def test_shadelab_tutor_command_serves_and_prints_the_url():
    import os
    import subprocess
    import sys

    import httpx
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [os.path.join(os.path.dirname(__file__), "..", "..", "src"),
         os.environ.get("PYTHONPATH", "")]))
    p = subprocess.Popen([sys.executable, "-m", "shadelab.cli", "tutor", "--port", "0"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        line = p.stdout.readline()
        assert line.startswith("shadelab tutor: serving on http://127.0.0.1:"), line
        url = line.split()[4]
        r = httpx.get(url + "shading", timeout=30)
        assert r.status_code == 200 and "tutor.js" in r.text
    finally:
        p.terminate()
        p.wait(timeout=30)


def test_an_upload_never_reads_a_file_the_client_did_not_send(server, client, tmp_path):
    """An OBJ naming a server file in ``mtllib`` (absolute, or ``..``) used to have it
    opened and its offending lines quoted in the error reply."""
    secret = tmp_path / "secret.mtl"
    secret.write_text("newmtl x\nKd TOKEN-5f2c not numbers\n")
    client.hello("light_material")
    tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    for ref in (str(secret), "../" * 12 + str(secret).lstrip("/")):
        seq = client.send({"type": "obj", "name": "tri.obj", "text": f"mtllib {ref}\nusemtl x\n" + tri})
        kind, head, _ = client.until(lambda k, a, b: (a.get("seq") or 0) >= seq and (
            k == "frame" or a.get("type") == "error"))
        assert kind == "frame", head                          # the mesh loaded without it
        assert "TOKEN-5f2c" not in json.dumps(client.texts)


def test_a_slow_upload_does_not_stall_other_sessions(server, client):
    """While one session's large OBJ is checked and loaded (in its own process; about
    2 s of work in the server's process before), a second session keeps getting frames."""
    import threading
    import time
    k, R = 300, 150
    t = np.linspace(0, 2 * np.pi, k, endpoint=False)
    rows = [f"v {x:.6f} {y:.6f} {z:.6f}" for z in np.linspace(0, 1, R) for x, y in zip(np.cos(t), np.sin(t))]
    unused = [f"v {a:.6f} {b:.6f} {c:.6f}" for a, b, c in np.random.default_rng(0).random((150_000, 3))]
    faces = [f"f {r * k + i + 1} {r * k + (i + 1) % k + 1} {(r + 1) * k + i + 1}"
             for r in range(R - 1) for i in range(k)]
    text = "\n".join(rows + unused + faces) + "\n"            # 6.6 MB, within the 8 MB limit
    client.hello("light_material")
    other = Client(server.url)
    try:
        other.hello("color")
        other.frame("diagram")
        done = threading.Event()

        def upload():
            seq = client.send({"type": "obj", "name": "big.obj", "text": text})
            client.frame("screen", seq)
            done.set()
        th = threading.Thread(target=upload, daemon=True)
        th.start()
        gaps, last = [], time.perf_counter()
        while not done.is_set() and time.perf_counter() - last < 60:
            seq = other.send({"type": "set", "params": {"hsv[0]": float(len(gaps) % 300)}})
            other.frame("diagram", seq)
            now = time.perf_counter()
            gaps.append(now - last)
            last = now
        th.join(120)
        assert done.is_set()
        # frames kept coming meanwhile: no gap near the upload's whole time (a stall is
        # one gap of all of it; 1.5 s is the quiet machine's bound, a busy one may stretch)
        assert len(gaps) > 5 and max(gaps) < max(1.5, 0.25 * sum(gaps)), gaps
    finally:
        other.close()


def test_a_remote_bind_still_refuses_other_host_names():
    """With --allow-remote the Host check stays on: IP addresses, this machine's name
    and --allow-host names are served, a rebinding page's name is not."""
    from starlette.testclient import TestClient

    from shadelab.tutor.server import create_app
    app = create_app(loopback_only=False, allowed_hosts=["tutor.lab.example"])
    with TestClient(app) as c:
        def status(host):
            return c.get("/", headers={"host": host}).status_code
        assert status("evil.example") == 400
        assert status("evil.example:8000") == 400
        assert status("192.168.1.20:8000") == 200
        assert status("[fe80::1]:8000") == 200
        assert status("tutor.lab.example:8000") == 200
        assert status("localhost") == 200
        assert c.get("/api/status", headers={"host": "evil.example"}).status_code == 400
