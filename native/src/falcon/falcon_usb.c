#include "falcon_usb.h"

#include <libusb.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "falcon_ftdi.h"

struct falcon_usb {
    libusb_device_handle *handle;
    char where[48];
    /* Payload the blocking read received beyond what its caller asked for. */
    uint8_t carry[FTDI_PACKET_SIZE];
    size_t carry_len;
    /* Streaming I/O. */
    struct libusb_transfer *in, *out;
    uint8_t in_buf[FTDI_PACKET_SIZE], out_buf[FALCON_PACKET_SIZE];
    bool in_busy, out_busy, streaming;
    falcon_stream *target;  /* where IN callbacks put their payload, during a poll */
    falcon_result failure;  /* sticky */
    char failure_msg[160];
};

/* One libusb context for every Falcon, made on first use and kept for the life of the process. */
static libusb_context *context;
static int context_error;
static pthread_once_t context_once = PTHREAD_ONCE_INIT;

static void make_context(void) { context_error = libusb_init(&context); }

static libusb_context *usb_context(void) {
    pthread_once(&context_once, make_context);
    return context_error == 0 ? context : NULL;
}

static bool is_falcon(libusb_device *dev) {
    struct libusb_device_descriptor d;
    return libusb_get_device_descriptor(dev, &d) == 0 && d.idVendor == FALCON_USB_VENDOR &&
           d.idProduct == FALCON_USB_PRODUCT;
}

int falcon_usb_count(void) {
    libusb_context *ctx = usb_context();
    if (ctx == NULL) return 0;
    libusb_device **list;
    ssize_t n = libusb_get_device_list(ctx, &list);
    if (n < 0) return 0;
    int count = 0;
    for (ssize_t i = 0; i < n; i++) count += is_falcon(list[i]);
    libusb_free_device_list(list, 1);
    return count;
}

falcon_result falcon_usb_open(int index, falcon_usb **out, char *msg, size_t size) {
    libusb_context *ctx = usb_context();
    if (ctx == NULL)
        return falcon_fail(msg, size, FALCON_ERR_IO, "cannot start libusb: %s", libusb_strerror(context_error));
    libusb_device **list;
    ssize_t n = libusb_get_device_list(ctx, &list);
    if (n < 0) return falcon_fail(msg, size, FALCON_ERR_IO, "cannot list USB devices: %s", libusb_strerror((int)n));
    libusb_device *found = NULL;
    int seen = 0;
    for (ssize_t i = 0; i < n && found == NULL; i++)
        if (is_falcon(list[i]) && seen++ == index) found = list[i];
    if (found == NULL) {
        libusb_free_device_list(list, 1);
        if (seen == 0) return falcon_fail(msg, size, FALCON_ERR_NOT_FOUND, "no Novint Falcon connected (USB 0403:cb48)");
        return falcon_fail(msg, size, FALCON_ERR_NOT_FOUND, "no Novint Falcon at index %d: %d connected", index, seen);
    }
    falcon_usb *u = calloc(1, sizeof *u);
    if (u == NULL) {
        libusb_free_device_list(list, 1);
        return falcon_fail(msg, size, FALCON_ERR_IO, "out of memory");
    }
    snprintf(u->where, sizeof u->where, "USB bus %u device %u", libusb_get_bus_number(found),
             libusb_get_device_address(found));
    int r = libusb_open(found, &u->handle);
    libusb_free_device_list(list, 1);
    if (r != 0) {
        falcon_result code = r == LIBUSB_ERROR_ACCESS ? FALCON_ERR_ACCESS
                             : r == LIBUSB_ERROR_NO_DEVICE ? FALCON_ERR_NO_DEVICE : FALCON_ERR_IO;
        if (code == FALCON_ERR_ACCESS)
            falcon_fail(msg, size, code,
                        "no permission to open the Falcon (%s): install the udev rule %s into /etc/udev/rules.d/, "
                        "run 'udevadm control --reload-rules' and replug the Falcon", u->where, FALCON_UDEV_RULE);
        else
            falcon_fail(msg, size, code, "cannot open the Falcon (%s): %s", u->where, libusb_strerror(r));
        free(u);
        return code;
    }
    /* The FTDI's product id is Novint's own, so ftdi_sio should not bind; detach it if it did. */
    libusb_set_auto_detach_kernel_driver(u->handle, 1);
    r = libusb_claim_interface(u->handle, FALCON_USB_INTERFACE);
    if (r != 0) {
        falcon_result code = r == LIBUSB_ERROR_BUSY ? FALCON_ERR_BUSY
                             : r == LIBUSB_ERROR_NO_DEVICE ? FALCON_ERR_NO_DEVICE : FALCON_ERR_IO;
        if (code == FALCON_ERR_BUSY)
            falcon_fail(msg, size, code, "the Falcon (%s) is busy: another program has claimed it", u->where);
        else
            falcon_fail(msg, size, code, "cannot claim the Falcon's interface (%s): %s", u->where, libusb_strerror(r));
        libusb_close(u->handle);
        free(u);
        return code;
    }
    *out = u;
    return FALCON_OK;
}

const char *falcon_usb_where(const falcon_usb *u) { return u->where; }

static falcon_result usb_error(falcon_usb *u, int r, const char *what, char *msg, size_t size) {
    falcon_result code = r == LIBUSB_ERROR_NO_DEVICE ? FALCON_ERR_NO_DEVICE
                         : r == LIBUSB_ERROR_TIMEOUT ? FALCON_ERR_TIMEOUT : FALCON_ERR_IO;
    if (code == FALCON_ERR_NO_DEVICE)
        return falcon_fail(msg, size, code, "the Falcon (%s) was unplugged during %s", u->where, what);
    return falcon_fail(msg, size, code, "%s on the Falcon (%s) failed: %s", what, u->where, libusb_strerror(r));
}

/* ---- blocking transport ------------------------------------------------------------------- */

static falcon_result t_control(void *self, uint8_t request, uint16_t value, char *msg, size_t size) {
    falcon_usb *u = self;
    int r = libusb_control_transfer(u->handle, LIBUSB_REQUEST_TYPE_VENDOR | LIBUSB_RECIPIENT_DEVICE | LIBUSB_ENDPOINT_OUT,
                                    request, value, 0, NULL, 0, 1000);
    if (r < 0) {
        char what[48];
        snprintf(what, sizeof what, "FTDI request %u value 0x%04x", request, value);
        return usb_error(u, r, what, msg, size);
    }
    return FALCON_OK;
}

static falcon_result t_write(void *self, const uint8_t *data, size_t n, int timeout_ms, char *msg, size_t size) {
    falcon_usb *u = self;
    size_t done = 0;
    while (done < n) {
        int sent = 0;
        int r = libusb_bulk_transfer(u->handle, FALCON_EP_OUT, (unsigned char *)data + done, (int)(n - done), &sent,
                                     (unsigned)timeout_ms);
        done += (size_t)sent;
        if (r != 0) return usb_error(u, r, "a bulk write", msg, size);
    }
    return FALCON_OK;
}

/* Copies a transfer's payload: each 64-byte USB packet starts with two FTDI status bytes. */
static size_t strip_status(const uint8_t *raw, size_t n, uint8_t *payload) {
    size_t out = 0;
    for (size_t off = 0; off < n; off += FTDI_PACKET_SIZE) {
        size_t end = off + FTDI_PACKET_SIZE < n ? off + FTDI_PACKET_SIZE : n;
        if (end > off + FTDI_STATUS_BYTES) {
            memcpy(payload + out, raw + off + FTDI_STATUS_BYTES, end - off - FTDI_STATUS_BYTES);
            out += end - off - FTDI_STATUS_BYTES;
        }
    }
    return out;
}

static falcon_result t_read(void *self, uint8_t *data, size_t cap, size_t *got, int timeout_ms, char *msg,
                            size_t size) {
    falcon_usb *u = self;
    if (u->carry_len == 0) {
        uint8_t raw[FTDI_PACKET_SIZE];
        int n = 0;
        int r = libusb_bulk_transfer(u->handle, FALCON_EP_IN, raw, sizeof raw, &n, (unsigned)timeout_ms);
        if (r == LIBUSB_ERROR_TIMEOUT) {
            *got = 0;
            return FALCON_ERR_TIMEOUT;
        }
        if (r != 0) return usb_error(u, r, "a bulk read", msg, size);
        u->carry_len = strip_status(raw, (size_t)n, u->carry);
    }
    size_t take = u->carry_len < cap ? u->carry_len : cap;
    memcpy(data, u->carry, take);
    memmove(u->carry, u->carry + take, u->carry_len - take);
    u->carry_len -= take;
    *got = take;
    return FALCON_OK;
}

static const falcon_transport_ops usb_ops = {t_control, t_write, t_read};

falcon_transport falcon_usb_transport(falcon_usb *u) {
    falcon_transport t = {&usb_ops, u};
    return t;
}

/* ---- streaming I/O ------------------------------------------------------------------------ */

static void fail_stream(falcon_usb *u, falcon_result code, const char *fmt, const char *detail) {
    if (u->failure != FALCON_OK) return;
    u->failure = code;
    /* However it shows (a failed submit, a transfer's status), an unplug reads the same. */
    if (code == FALCON_ERR_NO_DEVICE) snprintf(u->failure_msg, sizeof u->failure_msg, "the Falcon (%s) was unplugged", u->where);
    else snprintf(u->failure_msg, sizeof u->failure_msg, fmt, u->where, detail);
}

static void transfer_failed(falcon_usb *u, enum libusb_transfer_status status, const char *endpoint) {
    switch (status) {
    case LIBUSB_TRANSFER_NO_DEVICE: fail_stream(u, FALCON_ERR_NO_DEVICE, "the Falcon (%s) was unplugged%s", ""); break;
    case LIBUSB_TRANSFER_STALL: fail_stream(u, FALCON_ERR_FAULT, "the Falcon (%s) stalled its bulk %s endpoint", endpoint); break;
    default: fail_stream(u, FALCON_ERR_IO, "a bulk %s transfer of the Falcon (%s) failed", endpoint); break;
    }
}

static void LIBUSB_CALL in_done(struct libusb_transfer *t) {
    falcon_usb *u = t->user_data;
    u->in_busy = false;
    if (t->status == LIBUSB_TRANSFER_CANCELLED) return;
    if (t->status != LIBUSB_TRANSFER_COMPLETED) {
        transfer_failed(u, t->status, "IN");
        return;
    }
    uint8_t payload[FTDI_PACKET_SIZE];
    size_t n = strip_status(t->buffer, (size_t)t->actual_length, payload);
    if (u->target != NULL) falcon_stream_push(u->target, payload, n);
    if (!u->streaming) return;
    /* Keep one read pending at all times: the FTDI answers it within its 1 ms latency. */
    int r = libusb_submit_transfer(t);
    if (r == 0) {
        u->in_busy = true;
    } else {
        fail_stream(u, r == LIBUSB_ERROR_NO_DEVICE ? FALCON_ERR_NO_DEVICE : FALCON_ERR_IO,
                    "cannot resubmit the Falcon's (%s) bulk read: %s", libusb_strerror(r));
    }
}

static void LIBUSB_CALL out_done(struct libusb_transfer *t) {
    falcon_usb *u = t->user_data;
    u->out_busy = false;
    if (t->status != LIBUSB_TRANSFER_COMPLETED && t->status != LIBUSB_TRANSFER_CANCELLED) transfer_failed(u, t->status, "OUT");
}

falcon_result falcon_usb_stream_start(falcon_usb *u, char *msg, size_t size) {
    u->in = libusb_alloc_transfer(0);
    u->out = libusb_alloc_transfer(0);
    if (u->in == NULL || u->out == NULL) return falcon_fail(msg, size, FALCON_ERR_IO, "out of memory for USB transfers");
    libusb_fill_bulk_transfer(u->in, u->handle, FALCON_EP_IN, u->in_buf, sizeof u->in_buf, in_done, u, 0);
    libusb_fill_bulk_transfer(u->out, u->handle, FALCON_EP_OUT, u->out_buf, sizeof u->out_buf, out_done, u, 0);
    u->streaming = true;
    int r = libusb_submit_transfer(u->in);
    if (r != 0) {
        u->streaming = false;
        return usb_error(u, r, "starting the bulk read", msg, size);
    }
    u->in_busy = true;
    return FALCON_OK;
}

falcon_result falcon_usb_stream_poll(falcon_usb *u, falcon_stream *s, char *msg, size_t size) {
    if (u->failure == FALCON_OK) {
        struct timeval zero = {0, 0};
        u->target = s;
        int r = libusb_handle_events_timeout_completed(usb_context(), &zero, NULL);
        u->target = NULL;
        if (r != 0 && r != LIBUSB_ERROR_INTERRUPTED && r != LIBUSB_ERROR_TIMEOUT)
            fail_stream(u, r == LIBUSB_ERROR_NO_DEVICE ? FALCON_ERR_NO_DEVICE : FALCON_ERR_IO,
                        "USB event handling for the Falcon (%s) failed: %s", libusb_strerror(r));
    }
    if (u->failure != FALCON_OK) return falcon_fail(msg, size, u->failure, "%s", u->failure_msg);
    return FALCON_OK;
}

falcon_result falcon_usb_stream_send(falcon_usb *u, const uint8_t packet[FALCON_PACKET_SIZE], bool *sent, char *msg,
                                     size_t size) {
    *sent = false;
    if (u->failure != FALCON_OK) return falcon_fail(msg, size, u->failure, "%s", u->failure_msg);
    if (u->out_busy) return FALCON_OK;
    memcpy(u->out_buf, packet, FALCON_PACKET_SIZE);
    int r = libusb_submit_transfer(u->out);
    if (r != 0) {
        fail_stream(u, r == LIBUSB_ERROR_NO_DEVICE ? FALCON_ERR_NO_DEVICE : FALCON_ERR_IO,
                    "cannot send to the Falcon (%s): %s", libusb_strerror(r));
        return falcon_fail(msg, size, u->failure, "%s", u->failure_msg);
    }
    u->out_busy = true;
    *sent = true;
    return FALCON_OK;
}

void falcon_usb_stream_stop(falcon_usb *u) {
    if (u->in == NULL) return;
    u->streaming = false;
    if (u->in_busy) libusb_cancel_transfer(u->in);
    if (u->out_busy) libusb_cancel_transfer(u->out);
    /* Wait for both callbacks; an unplugged device completes them at once, with NO_DEVICE. */
    for (int i = 0; i < 100 && (u->in_busy || u->out_busy); i++) {
        struct timeval tv = {0, 5000};
        libusb_handle_events_timeout_completed(usb_context(), &tv, NULL);
    }
    if (!u->in_busy) libusb_free_transfer(u->in);
    if (!u->out_busy) libusb_free_transfer(u->out);
    u->in = u->out = NULL;
}

void falcon_usb_close(falcon_usb *u) {
    if (u == NULL) return;
    falcon_usb_stream_stop(u);
    libusb_release_interface(u->handle, FALCON_USB_INTERFACE);
    libusb_close(u->handle);
    free(u);
}
