/*
 * OSMesa, loaded when a 3D scene is first asked for. The capsule binary does not link OSMesa
 * (through it, libLLVM would cost every text command some 60 ms and 50 MB at start-up), so
 * gl3d.c reaches the GL and OSMesa entry points it uses through a table that
 * gl3d_load() fills with dlopen/dlsym. Including this header after <GL/gl.h> and
 * <GL/osmesa.h> turns each of those names into its table entry, so the drawing code reads as
 * plain GL.
 */
#ifndef CAPSULE_GL3D_LOAD_H
#define CAPSULE_GL3D_LOAD_H

#include <stddef.h>

#include <GL/gl.h>
#include <GL/osmesa.h>

/* The library's name: Debian's libosmesa6 package ships it under this SONAME. */
#define GL3D_OSMESA_SONAME "libOSMesa.so.8"

/* X(return type, name, parameter list) for every entry point gl3d.c calls. */
#define GL3D_FUNCS(X)                                                                              \
    X(OSMesaContext, OSMesaCreateContextExt, (GLenum, GLint, GLint, GLint, OSMesaContext))         \
    X(GLboolean, OSMesaMakeCurrent, (OSMesaContext, void *, GLenum, GLsizei, GLsizei))             \
    X(void, OSMesaDestroyContext, (OSMesaContext))                                                 \
    X(void, OSMesaGetIntegerv, (GLint, GLint *))                                                   \
    X(void, glEnable, (GLenum))                                                                    \
    X(void, glDisable, (GLenum))                                                                   \
    X(void, glBegin, (GLenum))                                                                     \
    X(void, glEnd, (void))                                                                         \
    X(void, glLightfv, (GLenum, GLenum, const GLfloat *))                                          \
    X(void, glNormal3dv, (const GLdouble *))                                                       \
    X(void, glNormal3d, (GLdouble, GLdouble, GLdouble))                                            \
    X(void, glVertex3dv, (const GLdouble *))                                                       \
    X(void, glVertex3d, (GLdouble, GLdouble, GLdouble))                                            \
    X(void, glMatrixMode, (GLenum))                                                                \
    X(void, glLoadMatrixd, (const GLdouble *))                                                     \
    X(void, glLoadIdentity, (void))                                                                \
    X(void, glDepthMask, (GLboolean))                                                              \
    X(void, glColor4d, (GLdouble, GLdouble, GLdouble, GLdouble))                                   \
    X(void, glViewport, (GLint, GLint, GLsizei, GLsizei))                                          \
    X(void, glShadeModel, (GLenum))                                                                \
    X(void, glPolygonOffset, (GLfloat, GLfloat))                                                   \
    X(GLuint, glGenLists, (GLsizei))                                                               \
    X(void, glNewList, (GLuint, GLenum))                                                           \
    X(void, glEndList, (void))                                                                     \
    X(void, glCallList, (GLuint))                                                                  \
    X(void, glDeleteLists, (GLuint, GLsizei))                                                      \
    X(void, glMaterialfv, (GLenum, GLenum, const GLfloat *))                                       \
    X(void, glMaterialf, (GLenum, GLenum, GLfloat))                                                \
    X(void, glLineWidth, (GLfloat))                                                                \
    X(void, glLightModeli, (GLenum, GLint))                                                        \
    X(void, glLightModelfv, (GLenum, const GLfloat *))                                             \
    X(void, glGetIntegerv, (GLenum, GLint *))                                                      \
    X(void, glFinish, (void))                                                                      \
    X(void, glDepthFunc, (GLenum))                                                                 \
    X(void, glColorMaterial, (GLenum, GLenum))                                                     \
    X(void, glClearColor, (GLclampf, GLclampf, GLclampf, GLclampf))                                \
    X(void, glClear, (GLbitfield))                                                                 \
    X(void, glBlendFunc, (GLenum, GLenum))

#define GL3D_FIELD(ret, name, args) ret(GLAPIENTRY *name) args;
typedef struct gl3d_api {
    GL3D_FUNCS(GL3D_FIELD)
} gl3d_api;
#undef GL3D_FIELD

/* The table; valid after gl3d_load() returned 0. */
extern gl3d_api gl3d_gl;

/*
 * Load OSMesa once per process (thread-safe): 0 when every entry point was found, else -1
 * with one sentence in err naming the library and the Debian package to install. The
 * environment variable CAPSULE_OSMESA, when set, names the library file instead.
 */
int gl3d_load(char *err, size_t errlen);

#ifndef GL3D_LOAD_NO_MACROS
#define OSMesaCreateContextExt gl3d_gl.OSMesaCreateContextExt
#define OSMesaMakeCurrent      gl3d_gl.OSMesaMakeCurrent
#define OSMesaDestroyContext   gl3d_gl.OSMesaDestroyContext
#define OSMesaGetIntegerv      gl3d_gl.OSMesaGetIntegerv
#define glEnable               gl3d_gl.glEnable
#define glDisable              gl3d_gl.glDisable
#define glBegin                gl3d_gl.glBegin
#define glEnd                  gl3d_gl.glEnd
#define glLightfv              gl3d_gl.glLightfv
#define glNormal3dv            gl3d_gl.glNormal3dv
#define glNormal3d             gl3d_gl.glNormal3d
#define glVertex3dv            gl3d_gl.glVertex3dv
#define glVertex3d             gl3d_gl.glVertex3d
#define glMatrixMode           gl3d_gl.glMatrixMode
#define glLoadMatrixd          gl3d_gl.glLoadMatrixd
#define glLoadIdentity         gl3d_gl.glLoadIdentity
#define glDepthMask            gl3d_gl.glDepthMask
#define glColor4d              gl3d_gl.glColor4d
#define glViewport             gl3d_gl.glViewport
#define glShadeModel           gl3d_gl.glShadeModel
#define glPolygonOffset        gl3d_gl.glPolygonOffset
#define glGenLists             gl3d_gl.glGenLists
#define glNewList              gl3d_gl.glNewList
#define glEndList              gl3d_gl.glEndList
#define glCallList             gl3d_gl.glCallList
#define glDeleteLists          gl3d_gl.glDeleteLists
#define glMaterialfv           gl3d_gl.glMaterialfv
#define glMaterialf            gl3d_gl.glMaterialf
#define glLineWidth            gl3d_gl.glLineWidth
#define glLightModeli          gl3d_gl.glLightModeli
#define glLightModelfv         gl3d_gl.glLightModelfv
#define glGetIntegerv          gl3d_gl.glGetIntegerv
#define glFinish               gl3d_gl.glFinish
#define glDepthFunc            gl3d_gl.glDepthFunc
#define glColorMaterial        gl3d_gl.glColorMaterial
#define glClearColor           gl3d_gl.glClearColor
#define glClear                gl3d_gl.glClear
#define glBlendFunc            gl3d_gl.glBlendFunc
#endif

#endif
