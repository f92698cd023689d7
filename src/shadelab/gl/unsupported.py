"""OpenGL, GLU and GLUT functions outside shadelab.gl's scope.

shadelab.gl covers what lighting code uses (see ``docs/gl.md``). Calling
anything listed here raises ``NotImplementedError`` naming the function, so
course code that strays beyond lighting fails loudly instead of drawing
something else.
"""

from __future__ import annotations

__all__ = []

_WHY = {
    "3D textures": "glTexImage3D",
    "shaders": """glCreateShader glShaderSource glCompileShader glCreateProgram glAttachShader
        glLinkProgram glUseProgram glGetUniformLocation glUniform1f glUniform3f glUniform4f
        glUniformMatrix4fv glVertexAttribPointer glEnableVertexAttribArray glGenVertexArrays
        glBindVertexArray""",
    "other GLUT shapes": "glutSolidTeacup glutSolidTeaspoon",
}


def _make(name, why):
    def fn(*args, **kwargs):
        raise NotImplementedError(f"{name}: {why} is outside the scope of shadelab.gl "
                                  "(fixed-function lighting); see docs/gl.md")
    fn.__name__ = fn.__qualname__ = name
    fn.__doc__ = f"Not supported ({why}): raises NotImplementedError."
    return fn


for _why, _names in _WHY.items():
    for _name in _names.split():
        globals()[_name] = _make(_name, _why)
        __all__.append(_name)
