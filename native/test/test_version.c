#include <string.h>

#include "check.h"
#include "version.h"

int main(void) {
    char buf[160];
    size_t n = teddyx_describe_library(buf, sizeof buf);
    CHECK(n == strlen(buf));
    CHECK(strstr(buf, teddyx_library_version()) != NULL);
    CHECK(strstr(buf, "libusb 1.") != NULL);
    CHECK(strstr(buf, "hidapi 0.") != NULL);

    /* A short buffer is truncated, never overrun. */
    char small[8];
    memset(small, 'x', sizeof small);
    n = teddyx_describe_library(small, sizeof small);
    CHECK(n == 7 && small[7] == '\0');

    return finish("test_version");
}
