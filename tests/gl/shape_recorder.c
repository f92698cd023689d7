/* Records the geometry GLU and freeglut send to OpenGL.
 *
 * Built by tests/gl/test_shapes_oracle.py with -rdynamic, so the GL entry
 * points defined here take the place of libGL's for libGLU and libglut.
 * Every vertex is printed with its current normal in C99 hex floats:
 *   B <mode>            glBegin / start of a glDraw* call
 *   V x y z nx ny nz    one vertex (for glDraw*: in index order)
 *   E                   glEnd / end of the call
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/freeglut.h>

static float cur_n[3] = {0.f, 0.f, 1.f};
static const float *vptr, *nptr;
static int vstride, nstride;

void glBegin(GLenum mode) { printf("B %u\n", mode); }
void glEnd(void) { printf("E\n"); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { cur_n[0] = x; cur_n[1] = y; cur_n[2] = z; }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
    printf("V %a %a %a %a %a %a\n", x, y, z, cur_n[0], cur_n[1], cur_n[2]);
}
void glTexCoord2f(GLfloat s, GLfloat t) { printf("T %a %a\n", s, t); }
void glEnableClientState(GLenum a) { (void)a; }
void glDisableClientState(GLenum a) { (void)a; }
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *p) {
    (void)size; (void)type; vptr = p; vstride = stride ? stride / 4 : 3;
}
void glNormalPointer(GLenum type, GLsizei stride, const void *p) {
    (void)type; nptr = p; nstride = stride ? stride / 4 : 3;
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *p) {
    (void)size; (void)type; (void)stride; (void)p;
}
static void vert(int i) {
    const float *v = vptr + i * vstride, *n = nptr + i * nstride;
    printf("V %a %a %a %a %a %a\n", v[0], v[1], v[2], n[0], n[1], n[2]);
}
void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
    printf("B %u\n", mode);
    for (int i = 0; i < count; i++) vert(first + i);
    printf("E\n");
}
void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *idx) {
    printf("B %u\n", mode);
    for (int i = 0; i < count; i++) {
        int k = type == GL_UNSIGNED_SHORT ? ((const GLushort *)idx)[i]
              : type == GL_UNSIGNED_INT ? (int)((const GLuint *)idx)[i]
              : ((const GLubyte *)idx)[i];
        vert(k);
    }
    printf("E\n");
}

extern unsigned char fgState[];

int main(int argc, char **argv) {
    fgState[28] = 1;   /* SFG_State.Initialised: no window needed for the solids */
    GLUquadric *q = gluNewQuadric();
    for (int a = 1; a < argc; a++) {
        char what[64]; double p[6] = {0}; char s1[16] = "", s2[16] = "", s3[16] = "", s4[16] = "";
        int n = sscanf(argv[a], "%63[^:]:%lf:%lf:%lf:%lf:%lf:%lf", what, p, p+1, p+2, p+3, p+4, p+5);
        (void)n;
        char *opt = strchr(argv[a], '/');
        if (opt) sscanf(opt + 1, "%15[^/]/%15[^/]/%15[^/]/%15s", s1, s2, s3, s4);
        gluQuadricTexture(q, !strcmp(s4, "tex") ? GL_TRUE : GL_FALSE);
        gluQuadricNormals(q, !strcmp(s1, "flat") ? GLU_FLAT : !strcmp(s1, "none") ? GLU_NONE : GLU_SMOOTH);
        gluQuadricOrientation(q, !strcmp(s2, "inside") ? GLU_INSIDE : GLU_OUTSIDE);
        gluQuadricDrawStyle(q, !strcmp(s3, "line") ? GLU_LINE : !strcmp(s3, "point") ? GLU_POINT
                            : !strcmp(s3, "silhouette") ? GLU_SILHOUETTE : GLU_FILL);
        printf("# %s\n", argv[a]);
        if (!strcmp(what, "glu_sphere")) gluSphere(q, p[0], (int)p[1], (int)p[2]);
        else if (!strcmp(what, "glu_cylinder")) gluCylinder(q, p[0], p[1], p[2], (int)p[3], (int)p[4]);
        else if (!strcmp(what, "glu_disk")) gluDisk(q, p[0], p[1], (int)p[2], (int)p[3]);
        else if (!strcmp(what, "glu_partial_disk")) gluPartialDisk(q, p[0], p[1], (int)p[2], (int)p[3], p[4], p[5]);
        else if (!strcmp(what, "glut_sphere")) glutSolidSphere(p[0], (int)p[1], (int)p[2]);
        else if (!strcmp(what, "glut_cube")) glutSolidCube(p[0]);
        else if (!strcmp(what, "glut_cone")) glutSolidCone(p[0], p[1], (int)p[2], (int)p[3]);
        else if (!strcmp(what, "glut_torus")) glutSolidTorus(p[0], p[1], (int)p[2], (int)p[3]);
        else if (!strcmp(what, "glut_cylinder")) glutSolidCylinder(p[0], p[1], (int)p[2], (int)p[3]);
        else if (!strcmp(what, "glut_teapot")) glutSolidTeapot(p[0]);
        else if (!strcmp(what, "glut_wire_sphere")) glutWireSphere(p[0], (int)p[1], (int)p[2]);
        else if (!strcmp(what, "glut_wire_cube")) glutWireCube(p[0]);
        else if (!strcmp(what, "glut_wire_cone")) glutWireCone(p[0], p[1], (int)p[2], (int)p[3]);
        else if (!strcmp(what, "glut_wire_torus")) glutWireTorus(p[0], p[1], (int)p[2], (int)p[3]);
        else if (!strcmp(what, "glut_wire_cylinder")) glutWireCylinder(p[0], p[1], (int)p[2], (int)p[3]);
        else if (!strcmp(what, "glut_wire_teapot")) glutWireTeapot(p[0]);
        else if (!strcmp(what, "glut_solid_tetrahedron")) glutSolidTetrahedron();
        else if (!strcmp(what, "glut_wire_tetrahedron")) glutWireTetrahedron();
        else if (!strcmp(what, "glut_solid_octahedron")) glutSolidOctahedron();
        else if (!strcmp(what, "glut_wire_octahedron")) glutWireOctahedron();
        else if (!strcmp(what, "glut_solid_icosahedron")) glutSolidIcosahedron();
        else if (!strcmp(what, "glut_wire_icosahedron")) glutWireIcosahedron();
        else if (!strcmp(what, "glut_solid_dodecahedron")) glutSolidDodecahedron();
        else if (!strcmp(what, "glut_wire_dodecahedron")) glutWireDodecahedron();
        else if (!strcmp(what, "glut_solid_rhombic_dodecahedron")) glutSolidRhombicDodecahedron();
        else if (!strcmp(what, "glut_wire_rhombic_dodecahedron")) glutWireRhombicDodecahedron();
        else if (!strcmp(what, "glut_solid_sponge")) glutSolidSierpinskiSponge((int)p[0], p + 1, p[4]);
        else if (!strcmp(what, "glut_wire_sponge")) glutWireSierpinskiSponge((int)p[0], p + 1, p[4]);
        printf("#end\n");
        cur_n[0] = 0.f; cur_n[1] = 0.f; cur_n[2] = 1.f;
    }
    return 0;
}
