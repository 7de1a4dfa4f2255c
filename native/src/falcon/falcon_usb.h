#ifndef TEDDYX_FALCON_USB_H
#define TEDDYX_FALCON_USB_H

/*
 * The Falcon over libusb-1.0: discovery by vendor and product id, opening and claiming the FTDI
 * interface, the blocking transport the setup sequences use, and the streaming I/O of the servo
 * loop, which keeps one asynchronous bulk IN transfer always pending and sends one 16-byte
 * packet per tick with an asynchronous bulk OUT transfer, never blocking the servo thread.
 */
#include <stdbool.h>
#include <stdint.h>

#include "falcon_packet.h"
#include "falcon_transport.h"

typedef struct falcon_usb falcon_usb;

/* Falcons connected now (0 when libusb cannot start). */
int falcon_usb_count(void);

/* Opens and claims the index-th Falcon. Errors: not found, no permission (naming the udev rule), busy. */
falcon_result falcon_usb_open(int index, falcon_usb **out, char *msg, size_t size);
void falcon_usb_close(falcon_usb *u);

/* "USB bus 1 device 2": where the Falcon is, for messages. */
const char *falcon_usb_where(const falcon_usb *u);

/* The blocking transport; not to be used while the stream runs. */
falcon_transport falcon_usb_transport(falcon_usb *u);

falcon_result falcon_usb_stream_start(falcon_usb *u, char *msg, size_t size);
/*
 * Completes whatever transfers have finished, without waiting, and appends their payload (the
 * FTDI status bytes removed) to s. An error (unplugged, endpoint stalled, transfer failed) is
 * sticky: every later call returns it.
 */
falcon_result falcon_usb_stream_poll(falcon_usb *u, falcon_stream *s, char *msg, size_t size);
/* Sends one packet; *sent is false (not an error) while the previous packet is still in flight. */
falcon_result falcon_usb_stream_send(falcon_usb *u, const uint8_t packet[FALCON_PACKET_SIZE], bool *sent, char *msg,
                                     size_t size);
/* Cancels the transfers and waits (briefly) for them to finish. */
void falcon_usb_stream_stop(falcon_usb *u);

#endif
