#ifndef TEDDYX_FALCON_PACKET_H
#define TEDDYX_FALCON_PACKET_H

/*
 * The 16-byte packets the Novint firmware exchanges with the host, one each way per servo tick.
 * A packet is framed by '<' and '>'; in between, int16 values travel as four nibbles, least
 * significant first, each nibble offset by 0x41 ('A'), so that a packet is printable ASCII.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define FALCON_PACKET_SIZE 16

/* LED bits of the command's byte 13 (homing mode is bit 0). */
#define FALCON_LED_GREEN 0x2
#define FALCON_LED_BLUE 0x4
#define FALCON_LED_RED 0x8

/* Buttons of the report's byte 13, as HDAL numbers them. */
#define FALCON_BUTTON_PLUS 0x1
#define FALCON_BUTTON_FORWARD 0x2
#define FALCON_BUTTON_CENTER 0x4
#define FALCON_BUTTON_MINUS 0x8

/* All three arms have found their index marks. */
#define FALCON_HOMED_ALL 0x7

/* Host to device: three motor commands, the LEDs and whether the arms are looking for home. */
typedef struct {
    int16_t motor[3];
    uint8_t leds;
    bool homing_mode;
} falcon_command;

/* Device to host: three encoder counts, the buttons and one homed bit per arm. */
typedef struct {
    int16_t encoder[3];
    uint8_t buttons;
    uint8_t homed;
} falcon_report;

void falcon_encode_command(const falcon_command *cmd, uint8_t out[FALCON_PACKET_SIZE]);
/* False when the bytes are not a well-formed command packet. */
bool falcon_decode_command(const uint8_t in[FALCON_PACKET_SIZE], falcon_command *cmd);

void falcon_encode_report(const falcon_report *rep, uint8_t out[FALCON_PACKET_SIZE]);
/* False when the bytes are not a well-formed report packet. */
bool falcon_decode_report(const uint8_t in[FALCON_PACKET_SIZE], falcon_report *rep);

/*
 * Reassembles report packets from the byte stream the FTDI chip delivers: a packet may arrive
 * split across transfers, and a byte stream may carry noise. Bytes that cannot begin a valid
 * packet are dropped and counted, so the caller can tell a noisy line from a dead one.
 */
#define FALCON_STREAM_CAPACITY 256

typedef struct {
    uint8_t buf[FALCON_STREAM_CAPACITY];
    size_t len;
    uint64_t packets;       /* valid packets returned so far */
    uint64_t dropped_bytes; /* bytes discarded while looking for a packet */
    uint32_t garbage_run;   /* bytes discarded since the last valid packet */
} falcon_stream;

void falcon_stream_reset(falcon_stream *s);
/* Appends payload bytes (FTDI status bytes already removed). Overflow drops the oldest bytes. */
void falcon_stream_push(falcon_stream *s, const uint8_t *data, size_t n);
/* Takes the next complete valid packet: true and *rep filled, or false when none is complete. */
bool falcon_stream_next(falcon_stream *s, falcon_report *rep);

#endif
