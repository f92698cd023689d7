/* Records what libGLU's NURBS renderer sends to OpenGL for untrimmed surfaces.
 *
 * Built by tests/gl/test_nurbs.py with -rdynamic, so the GL entry points
 * defined here take the place of libGL's for libGLU (which reads the matrices
 * and viewport through glGetFloatv / glGetIntegerv: given on stdin here).
 * Output, floats as C99 hex:
 *   S                  a surface (gluBeginSurface ... gluEndSurface) begins
 *   B <mode> / E       glBegin / glEnd
 *   C u v              glEvalCoord2f
 *   I i j              glEvalPoint2
 *   G nu u1 u2 nv v1 v2  glMapGrid2d / glMapGrid2f
 *   M <mode> i1 i2 j1 j2 glEvalMesh2
 * With GLU_NURBS_TESSELLATOR (mode 1 on stdin) the callbacks print instead:
 *   B <mode> / E, V x y z (GLU_NURBS_VERTEX), N x y z (GLU_NURBS_NORMAL)
 *
 * stdin: 16 modelview and 16 projection floats (column-major), the viewport (4
 * ints), the tolerance (GLU_SAMPLING_TOLERANCE and GLU_PARAMETRIC_TOLERANCE both),
 * sampling method, u step, v step, nurbs mode (0 renderer, 1 tessellator); then per surface "S", per map "P s_order t_order s_count t_count
 * type components" with the knots and points, trims as "T" (gluBeginTrim), "W n" and n
 * (s, t) points (gluPwlCurve, GLU_MAP1_TRIM_2), "Q order n" with the knots and n (s, t)
 * points (gluNurbsCurve, GLU_MAP1_TRIM_2) and "Y" (gluEndTrim), and "X" to end the surface.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/glu.h>

static float MV[16], PR[16];
static int VP[4];

void glBegin(GLenum m) { printf("B %u\n", m); }
void glEnd(void) { printf("E\n"); }
void glEvalCoord2f(GLfloat u, GLfloat v) { printf("C %a %a\n", u, v); }
void glEvalPoint2(GLint i, GLint j) { printf("I %d %d\n", i, j); }
void glEvalMesh2(GLenum m, GLint a, GLint b, GLint c, GLint d) {
    printf("M %u %d %d %d %d\n", m, a, b, c, d);
}
void glMapGrid2d(GLint n, GLdouble a, GLdouble b, GLint m, GLdouble c, GLdouble d) {
    printf("G %d %a %a %d %a %a\n", n, (float)a, (float)b, m, (float)c, (float)d);
}
void glMapGrid2f(GLint n, GLfloat a, GLfloat b, GLint m, GLfloat c, GLfloat d) {
    printf("G %d %a %a %d %a %a\n", n, a, b, m, c, d);
}
void glGetFloatv(GLenum p, GLfloat *v) {
    if (p == GL_MODELVIEW_MATRIX) memcpy(v, MV, sizeof MV);
    else if (p == GL_PROJECTION_MATRIX) memcpy(v, PR, sizeof PR);
    else v[0] = 0.f;
}
void glGetIntegerv(GLenum p, GLint *v) {
    if (p == GL_VIEWPORT) memcpy(v, VP, sizeof VP);
    else v[0] = v[1] = 0;
}
/* state libGLU sets around a surface: not recorded */
void glMap2f(GLenum t, GLfloat a, GLfloat b, GLint c, GLint d, GLfloat e, GLfloat f, GLint g,
             GLint h, const GLfloat *p) {
    (void)t; (void)a; (void)b; (void)c; (void)d; (void)e; (void)f; (void)g; (void)h; (void)p;
}
void glEnable(GLenum c) { (void)c; }
void glDisable(GLenum c) { (void)c; }
void glPushAttrib(GLbitfield b) { (void)b; }
void glPopAttrib(void) {}
void glPolygonMode(GLenum a, GLenum b) { (void)a; (void)b; }

static void cb_begin(GLenum m) { printf("B %u\n", m); }
static void cb_vertex(GLfloat *v) { printf("V %a %a %a\n", v[0], v[1], v[2]); }
static void cb_normal(GLfloat *v) { printf("N %a %a %a\n", v[0], v[1], v[2]); }
static void cb_end(void) { printf("E\n"); }

int main(void) {
    for (int i = 0; i < 16; i++) if (scanf("%f", &MV[i]) != 1) return 1;
    for (int i = 0; i < 16; i++) if (scanf("%f", &PR[i]) != 1) return 1;
    for (int i = 0; i < 4; i++) if (scanf("%d", &VP[i]) != 1) return 1;
    float tol, ustep, vstep;
    int method, mode;
    if (scanf("%f %d %f %f %d", &tol, &method, &ustep, &vstep, &mode) != 5) return 1;
    GLUnurbs *nurb = gluNewNurbsRenderer();
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, tol);
    gluNurbsProperty(nurb, GLU_PARAMETRIC_TOLERANCE, tol);
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, (GLfloat)method);
    gluNurbsProperty(nurb, GLU_U_STEP, ustep);
    gluNurbsProperty(nurb, GLU_V_STEP, vstep);
    if (mode) {
        gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
        gluNurbsCallback(nurb, GLU_NURBS_BEGIN, (_GLUfuncptr)cb_begin);
        gluNurbsCallback(nurb, GLU_NURBS_VERTEX, (_GLUfuncptr)cb_vertex);
        gluNurbsCallback(nurb, GLU_NURBS_NORMAL, (_GLUfuncptr)cb_normal);
        gluNurbsCallback(nurb, GLU_NURBS_END, (_GLUfuncptr)cb_end);
    }
    char w[8];
    while (scanf("%7s", w) == 1) {
        if (!strcmp(w, "S")) { printf("S\n"); gluBeginSurface(nurb); }
        else if (!strcmp(w, "X")) gluEndSurface(nurb);
        else if (!strcmp(w, "P")) {
            int so, to, ns, nt, type, k;
            if (scanf("%d %d %d %d %d %d", &so, &to, &ns, &nt, &type, &k) != 6) return 1;
            float *sk = malloc(sizeof(float) * (ns + so)), *tk = malloc(sizeof(float) * (nt + to));
            float *p = malloc(sizeof(float) * ns * nt * k);
            for (int i = 0; i < ns + so; i++) if (scanf("%f", &sk[i]) != 1) return 1;
            for (int i = 0; i < nt + to; i++) if (scanf("%f", &tk[i]) != 1) return 1;
            for (int i = 0; i < ns * nt * k; i++) if (scanf("%f", &p[i]) != 1) return 1;
            gluNurbsSurface(nurb, ns + so, sk, nt + to, tk, nt * k, k, p, so, to, type);
            free(sk); free(tk); free(p);
        }
        else if (!strcmp(w, "T")) gluBeginTrim(nurb);
        else if (!strcmp(w, "Y")) gluEndTrim(nurb);
        else if (!strcmp(w, "W")) {
            int n;
            if (scanf("%d", &n) != 1) return 1;
            float *p = malloc(sizeof(float) * 2 * n);
            for (int i = 0; i < 2 * n; i++) if (scanf("%f", &p[i]) != 1) return 1;
            gluPwlCurve(nurb, n, p, 2, GLU_MAP1_TRIM_2);
            free(p);
        }
        else if (!strcmp(w, "Q")) {
            int o, n;
            if (scanf("%d %d", &o, &n) != 2) return 1;
            float *k = malloc(sizeof(float) * (n + o)), *p = malloc(sizeof(float) * 2 * n);
            for (int i = 0; i < n + o; i++) if (scanf("%f", &k[i]) != 1) return 1;
            for (int i = 0; i < 2 * n; i++) if (scanf("%f", &p[i]) != 1) return 1;
            gluNurbsCurve(nurb, n + o, k, 2, p, o, GLU_MAP1_TRIM_2);
            free(k); free(p);
        }
    }
    gluDeleteNurbsRenderer(nurb);
    return 0;
}
