/*
 * Loading OSMesa at run time (gl3d_load.h). The library is opened once per process with
 * dlopen (RTLD_LOCAL, so its LLVM stays out of the global symbol scope) and every entry point
 * of GL3D_FUNCS is looked up with dlsym; the result, success or the one sentence that says
 * why not, is kept, so later scenes cost nothing and say the same. C11 call_once makes the
 * first load safe from any thread.
 */
#define GL3D_LOAD_NO_MACROS
#include "gl3d_load.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

gl3d_api gl3d_gl;

static once_flag load_once = ONCE_FLAG_INIT;
static int load_status = -1;
static char load_err[320];

static void load(void)
{
    const char *name = getenv("CAPSULE_OSMESA");
    if (!name || !*name)
        name = GL3D_OSMESA_SONAME;
    void *lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        const char *why = dlerror();
        snprintf(load_err, sizeof load_err,
                 "3D figures need OSMesa, and %s could not be loaded (%s): install libosmesa6 "
                 "(sudo apt-get install libosmesa6)",
                 name, why ? why : "not found");
        return;
    }
    gl3d_api api;
    /* dlsym gives a void *; memcpy turns it into the function pointer without the cast ISO C
     * leaves undefined */
#define GL3D_SYM(ret, fn, args)                                                                    \
    {                                                                                              \
        void *sym = dlsym(lib, #fn);                                                               \
        if (!sym) {                                                                                \
            snprintf(load_err, sizeof load_err,                                                    \
                     "3D figures need OSMesa, and %s lacks %s: install libosmesa6 (sudo "          \
                     "apt-get install libosmesa6)",                                                \
                     name, #fn);                                                                   \
            dlclose(lib);                                                                          \
            return;                                                                                \
        }                                                                                          \
        memcpy(&api.fn, &sym, sizeof api.fn);                                                      \
    }
    GL3D_FUNCS(GL3D_SYM)
#undef GL3D_SYM
    gl3d_gl = api;
    load_status = 0;
}

int gl3d_load(char *err, size_t errlen)
{
    call_once(&load_once, load);
    if (load_status && err && errlen)
        snprintf(err, errlen, "%s", load_err);
    return load_status;
}
