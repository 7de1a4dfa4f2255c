#ifndef TEDDYX_FALCON_TRANSPORT_H
#define TEDDYX_FALCON_TRANSPORT_H

/*
 * The small, blocking view of the FTDI bridge that the setup sequences need: vendor control
 * requests and bulk writes and reads. The libusb transport implements it for a real (or
 * emulated) Falcon; the C tests implement it in memory.
 */
#include <stddef.h>
#include <stdint.h>

#include "falcon_result.h"

typedef struct {
    /* An FTDI vendor request: bmRequestType 0x40, wIndex 0, no data. */
    falcon_result (*control)(void *self, uint8_t request, uint16_t value, char *msg, size_t size);
    /* Writes all n bytes to the bulk OUT endpoint. */
    falcon_result (*write)(void *self, const uint8_t *data, size_t n, int timeout_ms, char *msg, size_t size);
    /*
     * Reads one bulk IN transfer and stores its payload (the FTDI status bytes removed) in data;
     * *got is the payload length, 0 when the FTDI had nothing to send. Payload beyond cap is kept
     * for the next read, never lost.
     */
    falcon_result (*read)(void *self, uint8_t *data, size_t cap, size_t *got, int timeout_ms, char *msg,
                          size_t size);
} falcon_transport_ops;

typedef struct {
    const falcon_transport_ops *ops;
    void *self;
} falcon_transport;

#endif
