"""OpenGL, GLU and GLUT functions outside shadelab.gl's scope.

shadelab.gl covers what lighting code uses (see ``docs/gl.md``). Calling
anything listed here raises ``NotImplementedError`` naming the function, so
course code that strays beyond lighting fails loudly instead of drawing
something else.
"""

from __future__ import annotations

__all__ = []

_WHY = {
    "3D textures": "glTexImage3D glTexSubImage3D glCopyTexSubImage3D",
    "compressed textures": """glCompressedTexImage1D glCompressedTexImage2D
        glCompressedTexImage3D glCompressedTexSubImage1D glCompressedTexSubImage2D
        glCompressedTexSubImage3D glGetCompressedTexImage""",
    "colour index mode": """glIndexd glIndexdv glIndexf glIndexfv glIndexi glIndexiv glIndexs
        glIndexsv glIndexub glIndexubv glIndexPointer glIndexMask glClearIndex""",
    "secondary colours per vertex (GL_COLOR_SUM; the separate specular colour of lighting is "
    "supported)": """glSecondaryColor3b glSecondaryColor3bv glSecondaryColor3d
        glSecondaryColor3dv glSecondaryColor3f glSecondaryColor3fv glSecondaryColor3i
        glSecondaryColor3iv glSecondaryColor3s glSecondaryColor3sv glSecondaryColor3ub
        glSecondaryColor3ubv glSecondaryColor3ui glSecondaryColor3uiv glSecondaryColor3us
        glSecondaryColor3usv glSecondaryColorPointer""",
    "point parameters (distance attenuation of point sizes)": """glPointParameterf
        glPointParameterfv glPointParameteri glPointParameteriv""",
    "occlusion queries": """glGenQueries glDeleteQueries glIsQuery glBeginQuery glEndQuery
        glGetQueryiv glGetQueryObjectiv glGetQueryObjectuiv""",
    "edge flag arrays and array pointer queries": "glEdgeFlagPointer glGetPointerv",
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
