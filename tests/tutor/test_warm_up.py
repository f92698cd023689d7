"""The tutor server's warm-up yields the render thread to a waiting page between tutors."""

import threading

from shadelab.tutor import session


class _SlowTutor:
    VIEWS = ("main",)

    def __init__(self, kind, log, gate):
        self.kind, self.log, self.gate = kind, log, gate

    def job(self, views):
        return {}

    def render(self, job, view):
        self.log.append(("warm", self.kind))
        self.gate.wait(5)

    def close(self):
        pass


def test_a_page_frame_waits_for_at_most_one_warmed_tutor(monkeypatch):
    log, gate = [], threading.Event()
    monkeypatch.setattr(session, "make_tutor", lambda kind: _SlowTutor(kind, log, gate))
    session.warm_up(["light_material", "shading", "color"])
    while not log:                                   # the first warm-up is drawing
        threading.Event().wait(0.01)
    page = session.RENDERER.submit(lambda: log.append(("page", "frame")))
    gate.set()
    page.result(10)
    session.RENDERER.submit(lambda: None).result(10)     # let the chain finish
    while len(log) < 4:
        threading.Event().wait(0.01)
    assert log[0] == ("warm", "light_material")
    assert log[1] == ("page", "frame")                  # before the other tutors
    assert [k for w, k in log[2:]] == ["shading", "color"]


class _QuickTutor(_SlowTutor):
    VIEWS = ("a", "b")

    def render(self, job, view):
        self.log.append((self.kind, view, session.warm_up_status()["fraction"]))


def test_warm_up_reports_how_far_it_is(monkeypatch):
    log, seen = [], []
    monkeypatch.setattr(session, "make_tutor", lambda kind: _QuickTutor(kind, log, None))
    session.warm_up(["shading", "color"], progress=lambda done, total: seen.append(done / total))
    assert session.warm_up_status()["active"] or seen           # started at once
    for _ in range(3):
        session.RENDERER.submit(lambda: None).result(10)        # the chain has run
    # before each view: 0, 1/4 (shading), 1/2, 3/4 (colour); after all: done
    assert [round(f, 3) for _, _, f in log] == [0.0, 0.25, 0.5, 0.75]
    assert seen == sorted(seen) and seen[-1] == 1.0
    assert session.warm_up_status() == {"active": False, "fraction": 1.0, "tutor": None}
