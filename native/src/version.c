#include "version.h"

#include <hidapi.h>
#include <libusb.h>
#include <stdio.h>

const char *teddyx_library_version(void) { return TEDDYX_VERSION; }

size_t teddyx_describe_library(char *buf, size_t size) {
    const struct libusb_version *usb = libusb_get_version();
    int n = snprintf(buf, size, "falconjni %s (libusb %u.%u.%u, hidapi %s)", TEDDYX_VERSION,
                     usb->major, usb->minor, usb->micro, hid_version_str());
    if (n < 0) {
        if (size > 0) buf[0] = '\0';
        return 0;
    }
    return (size_t)n < size ? (size_t)n : (size > 0 ? size - 1 : 0);
}
