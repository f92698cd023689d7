"""Fixtures for the tutor tests: a server on a free loopback port, a WebSocket client,
and Debian's Chromium driven by Playwright."""

import pytest

from tests.oracles import CHROMIUM, missing
from tests.tutor.tutor_helpers import Client

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync"]


@pytest.fixture(scope="module")
def server():
    pytest.importorskip("starlette")
    pytest.importorskip("uvicorn")
    pytest.importorskip("websockets")             # uvicorn's WebSocket protocol, and the client
    from shadelab.tutor.server import TutorServer

    s = TutorServer("127.0.0.1", 0).start()
    yield s
    s.stop()


@pytest.fixture
def client(server):
    pytest.importorskip("websockets")
    c = Client(server.url)
    yield c
    c.close()


@pytest.fixture(scope="module")
def browser():
    reason = missing("chromium")
    if reason is not None:
        pytest.skip(reason)
    from playwright import sync_api
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()
