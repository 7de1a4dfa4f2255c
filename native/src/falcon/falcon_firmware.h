#ifndef TEDDYX_FALCON_FIRMWARE_H
#define TEDDYX_FALCON_FIRMWARE_H

/*
 * The Falcon's firmware: detecting whether it runs, and loading it through the DSP's boot loader.
 * The image is Novint's and is never shipped with TeddyX: the user names the file.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "falcon_packet.h"
#include "falcon_transport.h"

/* The loader takes the image in blocks of 62 bytes (a 64-byte USB packet less 2 status bytes). */
#define FALCON_FIRMWARE_BLOCK 62
#define FALCON_LOADER_TRIES 100
/* Larger files are not a Falcon firmware image. */
#define FALCON_FIRMWARE_MAX_SIZE (1 << 20)

/*
 * True when the firmware answers: in normal mode, sends zero-force packets for up to
 * timeout_ms and waits for any valid packet back.
 */
bool falcon_firmware_running(const falcon_transport *t, int timeout_ms);
/* The same, keeping the first report the firmware sends back (encoders, buttons, homed bits). */
bool falcon_firmware_probe(const falcon_transport *t, int timeout_ms, falcon_report *first);

/*
 * Loads an image: loader mode, the 0a 43 0d / 0a 44 2c 0d handshake (up to 100 tries), the
 * 0x41 echo at the image rate, then the image in 62-byte blocks, each echoed back and compared
 * byte for byte; finally normal mode. The message names the block and byte of a bad echo.
 */
falcon_result falcon_firmware_load(const falcon_transport *t, const uint8_t *image, size_t n, char *msg,
                                   size_t size);

/* Reads a firmware file into a new buffer (free() it); errors name the file. */
falcon_result falcon_firmware_read_file(const char *path, uint8_t **image, size_t *n, char *msg, size_t size);

/* The line shown when the Falcon has no firmware and none was given. */
#define FALCON_FIRMWARE_HINT                                                                         \
    "the Falcon needs its firmware loaded: give Novint's firmware file with --firmware FILE "      \
    "(or firmware=FILE in ~/.config/teddyx/falcon.conf)"

#endif
