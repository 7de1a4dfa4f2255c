#ifndef TEDDYX_FALCON_FTDI_H
#define TEDDYX_FALCON_FTDI_H

/*
 * The FTDI FT232R in front of the Falcon's DSP: its vendor requests and the two setups the
 * driver needs, normal mode (firmware running, 1.5 Mbaud, 1 ms latency) and loader mode (the
 * DSP's boot loader, 9600 baud, 16 ms latency).
 */
#include "falcon_transport.h"

#define FALCON_USB_VENDOR 0x0403
#define FALCON_USB_PRODUCT 0xcb48
#define FALCON_USB_INTERFACE 0
#define FALCON_EP_OUT 0x02
#define FALCON_EP_IN 0x81
/* Every IN transfer starts with two FTDI modem-status bytes, which are not payload. */
#define FTDI_STATUS_BYTES 2
#define FTDI_PACKET_SIZE 64

/* Vendor requests (bmRequestType 0x40, wIndex 0). */
#define FTDI_REQ_RESET 0
#define FTDI_REQ_MODEM_CTRL 1
#define FTDI_REQ_FLOW_CTRL 2
#define FTDI_REQ_BAUD 3
#define FTDI_REQ_LINE 4
#define FTDI_REQ_LATENCY 9

#define FTDI_PURGE_RX 1
#define FTDI_PURGE_TX 2
#define FTDI_DTR_LOW 0x0100
#define FTDI_DTR_HIGH 0x0101
#define FTDI_RTS_LOW 0x0200
#define FTDI_LINE_8N1 0x0008

/* Baud divisors: 1.5 Mbaud for the firmware, 9600 for the loader handshake, then the image rate. */
#define FTDI_BAUD_NORMAL 0x0002
#define FTDI_BAUD_LOADER 0x4138
#define FTDI_BAUD_IMAGE 0x0015

falcon_result falcon_ftdi_normal_mode(const falcon_transport *t, char *msg, size_t size);
falcon_result falcon_ftdi_loader_mode(const falcon_transport *t, char *msg, size_t size);

/* Reads until exactly n payload bytes have arrived or timeout_ms has passed. */
falcon_result falcon_ftdi_read_exact(const falcon_transport *t, uint8_t *data, size_t n, int timeout_ms,
                                     char *msg, size_t size);

#endif
