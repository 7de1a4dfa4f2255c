#include "falcon_usbfs.h"

#include <errno.h>
#include <linux/usbdevice_fs.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <time.h>
#include <umockdev.h>

#include "falcon/falcon_ftdi.h"

#define MAX_URBS 64
#define DEVNODE "/dev/bus/usb/001/002"
#define SYSPATH "/sys/devices/pci0000:00/0000:00:14.0/usb1/1-1"

typedef struct {
    UMockdevIoctlData *urb;  /* our reference to the client's struct usbdevfs_urb */
    UMockdevIoctlData *data; /* its buffer (a child of urb) */
    UMockdevIoctlClient *client;
    long long submitted_ns;
} urb_slot;

struct falcon_emulator {
    UMockdevTestbed *testbed;
    UMockdevIoctlBase *handler;
    pthread_mutex_t lock;
    falcon_model model;
    urb_slot pending[MAX_URBS]; /* bulk IN reads waiting for data, oldest first */
    int n_pending;
    urb_slot done[MAX_URBS];    /* finished URBs waiting to be reaped, oldest first */
    int n_done;
    size_t split;
    bool stall_in, busy, unplugged;
    falcon_emulator_stats stats;
};

/* FT232R descriptors with Novint's product id: device, configuration, interface, two bulk endpoints. */
static const guint8 descriptors[] = {
    18, 1, 0x00, 0x02, 0, 0, 0, 8, 0x03, 0x04, 0x48, 0xcb, 0x00, 0x06, 1, 2, 3, 1,
    9, 2, 32, 0, 1, 1, 0, 0xa0, 45,
    9, 4, 0, 0, 2, 0xff, 0xff, 0xff, 2,
    7, 5, FALCON_EP_IN, 2, 64, 0, 0,
    7, 5, FALCON_EP_OUT, 2, 64, 0, 0,
};
static const char *const strings[] = {NULL, "Novint Technologies Inc.", "FALCON HAPTIC", "FHS00042"};

static long long now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static void push(urb_slot *list, int *n, urb_slot s) {
    if (*n < MAX_URBS) list[(*n)++] = s;
    else g_object_unref(s.urb);
}

static urb_slot take_at(urb_slot *list, int *n, int i) {
    urb_slot s = list[i];
    memmove(list + i, list + i + 1, sizeof *list * (size_t)(*n - i - 1));
    (*n)--;
    return s;
}

static struct usbdevfs_urb *urb_of(const urb_slot *s) { return (struct usbdevfs_urb *)s->urb->data; }

static void finish(falcon_emulator *e, urb_slot s, int status, int actual) {
    urb_of(&s)->status = status;
    urb_of(&s)->actual_length = actual;
    push(e->done, &e->n_done, s);
}

/* A control URB: the FTDI's vendor requests and the standard string descriptors. */
static void control(falcon_emulator *e, urb_slot s) {
    e->stats.control++;
    uint8_t *buf = s.data->data;
    uint8_t type = buf[0], request = buf[1];
    uint16_t value = (uint16_t)(buf[2] | buf[3] << 8), length = (uint16_t)(buf[6] | buf[7] << 8);
    if (type == 0x40) {
        falcon_model_control(&e->model, request, value);
        finish(e, s, 0, 0);
    } else if (type == 0x80 && request == 6 && (value >> 8) == 3) {
        uint8_t desc[128];
        int n;
        int index = value & 0xff;
        if (index == 0) {
            n = 4, desc[2] = 0x09, desc[3] = 0x04; /* US English */
        } else if (index < 4) {
            const char *str = strings[index];
            n = 2;
            for (const char *c = str; *c != '\0' && n + 2 <= (int)sizeof desc; c++) desc[n++] = (uint8_t)*c, desc[n++] = 0;
        } else {
            finish(e, s, -EPIPE, 0);
            return;
        }
        desc[0] = (uint8_t)n, desc[1] = 3;
        if (n > length) n = length;
        if (n > s.data->data_len - 8) n = s.data->data_len - 8;
        memcpy(buf + 8, desc, (size_t)n);
        finish(e, s, 0, n);
    } else {
        finish(e, s, -EPIPE, 0); /* unsupported request: the device stalls endpoint 0 */
    }
}

/* Completes the oldest pending read if the FTDI would now: data waiting, or the latency timer ran out. */
static void serve_reads(falcon_emulator *e) {
    while (e->n_pending > 0) {
        urb_slot *s = &e->pending[0];
        if (e->stall_in) {
            finish(e, take_at(e->pending, &e->n_pending, 0), -EPIPE, 0);
            continue;
        }
        size_t room = (size_t)urb_of(s)->buffer_length - FTDI_STATUS_BYTES;
        if (room > FTDI_PACKET_SIZE - FTDI_STATUS_BYTES) room = FTDI_PACKET_SIZE - FTDI_STATUS_BYTES;
        if (e->split > 0 && room > e->split) room = e->split;
        bool waited = now_ns() - s->submitted_ns >= (long long)e->model.latency_ms * 1000000LL;
        if (e->model.rx_len == 0 && !waited) return;
        uint8_t *buf = s->data->data;
        buf[0] = 0x31, buf[1] = 0x60; /* FTDI modem and line status */
        size_t n = falcon_model_take(&e->model, buf + FTDI_STATUS_BYTES, room);
        if (n == 0) e->stats.in_completed_empty++;
        finish(e, take_at(e->pending, &e->n_pending, 0), 0, (int)(n + FTDI_STATUS_BYTES));
    }
}

static void submit(falcon_emulator *e, UMockdevIoctlClient *client, UMockdevIoctlData *arg) {
    GError *err = NULL;
    UMockdevIoctlData *urb = umockdev_ioctl_data_resolve(arg, 0, sizeof(struct usbdevfs_urb), &err);
    if (urb == NULL) {
        g_clear_error(&err);
        umockdev_ioctl_client_complete(client, -1, EFAULT);
        return;
    }
    struct usbdevfs_urb *u = (struct usbdevfs_urb *)urb->data;
    UMockdevIoctlData *data = NULL;
    if (u->buffer_length > 0) {
        data = umockdev_ioctl_data_resolve(urb, G_STRUCT_OFFSET(struct usbdevfs_urb, buffer), (gsize)u->buffer_length, &err);
        if (data == NULL) {
            g_clear_error(&err);
            umockdev_ioctl_client_complete(client, -1, EFAULT);
            return;
        }
    }
    e->stats.submitted++;
    urb_slot s = {g_object_ref(urb), data, client, now_ns()};
    if (u->type == USBDEVFS_URB_TYPE_CONTROL && data != NULL && u->buffer_length >= 8) {
        control(e, s);
    } else if (u->type == USBDEVFS_URB_TYPE_BULK && u->endpoint == FALCON_EP_OUT) {
        falcon_model_host_write(&e->model, data != NULL ? data->data : NULL, (size_t)u->buffer_length);
        finish(e, s, 0, u->buffer_length);
    } else if (u->type == USBDEVFS_URB_TYPE_BULK && u->endpoint == FALCON_EP_IN && data != NULL) {
        push(e->pending, &e->n_pending, s);
    } else {
        g_object_unref(s.urb);
        umockdev_ioctl_client_complete(client, -1, EINVAL);
        return;
    }
    umockdev_ioctl_client_complete(client, 0, 0);
}

static void reap(falcon_emulator *e, UMockdevIoctlClient *client, UMockdevIoctlData *arg) {
    serve_reads(e);
    for (int i = 0; i < e->n_done; i++) {
        if (e->done[i].client != client) continue;
        GError *err = NULL;
        UMockdevIoctlData *ptr = umockdev_ioctl_data_resolve(arg, 0, sizeof(void *), &err);
        if (ptr == NULL) {
            g_clear_error(&err);
            umockdev_ioctl_client_complete(client, -1, EFAULT);
            return;
        }
        urb_slot s = take_at(e->done, &e->n_done, i);
        /* The client gets back the address of its own URB, with status, length and data filled in. */
        umockdev_ioctl_data_set_ptr(ptr, 0, s.urb);
        g_object_unref(s.urb);
        e->stats.reaped++;
        umockdev_ioctl_client_complete(client, 0, 0);
        return;
    }
    umockdev_ioctl_client_complete(client, -1, EAGAIN);
}

static void discard(falcon_emulator *e, UMockdevIoctlClient *client, UMockdevIoctlData *arg) {
    gulong addr = *(gulong *)arg->data;
    for (int i = 0; i < e->n_pending; i++) {
        if (e->pending[i].client == client && e->pending[i].urb->client_addr == addr) {
            e->stats.discarded++;
            finish(e, take_at(e->pending, &e->n_pending, i), -ENOENT, 0);
            umockdev_ioctl_client_complete(client, 0, 0);
            return;
        }
    }
    umockdev_ioctl_client_complete(client, -1, EINVAL); /* already completed */
}

static gboolean handle_ioctl(UMockdevIoctlBase *handler, UMockdevIoctlClient *client, gpointer user) {
    (void)handler;
    falcon_emulator *e = user;
    gulong request = umockdev_ioctl_client_get_request(client);
    UMockdevIoctlData *arg = umockdev_ioctl_client_get_arg(client);
    pthread_mutex_lock(&e->lock);
    if (e->unplugged && (request == USBDEVFS_REAPURBNDELAY || request == USBDEVFS_REAPURB)) {
        /* As the kernel does: URBs killed by the disconnect are reaped first, then ENODEV. */
        bool mine = false;
        for (int i = 0; i < e->n_done && !mine; i++) mine = e->done[i].client == client;
        if (mine) reap(e, client, arg);
        else umockdev_ioctl_client_complete(client, -1, ENODEV);
    } else if (e->unplugged) {
        umockdev_ioctl_client_complete(client, -1, ENODEV);
    } else if (request == USBDEVFS_SUBMITURB) {
        submit(e, client, arg);
    } else if (request == USBDEVFS_REAPURBNDELAY || request == USBDEVFS_REAPURB) {
        reap(e, client, arg);
    } else if (request == USBDEVFS_DISCARDURB) {
        discard(e, client, arg);
    } else if (request == USBDEVFS_CLAIMINTERFACE) {
        umockdev_ioctl_client_complete(client, e->busy ? -1 : 0, e->busy ? EBUSY : 0);
    } else if (request == USBDEVFS_RELEASEINTERFACE || request == USBDEVFS_CLEAR_HALT || request == USBDEVFS_RESET) {
        umockdev_ioctl_client_complete(client, 0, 0);
    } else if (request == USBDEVFS_GET_CAPABILITIES) {
        GError *err = NULL;
        UMockdevIoctlData *caps = umockdev_ioctl_data_resolve(arg, 0, sizeof(guint32), &err);
        if (caps != NULL) *(guint32 *)caps->data = USBDEVFS_CAP_BULK_CONTINUATION | USBDEVFS_CAP_NO_PACKET_SIZE_LIM;
        g_clear_error(&err);
        umockdev_ioctl_client_complete(client, caps != NULL ? 0 : -1, caps != NULL ? 0 : EFAULT);
    } else if (request == USBDEVFS_GETDRIVER || request == USBDEVFS_IOCTL) {
        umockdev_ioctl_client_complete(client, -1, ENODATA); /* no kernel driver bound */
    } else {
        umockdev_ioctl_client_complete(client, -1, ENOTTY);
    }
    pthread_mutex_unlock(&e->lock);
    return TRUE;
}

static bool plug(falcon_emulator *e, char *msg, size_t size) {
    GString *rec = g_string_new(NULL);
    g_string_append_printf(rec,
                           "P: %s\nN: bus/usb/001/002\nE: SUBSYSTEM=usb\nE: DEVNAME=" DEVNODE "\nE: DEVTYPE=usb_device\n"
                           "E: BUSNUM=001\nE: DEVNUM=002\nE: PRODUCT=403/cb48/600\n"
                           "A: busnum=1\\n\nA: devnum=2\\n\nA: speed=12\\n\nA: dev=189:1\\n\n"
                           "A: bConfigurationValue=1\\n\nA: idVendor=0403\\n\nA: idProduct=cb48\\n\n"
                           "A: manufacturer=%s\\n\nA: product=%s\\n\nA: serial=%s\\n\nH: descriptors=",
                           SYSPATH + 4, strings[1], strings[2], strings[3]);
    for (size_t i = 0; i < sizeof descriptors; i++) g_string_append_printf(rec, "%02X", descriptors[i]);
    g_string_append_c(rec, '\n');
    GError *err = NULL;
    bool ok = umockdev_testbed_add_from_string(e->testbed, rec->str, &err) &&
              umockdev_testbed_attach_ioctl(e->testbed, DEVNODE, e->handler, &err);
    g_string_free(rec, TRUE);
    if (!ok) {
        snprintf(msg, size, "cannot emulate the Falcon: %s", err != NULL ? err->message : "umockdev failed");
        g_clear_error(&err);
    }
    return ok;
}

falcon_emulator *falcon_emulator_new(bool firmware_loaded, char *msg, size_t size) {
    const char *preload = getenv("LD_PRELOAD");
    if (preload == NULL || strstr(preload, "libumockdev-preload") == NULL) {
        snprintf(msg, size, "not running under libumockdev-preload (use umockdev-wrapper)");
        return NULL;
    }
    falcon_emulator *e = g_new0(falcon_emulator, 1);
    pthread_mutex_init(&e->lock, NULL);
    falcon_model_init(&e->model, firmware_loaded);
    e->testbed = umockdev_testbed_new();
    e->handler = umockdev_ioctl_base_new();
    g_signal_connect(e->handler, "handle-ioctl", G_CALLBACK(handle_ioctl), e);
    if (!plug(e, msg, size)) {
        falcon_emulator_free(e);
        return NULL;
    }
    return e;
}

static void drop_urbs(falcon_emulator *e) {
    while (e->n_pending > 0) g_object_unref(take_at(e->pending, &e->n_pending, 0).urb);
    while (e->n_done > 0) g_object_unref(take_at(e->done, &e->n_done, 0).urb);
}

void falcon_emulator_free(falcon_emulator *e) {
    if (e == NULL) return;
    pthread_mutex_lock(&e->lock);
    drop_urbs(e);
    pthread_mutex_unlock(&e->lock);
    g_clear_object(&e->testbed);
    g_clear_object(&e->handler);
    pthread_mutex_destroy(&e->lock);
    g_free(e);
}

falcon_model *falcon_emulator_lock(falcon_emulator *e) {
    pthread_mutex_lock(&e->lock);
    return &e->model;
}

void falcon_emulator_unlock(falcon_emulator *e) { pthread_mutex_unlock(&e->lock); }

void falcon_emulator_split(falcon_emulator *e, size_t n) {
    pthread_mutex_lock(&e->lock);
    e->split = n;
    pthread_mutex_unlock(&e->lock);
}

void falcon_emulator_stall_in(falcon_emulator *e, bool on) {
    pthread_mutex_lock(&e->lock);
    e->stall_in = on;
    pthread_mutex_unlock(&e->lock);
}

void falcon_emulator_busy(falcon_emulator *e, bool on) {
    pthread_mutex_lock(&e->lock);
    e->busy = on;
    pthread_mutex_unlock(&e->lock);
}

void falcon_emulator_unplug(falcon_emulator *e) {
    pthread_mutex_lock(&e->lock);
    e->unplugged = true;
    /* The kernel kills in-flight URBs with -ESHUTDOWN; libusb reports them as LIBUSB_TRANSFER_NO_DEVICE. */
    while (e->n_pending > 0) finish(e, take_at(e->pending, &e->n_pending, 0), -ESHUTDOWN, 0);
    pthread_mutex_unlock(&e->lock);
    umockdev_testbed_uevent(e->testbed, SYSPATH, "remove");
    umockdev_testbed_remove_device(e->testbed, SYSPATH);
}

void falcon_emulator_replug(falcon_emulator *e, bool firmware_loaded) {
    char msg[200];
    if (!e->unplugged) falcon_emulator_unplug(e);
    umockdev_testbed_detach_ioctl(e->testbed, DEVNODE, NULL);
    pthread_mutex_lock(&e->lock);
    drop_urbs(e);
    falcon_model_init(&e->model, firmware_loaded);
    e->unplugged = false;
    pthread_mutex_unlock(&e->lock);
    if (plug(e, msg, sizeof msg)) umockdev_testbed_uevent(e->testbed, SYSPATH, "add");
    else fprintf(stderr, "%s\n", msg);
}

void falcon_emulator_stats_get(falcon_emulator *e, falcon_emulator_stats *out) {
    pthread_mutex_lock(&e->lock);
    *out = e->stats;
    pthread_mutex_unlock(&e->lock);
}
