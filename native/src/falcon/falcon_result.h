#ifndef TEDDYX_FALCON_RESULT_H
#define TEDDYX_FALCON_RESULT_H

/*
 * Results of the Falcon driver's operations. Every failing call also writes a one-line message
 * (what failed and where: bus and device number, block index, byte offset) into the caller's
 * buffer, so the user sees the cause, not a code.
 */
#include <stddef.h>

typedef enum {
    FALCON_OK = 0,
    FALCON_ERR_NOT_FOUND,   /* no Falcon at that index */
    FALCON_ERR_ACCESS,      /* no permission to open the USB device (udev rule missing) */
    FALCON_ERR_BUSY,        /* another program has claimed it */
    FALCON_ERR_NO_DEVICE,   /* unplugged */
    FALCON_ERR_TIMEOUT,     /* the device did not answer in time */
    FALCON_ERR_IO,          /* a USB transfer failed */
    FALCON_ERR_PROTOCOL,    /* the device answered something unexpected */
    FALCON_ERR_FIRMWARE,    /* firmware missing, unreadable or rejected */
    FALCON_ERR_FAULT        /* the running device failed: stall, garbage, unplug */
} falcon_result;

/* The udev rule that grants users access to the Falcon, as shipped in the source tree. */
#define FALCON_UDEV_RULE "native/udev/99-novint-falcon.rules"

/* Writes a printf-style message into msg (if not NULL) and returns code. */
falcon_result falcon_fail(char *msg, size_t size, falcon_result code, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
