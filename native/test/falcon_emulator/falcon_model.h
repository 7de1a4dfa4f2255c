#ifndef TEDDYX_FALCON_MODEL_H
#define TEDDYX_FALCON_MODEL_H

/*
 * An emulated Novint Falcon behind its FTDI bridge, for tests: the FTDI's vendor requests and
 * receive FIFO, the DSP's boot loader (handshake, 0x41 echo, image echo), the firmware's packet
 * protocol, homing, and an end effector that moves under the commanded force. It knows nothing
 * about USB transfers: the usbdevfs emulation and the in-memory test transport sit on top.
 *
 * Not thread safe: callers serialise access (the usbdevfs emulation holds its own lock).
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "falcon/falcon_packet.h"

typedef enum {
    MODEL_LOADER,      /* booted into the loader, waiting for the handshake */
    MODEL_LOADER_SYNC, /* handshake done, waiting for 0x41 at the image rate */
    MODEL_LOADER_IMAGE,/* receiving (and echoing) the image */
    MODEL_RUNNING      /* firmware running: one report per command */
} falcon_model_stage;

/* How the user's hand holds the grip. */
typedef enum {
    HAND_SPRING, /* a light hold: the effector moves under the force, pulled back to the hand */
    HAND_PATH    /* a firm hold: the effector follows the hand path exactly */
} falcon_hand_mode;

#define MODEL_IMAGE_SIZE 4000
#define MODEL_RX_CAPACITY 8192
#define MODEL_PATH_MAX 16

typedef struct {
    /* FTDI */
    uint16_t baud;
    uint16_t latency_ms;
    bool dtr, rts;
    uint8_t rx[MODEL_RX_CAPACITY];
    size_t rx_len;

    /* DSP */
    falcon_model_stage stage;
    uint8_t line[32];
    size_t line_len;
    uint8_t image[MODEL_IMAGE_SIZE];
    size_t image_len;
    uint8_t cmd_buf[FALCON_PACKET_SIZE];
    size_t cmd_len;

    /* Arms and end effector */
    double pos[3], vel[3];
    falcon_hand_mode hand_mode;
    double hand[3];                 /* where the hand holds the grip */
    double path[MODEL_PATH_MAX][3]; /* HAND_PATH waypoints, one every path_ticks packets */
    int path_len, path_ticks;
    long path_tick;
    int16_t encoder_offset[3];      /* unknown until homed */
    uint8_t homed;
    uint8_t pulled_out;
    uint8_t buttons;

    /* What the host asked for, as the device saw it */
    uint64_t commands;          /* valid command packets */
    uint64_t bad_commands;      /* malformed ones */
    uint64_t forced_commands;   /* with a non-zero motor command */
    falcon_command last_command;
    double last_force[3];       /* force the last command produces at the effector (N) */
    double max_force;           /* largest |F| commanded so far */
    uint64_t commands_since_homed;

    /* Faults to inject */
    int corrupt_echo_at;  /* image byte whose echo is flipped, -1 for none */
    int deaf_hellos;      /* loader handshakes ignored before the loader answers */
    bool garbage;         /* reports replaced by noise */
    bool mute;            /* firmware stops answering */
    uint64_t seed;
} falcon_model;

/* A fresh device: powered, no firmware (unless firmware_loaded), arms not homed. */
void falcon_model_init(falcon_model *m, bool firmware_loaded);

/* The fake image the emulated loader accepts: deterministic bytes, nothing of Novint's. */
void falcon_model_fake_image(uint8_t image[MODEL_IMAGE_SIZE]);

void falcon_model_control(falcon_model *m, uint8_t request, uint16_t value);
void falcon_model_host_write(falcon_model *m, const uint8_t *data, size_t n);
/* Takes up to cap bytes from the FTDI's receive FIFO. */
size_t falcon_model_take(falcon_model *m, uint8_t *data, size_t cap);

/* Sets a hand path of n waypoints, ticks_each command packets apart (HAND_PATH). */
void falcon_model_set_path(falcon_model *m, const double (*points)[3], int n, int ticks_each);
/* The encoders the device would report now. */
void falcon_model_encoders(const falcon_model *m, int16_t enc[3]);

#endif
