#include "falcon_ftdi.h"

#include <time.h>

static falcon_result run(const falcon_transport *t, const uint16_t (*seq)[2], size_t n, char *msg,
                         size_t size) {
    for (size_t i = 0; i < n; i++) {
        falcon_result r = t->ops->control(t->self, (uint8_t)seq[i][0], seq[i][1], msg, size);
        if (r != FALCON_OK) return r;
    }
    return FALCON_OK;
}

falcon_result falcon_ftdi_normal_mode(const falcon_transport *t, char *msg, size_t size) {
    static const uint16_t seq[][2] = {
        {FTDI_REQ_RESET, FTDI_PURGE_RX}, {FTDI_REQ_RESET, FTDI_PURGE_TX},
        {FTDI_REQ_LATENCY, 1},           {FTDI_REQ_BAUD, FTDI_BAUD_NORMAL},
        {FTDI_REQ_RESET, FTDI_PURGE_RX}, {FTDI_REQ_RESET, FTDI_PURGE_TX},
    };
    return run(t, seq, sizeof seq / sizeof seq[0], msg, size);
}

falcon_result falcon_ftdi_loader_mode(const falcon_transport *t, char *msg, size_t size) {
    /* RTS low, then a DTR low-high edge resets the DSP into its boot loader. */
    static const uint16_t seq[][2] = {
        {FTDI_REQ_RESET, FTDI_PURGE_RX},  {FTDI_REQ_RESET, FTDI_PURGE_TX}, {FTDI_REQ_LATENCY, 16},
        {FTDI_REQ_BAUD, FTDI_BAUD_LOADER}, {FTDI_REQ_LINE, FTDI_LINE_8N1},  {FTDI_REQ_FLOW_CTRL, 0},
        {FTDI_REQ_MODEM_CTRL, FTDI_RTS_LOW}, {FTDI_REQ_MODEM_CTRL, FTDI_DTR_LOW},
        {FTDI_REQ_MODEM_CTRL, FTDI_DTR_HIGH},
    };
    return run(t, seq, sizeof seq / sizeof seq[0], msg, size);
}

static long long now_ms(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

falcon_result falcon_ftdi_read_exact(const falcon_transport *t, uint8_t *data, size_t n, int timeout_ms,
                                     char *msg, size_t size) {
    long long deadline = now_ms() + timeout_ms;
    size_t have = 0;
    while (have < n) {
        long long left = deadline - now_ms();
        if (left <= 0)
            return falcon_fail(msg, size, FALCON_ERR_TIMEOUT, "expected %zu bytes from the Falcon, got %zu in %d ms",
                               n, have, timeout_ms);
        size_t got = 0;
        falcon_result r = t->ops->read(t->self, data + have, n - have, &got, (int)left, msg, size);
        if (r == FALCON_ERR_TIMEOUT) continue;
        if (r != FALCON_OK) return r;
        have += got;
    }
    return FALCON_OK;
}
