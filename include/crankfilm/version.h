/*
 * crankfilm — the library's version.
 *
 * The macros are the version of the headers a program was compiled with;
 * cf_version() is that of the library it runs with, so a program linked
 * against a shared libcrankfilm can tell the two apart.  CMakeLists.txt
 * reads the project's version from this file: it is the one place to
 * change it.
 */
#ifndef CRANKFILM_VERSION_H
#define CRANKFILM_VERSION_H

#ifdef __cplusplus
extern "C" {
#endif

#define CF_VERSION_MAJOR 0
#define CF_VERSION_MINOR 1
#define CF_VERSION_PATCH 0

/* "MAJOR.MINOR.PATCH" of the library; never NULL. */
const char *cf_version(void);

#ifdef __cplusplus
}
#endif
#endif
