#ifndef TEDDYX_VERSION_H
#define TEDDYX_VERSION_H

#include <stddef.h>

/*
 * Writes a one-line description of the native library into buf: its own version and the
 * versions of the libusb and hidapi it was linked against, read from those libraries at run
 * time (not from their headers), so a caller can see what was really loaded.
 * Returns the number of characters written, excluding the terminating NUL.
 */
size_t teddyx_describe_library(char *buf, size_t size);

/* The library's own version, e.g. "0.1.0". */
const char *teddyx_library_version(void);

#endif
