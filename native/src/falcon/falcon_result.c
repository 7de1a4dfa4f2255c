#include "falcon_result.h"

#include <stdarg.h>
#include <stdio.h>

falcon_result falcon_fail(char *msg, size_t size, falcon_result code, const char *fmt, ...) {
    if (msg != NULL && size > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(msg, size, fmt, ap);
        va_end(ap);
    }
    return code;
}
