#ifndef TEDDYX_FALCON_USBFS_H
#define TEDDYX_FALCON_USBFS_H

/*
 * An emulated Novint Falcon plugged into a umockdev testbed: a fake sysfs entry with the FT232R's
 * descriptors and a custom ioctl handler that plays the kernel's usbdevfs (URB submit, reap,
 * discard, claim) in front of the device model, so that libusb-1.0, unmodified, drives it over
 * its real code path: asynchronous URBs, FTDI status bytes, the 1 ms latency timer, unplug.
 *
 * The program must run under libumockdev-preload (umockdev-wrapper); the handler runs on
 * umockdev's own thread, so the same process (or a child started afterwards, which inherits
 * UMOCKDEV_DIR and LD_PRELOAD) can be the USB client.
 */
#include <stdbool.h>
#include <stddef.h>

#include "falcon_model.h"

typedef struct falcon_emulator falcon_emulator;

/* A testbed with one Falcon plugged in, its firmware running or not. NULL with a message. */
falcon_emulator *falcon_emulator_new(bool firmware_loaded, char *msg, size_t size);
void falcon_emulator_free(falcon_emulator *e);

/* The device model, locked against the handler thread until falcon_emulator_unlock. */
falcon_model *falcon_emulator_lock(falcon_emulator *e);
void falcon_emulator_unlock(falcon_emulator *e);

/* Delivers at most n payload bytes per IN transfer (0: as many as fit), splitting packets. */
void falcon_emulator_split(falcon_emulator *e, size_t n);
/* IN transfers fail with an endpoint stall (-EPIPE) while on. */
void falcon_emulator_stall_in(falcon_emulator *e, bool on);
/* Claiming the interface fails with EBUSY while on: another program holds the device. */
void falcon_emulator_busy(falcon_emulator *e, bool on);
/* Pulls the plug: every usbdevfs call fails with ENODEV and the device leaves sysfs. */
void falcon_emulator_unplug(falcon_emulator *e);
/* Plugs a fresh device in again (power cycled: no firmware, not homed). */
void falcon_emulator_replug(falcon_emulator *e, bool firmware_loaded);

/* How many URBs the emulated kernel has seen, for tests that check the transfers really ran. */
typedef struct {
    unsigned long submitted, reaped, discarded, in_completed_empty, control;
} falcon_emulator_stats;
void falcon_emulator_stats_get(falcon_emulator *e, falcon_emulator_stats *out);

#endif
