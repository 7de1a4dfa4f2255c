#include "falcon_firmware.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "falcon_ftdi.h"
#include "falcon_packet.h"

bool falcon_firmware_running(const falcon_transport *t, int timeout_ms) {
    falcon_report ignored;
    return falcon_firmware_probe(t, timeout_ms, &ignored);
}

bool falcon_firmware_probe(const falcon_transport *t, int timeout_ms, falcon_report *first) {
    if (falcon_ftdi_normal_mode(t, NULL, 0) != FALCON_OK) return false;
    falcon_command zero = {{0, 0, 0}, 0, false};
    uint8_t pkt[FALCON_PACKET_SIZE];
    falcon_encode_command(&zero, pkt);
    falcon_stream s;
    falcon_stream_reset(&s);
    /* One packet out gets one packet back; allow a few lost ones while the line settles. */
    for (int waited = 0; waited < timeout_ms; waited += 10) {
        if (t->ops->write(t->self, pkt, sizeof pkt, 100, NULL, 0) != FALCON_OK) return false;
        uint8_t buf[FTDI_PACKET_SIZE];
        size_t got = 0;
        falcon_result r = t->ops->read(t->self, buf, sizeof buf, &got, 10, NULL, 0);
        if (r != FALCON_OK && r != FALCON_ERR_TIMEOUT) return false;
        falcon_stream_push(&s, buf, got);
        if (falcon_stream_next(&s, first)) return true;
    }
    return false;
}

static falcon_result handshake(const falcon_transport *t, char *msg, size_t size) {
    static const uint8_t hello[] = {0x0a, 0x43, 0x0d};
    static const uint8_t answer[] = {0x0a, 0x44, 0x2c, 0x0d};
    for (int attempt = 0; attempt < FALCON_LOADER_TRIES; attempt++) {
        falcon_result r = t->ops->write(t->self, hello, sizeof hello, 100, msg, size);
        if (r != FALCON_OK) return r;
        uint8_t got[sizeof answer];
        r = falcon_ftdi_read_exact(t, got, sizeof got, 50, msg, size);
        if (r == FALCON_OK && memcmp(got, answer, sizeof answer) == 0) return FALCON_OK;
        if (r != FALCON_OK && r != FALCON_ERR_TIMEOUT) return r;
        /* A wrong or late answer: drop whatever is left and ask again. */
        r = t->ops->control(t->self, FTDI_REQ_RESET, FTDI_PURGE_RX, msg, size);
        if (r != FALCON_OK) return r;
    }
    return falcon_fail(msg, size, FALCON_ERR_FIRMWARE,
                       "the Falcon's boot loader did not answer the handshake in %d tries", FALCON_LOADER_TRIES);
}

falcon_result falcon_firmware_load(const falcon_transport *t, const uint8_t *image, size_t n, char *msg,
                                   size_t size) {
    if (n == 0) return falcon_fail(msg, size, FALCON_ERR_FIRMWARE, "the firmware image is empty");
    falcon_result r = falcon_ftdi_loader_mode(t, msg, size);
    if (r != FALCON_OK) return r;
    r = handshake(t, msg, size);
    if (r != FALCON_OK) return r;

    /* DTR low and the image rate; the loader echoes 0x41 when it is ready for the image. */
    r = t->ops->control(t->self, FTDI_REQ_MODEM_CTRL, FTDI_DTR_LOW, msg, size);
    if (r == FALCON_OK) r = t->ops->control(t->self, FTDI_REQ_BAUD, FTDI_BAUD_IMAGE, msg, size);
    if (r != FALCON_OK) return r;
    const uint8_t ready = 0x41;
    r = t->ops->write(t->self, &ready, 1, 100, msg, size);
    if (r != FALCON_OK) return r;
    uint8_t echo = 0;
    r = falcon_ftdi_read_exact(t, &echo, 1, 500, msg, size);
    if (r == FALCON_ERR_TIMEOUT || (r == FALCON_OK && echo != ready))
        return falcon_fail(msg, size, FALCON_ERR_FIRMWARE,
                           "the Falcon's boot loader did not echo 0x41 before the image (got %s0x%02x)",
                           r == FALCON_OK ? "" : "nothing, ", echo);
    if (r != FALCON_OK) return r;

    size_t blocks = (n + FALCON_FIRMWARE_BLOCK - 1) / FALCON_FIRMWARE_BLOCK;
    for (size_t b = 0; b < blocks; b++) {
        size_t off = b * FALCON_FIRMWARE_BLOCK;
        size_t len = n - off < FALCON_FIRMWARE_BLOCK ? n - off : FALCON_FIRMWARE_BLOCK;
        r = t->ops->write(t->self, image + off, len, 1000, msg, size);
        if (r != FALCON_OK) return r;
        uint8_t back[FALCON_FIRMWARE_BLOCK];
        r = falcon_ftdi_read_exact(t, back, len, 1000, msg, size);
        if (r == FALCON_ERR_TIMEOUT)
            return falcon_fail(msg, size, FALCON_ERR_FIRMWARE, "firmware block %zu of %zu (bytes %zu-%zu) was not echoed",
                               b + 1, blocks, off, off + len - 1);
        if (r != FALCON_OK) return r;
        for (size_t i = 0; i < len; i++)
            if (back[i] != image[off + i])
                return falcon_fail(msg, size, FALCON_ERR_FIRMWARE,
                                   "firmware echo mismatch in block %zu of %zu at image byte %zu: sent 0x%02x, got 0x%02x",
                                   b + 1, blocks, off + i, image[off + i], back[i]);
    }
    return falcon_ftdi_normal_mode(t, msg, size);
}

falcon_result falcon_firmware_read_file(const char *path, uint8_t **image, size_t *n, char *msg, size_t size) {
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return falcon_fail(msg, size, FALCON_ERR_FIRMWARE, "cannot read the firmware file %s: %s", path, strerror(errno));
    uint8_t *buf = malloc(FALCON_FIRMWARE_MAX_SIZE + 1);
    if (buf == NULL) {
        fclose(f);
        return falcon_fail(msg, size, FALCON_ERR_FIRMWARE, "out of memory reading %s", path);
    }
    size_t got = fread(buf, 1, FALCON_FIRMWARE_MAX_SIZE + 1, f);
    int failed = ferror(f);
    fclose(f);
    if (failed) {
        free(buf);
        return falcon_fail(msg, size, FALCON_ERR_FIRMWARE, "cannot read the firmware file %s", path);
    }
    if (got == 0 || got > FALCON_FIRMWARE_MAX_SIZE) {
        free(buf);
        return falcon_fail(msg, size, FALCON_ERR_FIRMWARE, "the firmware file %s is %s", path,
                           got == 0 ? "empty" : "larger than 1 MiB: not a Falcon firmware image");
    }
    *image = buf;
    *n = got;
    return FALCON_OK;
}
