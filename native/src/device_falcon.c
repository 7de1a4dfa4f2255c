/*
 * The real Novint Falcon. Its USB transport (FTDI bridge, firmware loading, the 16-byte packet
 * protocol and the delta-robot kinematics of FALCON.md) is a driver of its own, to be added
 * behind this same interface; until it is, no Falcon is ever found connected, which is exactly
 * what HDAL reports on a machine without one.
 */
#include <stdio.h>

#include "device.h"
#include "hdl_constants.h"

static int falcon_count(void) { return 0; }

static device *falcon_open(const char *options, int index, int *error, char *message, size_t message_size) {
    (void)options;
    *error = HDL_INIT_DEVICE_NOT_CONNECTED;
    snprintf(message, message_size, "no Novint Falcon connected (asked for device index %d)", index);
    return NULL;
}

const device_driver device_falcon_driver = {.name = "falcon", .count = falcon_count, .open = falcon_open};
