"""The tutors in a browser: Light & Material, Light Position, Shading and Colour.

``shadelab tutor`` serves them (:mod:`shadelab.cli.tutor`); the page in
``static/`` is only a front end. Every picture is computed here, by the same
API a script would call: :mod:`shadelab.gl` for the two OpenGL tutors (the
frame is the command window's code, run), :func:`shadelab.render` for the
shading tutor and :mod:`shadelab.color` for the colour tutor.

Modules: :mod:`~shadelab.tutor.server` (routes, WebSocket, runner),
:mod:`~shadelab.tutor.protocol` (the messages), :mod:`~shadelab.tutor.session`
(one tab: state and render loop), :mod:`~shadelab.tutor.params` (ranges and
help lines), :mod:`~shadelab.tutor.code` (live program text), and one module
per tutor: :mod:`~shadelab.tutor.gltutor` with :mod:`~shadelab.tutor.worldview`,
:mod:`~shadelab.tutor.shading`, :mod:`~shadelab.tutor.colortutor`.
"""

__all__ = ["create_app", "TutorServer"]


def __getattr__(name):
    # the web stack (Starlette, Uvicorn) is imported only when the server is wanted
    if name in __all__:
        from . import server
        return getattr(server, name)
    raise AttributeError(name)
