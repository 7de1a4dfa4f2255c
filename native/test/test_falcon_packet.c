/* The 16-byte packet codec and the stream reassembly. */
#include <string.h>

#include "check.h"
#include "test_random.h"
#include "falcon/falcon_packet.h"

static void command_round_trips_every_field(void) {
    unsigned long long seed = 42;
    for (int n = 0; n < 2000; n++) {
        falcon_command c = {0}, d = {0};
        for (int m = 0; m < 3; m++) c.motor[m] = (int16_t)(test_random(&seed) * 65536.0 - 32768.0);
        c.leds = (uint8_t)((int)(test_random(&seed) * 8) << 1);
        c.homing_mode = test_random(&seed) < 0.5;
        uint8_t pkt[FALCON_PACKET_SIZE];
        falcon_encode_command(&c, pkt);
        CHECK(falcon_decode_command(pkt, &d));
        CHECK(memcmp(c.motor, d.motor, sizeof c.motor) == 0);
        CHECK(c.leds == d.leds && c.homing_mode == d.homing_mode);
        /* Every byte is printable ASCII, framed by < and >. */
        CHECK(pkt[0] == '<' && pkt[15] == '>');
        for (int i = 1; i < 15; i++) CHECK(pkt[i] >= 0x41 && pkt[i] <= 0x50);
    }
}

static void command_layout_is_nibbles_least_significant_first(void) {
    falcon_command c = {{0x1234, -1, 0}, FALCON_LED_BLUE | FALCON_LED_RED, true};
    uint8_t pkt[FALCON_PACKET_SIZE];
    falcon_encode_command(&c, pkt);
    /* 0x1234 -> 4, 3, 2, 1; -1 -> F, F, F, F; byte 13 = 0x41 + (0x4 | 0x8 | 0x1). */
    const uint8_t expected[FALCON_PACKET_SIZE] = {'<', 0x45, 0x44, 0x43, 0x42, 0x50, 0x50, 0x50, 0x50,
                                                  0x41, 0x41, 0x41, 0x41, 0x41 + 0xD, 0x41, '>'};
    CHECK(memcmp(pkt, expected, sizeof pkt) == 0);
}

static void report_carries_buttons_and_homed_bits(void) {
    falcon_report r = {{-2000, 0, 1999}, FALCON_BUTTON_CENTER | FALCON_BUTTON_PLUS, 0x5}, s;
    uint8_t pkt[FALCON_PACKET_SIZE];
    falcon_encode_report(&r, pkt);
    CHECK(pkt[13] == 0x41 + 0x55);
    CHECK(falcon_decode_report(pkt, &s));
    CHECK(s.encoder[0] == -2000 && s.encoder[1] == 0 && s.encoder[2] == 1999);
    CHECK(s.buttons == 0x5 && s.homed == 0x5);
}

static void malformed_packets_are_rejected(void) {
    falcon_report r = {{1, 2, 3}, 0, 7}, s;
    uint8_t pkt[FALCON_PACKET_SIZE], bad[FALCON_PACKET_SIZE];
    falcon_encode_report(&r, pkt);
    memcpy(bad, pkt, sizeof bad), bad[0] = 'x';
    CHECK(!falcon_decode_report(bad, &s));
    memcpy(bad, pkt, sizeof bad), bad[15] = '<';
    CHECK(!falcon_decode_report(bad, &s));
    memcpy(bad, pkt, sizeof bad), bad[5] = 0x40; /* below the nibble range */
    CHECK(!falcon_decode_report(bad, &s));
    memcpy(bad, pkt, sizeof bad), bad[7] = 0x51; /* above it */
    CHECK(!falcon_decode_report(bad, &s));
}

static void stream_reassembles_packets_split_anywhere(void) {
    /* Five packets back to back, delivered in every chunk size from 1 to 40 bytes. */
    uint8_t all[5 * FALCON_PACKET_SIZE];
    for (int p = 0; p < 5; p++) {
        falcon_report r = {{(int16_t)(p * 100), (int16_t)-p, (int16_t)(p * 7)}, (uint8_t)p, 7};
        falcon_encode_report(&r, all + p * FALCON_PACKET_SIZE);
    }
    for (size_t chunk = 1; chunk <= 40; chunk++) {
        falcon_stream s;
        falcon_stream_reset(&s);
        int got = 0;
        for (size_t off = 0; off < sizeof all; off += chunk) {
            size_t n = off + chunk > sizeof all ? sizeof all - off : chunk;
            falcon_stream_push(&s, all + off, n);
            falcon_report r;
            while (falcon_stream_next(&s, &r)) {
                CHECK(r.encoder[0] == got * 100 && r.encoder[1] == -got && r.buttons == got);
                got++;
            }
        }
        CHECK(got == 5);
        CHECK(s.dropped_bytes == 0);
    }
}

static void stream_skips_garbage_and_counts_it(void) {
    falcon_stream s;
    falcon_stream_reset(&s);
    falcon_report r = {{11, 22, 33}, 0, 7}, out;
    uint8_t pkt[FALCON_PACKET_SIZE];
    falcon_encode_report(&r, pkt);
    /* Noise, a false frame start, a truncated packet, then a good one. */
    const uint8_t noise[] = {0x00, 0xff, 'z', '<', 0x41, 0x41, '>', 0x13};
    falcon_stream_push(&s, noise, sizeof noise);
    falcon_stream_push(&s, pkt, 7);
    falcon_stream_push(&s, pkt, sizeof pkt);
    CHECK(falcon_stream_next(&s, &out));
    CHECK(out.encoder[0] == 11 && out.encoder[2] == 33);
    CHECK(!falcon_stream_next(&s, &out));
    CHECK(s.dropped_bytes == sizeof noise + 7);
    CHECK(s.garbage_run == 0);
    /* Garbage after the last good packet keeps counting until the next one. */
    falcon_stream_push(&s, noise, 3);
    CHECK(!falcon_stream_next(&s, &out));
    CHECK(s.garbage_run == 3);
}

static void stream_overflow_keeps_the_newest_bytes(void) {
    falcon_stream s;
    falcon_stream_reset(&s);
    uint8_t junk[1000];
    memset(junk, '<', sizeof junk);
    falcon_stream_push(&s, junk, sizeof junk);
    falcon_report r = {{5, 6, 7}, 0, 7}, out;
    uint8_t pkt[FALCON_PACKET_SIZE];
    falcon_encode_report(&r, pkt);
    falcon_stream_push(&s, pkt, sizeof pkt);
    CHECK(falcon_stream_next(&s, &out));
    CHECK(out.encoder[0] == 5);
    CHECK(s.dropped_bytes == sizeof junk);
}

int main(void) {
    command_round_trips_every_field();
    command_layout_is_nibbles_least_significant_first();
    report_carries_buttons_and_homed_bits();
    malformed_packets_are_rejected();
    stream_reassembles_packets_split_anywhere();
    stream_skips_garbage_and_counts_it();
    stream_overflow_keeps_the_newest_bytes();
    return finish("test_falcon_packet");
}
