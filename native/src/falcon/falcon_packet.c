#include "falcon_packet.h"

#include <string.h>

#define NIBBLE_BASE 0x41
#define FRAME_START 0x3c /* '<' */
#define FRAME_END 0x3e   /* '>' */

static void put_int16(uint8_t *p, int16_t value) {
    uint16_t v = (uint16_t)value;
    for (int i = 0; i < 4; i++) p[i] = (uint8_t)(NIBBLE_BASE + ((v >> (4 * i)) & 0xF));
}

static bool get_int16(const uint8_t *p, int16_t *value) {
    uint16_t v = 0;
    for (int i = 0; i < 4; i++) {
        if (p[i] < NIBBLE_BASE || p[i] > NIBBLE_BASE + 0xF) return false;
        v |= (uint16_t)((p[i] - NIBBLE_BASE) << (4 * i));
    }
    *value = (int16_t)v;
    return true;
}

void falcon_encode_command(const falcon_command *cmd, uint8_t out[FALCON_PACKET_SIZE]) {
    out[0] = FRAME_START;
    for (int m = 0; m < 3; m++) put_int16(out + 1 + 4 * m, cmd->motor[m]);
    out[13] = (uint8_t)(NIBBLE_BASE + ((cmd->leds & 0xE) | (cmd->homing_mode ? 0x1 : 0x0)));
    out[14] = NIBBLE_BASE;
    out[15] = FRAME_END;
}

bool falcon_decode_command(const uint8_t in[FALCON_PACKET_SIZE], falcon_command *cmd) {
    if (in[0] != FRAME_START || in[15] != FRAME_END) return false;
    for (int m = 0; m < 3; m++)
        if (!get_int16(in + 1 + 4 * m, &cmd->motor[m])) return false;
    if (in[13] < NIBBLE_BASE || in[13] > NIBBLE_BASE + 0xF) return false;
    cmd->leds = (uint8_t)((in[13] - NIBBLE_BASE) & 0xE);
    cmd->homing_mode = ((in[13] - NIBBLE_BASE) & 0x1) != 0;
    return true;
}

void falcon_encode_report(const falcon_report *rep, uint8_t out[FALCON_PACKET_SIZE]) {
    out[0] = FRAME_START;
    for (int m = 0; m < 3; m++) put_int16(out + 1 + 4 * m, rep->encoder[m]);
    out[13] = (uint8_t)(NIBBLE_BASE + ((rep->buttons & 0xF) | ((rep->homed & 0x7) << 4)));
    out[14] = NIBBLE_BASE;
    out[15] = FRAME_END;
}

bool falcon_decode_report(const uint8_t in[FALCON_PACKET_SIZE], falcon_report *rep) {
    if (in[0] != FRAME_START || in[15] != FRAME_END) return false;
    for (int m = 0; m < 3; m++)
        if (!get_int16(in + 1 + 4 * m, &rep->encoder[m])) return false;
    /* Byte 13 carries 4 button bits and 3 homed bits: anything above is not a report. */
    if (in[13] < NIBBLE_BASE || in[13] - NIBBLE_BASE > 0x7F) return false;
    rep->buttons = (uint8_t)((in[13] - NIBBLE_BASE) & 0xF);
    rep->homed = (uint8_t)(((in[13] - NIBBLE_BASE) >> 4) & 0x7);
    return true;
}

void falcon_stream_reset(falcon_stream *s) { memset(s, 0, sizeof *s); }

static void drop_front(falcon_stream *s, size_t n, bool garbage) {
    memmove(s->buf, s->buf + n, s->len - n);
    s->len -= n;
    if (garbage) {
        s->dropped_bytes += n;
        s->garbage_run += (uint32_t)n;
    }
}

void falcon_stream_push(falcon_stream *s, const uint8_t *data, size_t n) {
    if (n >= FALCON_STREAM_CAPACITY) {
        /* Only the newest bytes can still hold the packets that matter. */
        drop_front(s, s->len, true);
        s->dropped_bytes += n - FALCON_STREAM_CAPACITY;
        s->garbage_run += (uint32_t)(n - FALCON_STREAM_CAPACITY);
        data += n - FALCON_STREAM_CAPACITY;
        n = FALCON_STREAM_CAPACITY;
    }
    if (s->len + n > FALCON_STREAM_CAPACITY) drop_front(s, s->len + n - FALCON_STREAM_CAPACITY, true);
    memcpy(s->buf + s->len, data, n);
    s->len += n;
}

bool falcon_stream_next(falcon_stream *s, falcon_report *rep) {
    for (;;) {
        /* Resynchronise on the next frame start. */
        size_t start = 0;
        while (start < s->len && s->buf[start] != FRAME_START) start++;
        if (start > 0) drop_front(s, start, true);
        if (s->len < FALCON_PACKET_SIZE) return false;
        if (falcon_decode_report(s->buf, rep)) {
            drop_front(s, FALCON_PACKET_SIZE, false);
            s->packets++;
            s->garbage_run = 0;
            return true;
        }
        /* A '<' that does not open a valid packet: skip it and look for the next one. */
        drop_front(s, 1, true);
    }
}
