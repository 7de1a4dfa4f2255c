#include "falcon_model.h"

#include <math.h>
#include <string.h>

#include "falcon/falcon_ftdi.h"
#include "falcon/falcon_kinematics.h"

#define MASS 0.05          /* kg: grip and arms as the hand feels them */
#define DAMPING 4.0        /* N s/m */
#define HAND_STIFFNESS 300 /* N/m: how firmly a light hold pulls the grip back */
#define TICK 0.001         /* s: one command packet per servo tick */

void falcon_model_fake_image(uint8_t image[MODEL_IMAGE_SIZE]) {
    uint32_t x = 0x2545F491u;
    for (size_t i = 0; i < MODEL_IMAGE_SIZE; i++) {
        x ^= x << 13, x ^= x >> 17, x ^= x << 5;
        image[i] = (uint8_t)x;
    }
}

void falcon_model_init(falcon_model *m, bool firmware_loaded) {
    memset(m, 0, sizeof *m);
    m->stage = firmware_loaded ? MODEL_RUNNING : MODEL_LOADER;
    m->baud = FTDI_BAUD_NORMAL;
    m->latency_ms = 16;
    m->pos[2] = m->hand[2] = 0.125;
    m->hand_mode = HAND_SPRING;
    /* Encoders count from wherever the arms were at power-up until they are homed. */
    m->encoder_offset[0] = 1234, m->encoder_offset[1] = -777, m->encoder_offset[2] = 321;
    m->corrupt_echo_at = -1;
    m->seed = 0x9E3779B97F4A7C15ull;
}

static void rx_put(falcon_model *m, const uint8_t *data, size_t n) {
    if (m->rx_len + n > MODEL_RX_CAPACITY) n = MODEL_RX_CAPACITY - m->rx_len; /* FIFO full: lost */
    memcpy(m->rx + m->rx_len, data, n);
    m->rx_len += n;
}

size_t falcon_model_take(falcon_model *m, uint8_t *data, size_t cap) {
    size_t n = m->rx_len < cap ? m->rx_len : cap;
    memcpy(data, m->rx, n);
    memmove(m->rx, m->rx + n, m->rx_len - n);
    m->rx_len -= n;
    return n;
}

void falcon_model_control(falcon_model *m, uint8_t request, uint16_t value) {
    switch (request) {
    case FTDI_REQ_RESET:
        if (value == FTDI_PURGE_RX) m->rx_len = 0;
        if (value == FTDI_PURGE_TX) m->cmd_len = 0, m->line_len = 0;
        break;
    case FTDI_REQ_MODEM_CTRL: {
        bool was = m->dtr;
        if ((value & 0xff00) == 0x0100) m->dtr = value & 1;
        if ((value & 0xff00) == 0x0200) m->rts = value & 1;
        /* A DTR rising edge with RTS low resets the DSP into its boot loader. */
        if (!was && m->dtr && !m->rts) {
            m->stage = MODEL_LOADER;
            m->line_len = m->image_len = m->cmd_len = 0;
        }
        break;
    }
    case FTDI_REQ_BAUD: m->baud = value; break;
    case FTDI_REQ_LATENCY: m->latency_ms = value; break;
    default: break;
    }
}

static double next_random(falcon_model *m) {
    m->seed ^= m->seed >> 12, m->seed ^= m->seed << 25, m->seed ^= m->seed >> 27;
    return (double)((m->seed * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}

void falcon_model_encoders(const falcon_model *m, int16_t enc[3]) {
    double th[3] = {0, 0, 0};
    falcon_inverse(m->pos, th);
    for (int i = 0; i < 3; i++) {
        long e = lround(falcon_encoder_from_angle(th[i]));
        if (!(m->homed & (1 << i))) e += m->encoder_offset[i];
        enc[i] = (int16_t)(e > INT16_MAX ? INT16_MAX : e < INT16_MIN ? INT16_MIN : e);
    }
}

void falcon_model_set_path(falcon_model *m, const double (*points)[3], int n, int ticks_each) {
    if (n > MODEL_PATH_MAX) n = MODEL_PATH_MAX;
    memcpy(m->path, points, sizeof(double[3]) * (size_t)n);
    m->path_len = n;
    m->path_ticks = ticks_each > 0 ? ticks_each : 1;
    m->path_tick = 0;
    m->hand_mode = HAND_PATH;
}

static void follow_path(falcon_model *m) {
    if (m->path_len == 0) return;
    long seg = m->path_tick / m->path_ticks;
    double t = (double)(m->path_tick % m->path_ticks) / m->path_ticks;
    if (seg >= m->path_len - 1) {
        /* The path is over: the hand relaxes to a light hold where it ended. */
        memcpy(m->pos, m->path[m->path_len - 1], sizeof m->pos);
        memcpy(m->hand, m->pos, sizeof m->hand);
        m->hand_mode = HAND_SPRING;
        m->path_len = 0;
    } else {
        for (int i = 0; i < 3; i++) m->pos[i] = m->path[seg][i] + t * (m->path[seg + 1][i] - m->path[seg][i]);
    }
    m->path_tick++;
    memset(m->vel, 0, sizeof m->vel);
}

/* Homing: an arm finds its index once pulled all the way out and pushed back in. */
static void update_homing(falcon_model *m, bool homing_mode) {
    if (!homing_mode) return;
    double out_pos[3] = {0, 0, 0.150}, centre[3] = {0, 0, 0.125}, th_out[3], th_mid[3], th[3];
    if (!falcon_inverse(out_pos, th_out) || !falcon_inverse(centre, th_mid) || !falcon_inverse(m->pos, th)) return;
    for (int i = 0; i < 3; i++) {
        double dir = th_out[i] > th_mid[i] ? 1.0 : -1.0;
        if (dir * (th[i] - th_out[i]) >= 0) m->pulled_out |= (uint8_t)(1 << i);
        if ((m->pulled_out & (1 << i)) && dir * (th[i] - th_mid[i]) <= 0) m->homed |= (uint8_t)(1 << i);
    }
}

static void apply_command(falcon_model *m, const falcon_command *c) {
    m->commands++;
    m->last_command = *c;
    double tau[3], force[3] = {0, 0, 0};
    falcon_torques_from_commands(c->motor, tau);
    if (m->homed == FALCON_HOMED_ALL) falcon_force_from_torques(m->pos, tau, force);
    memcpy(m->last_force, force, sizeof force);
    double mag = sqrt(force[0] * force[0] + force[1] * force[1] + force[2] * force[2]);
    if (mag > m->max_force) m->max_force = mag;
    if (c->motor[0] || c->motor[1] || c->motor[2]) m->forced_commands++;
    if (m->homed == FALCON_HOMED_ALL) m->commands_since_homed++;

    if (m->hand_mode == HAND_PATH) {
        follow_path(m);
    } else {
        /* Semi-implicit Euler: m a = F_device + k (hand - x) - c v. */
        for (int i = 0; i < 3; i++) {
            double acc = (force[i] + HAND_STIFFNESS * (m->hand[i] - m->pos[i]) - DAMPING * m->vel[i]) / MASS;
            m->vel[i] += acc * TICK;
            m->pos[i] += m->vel[i] * TICK;
        }
    }
    update_homing(m, c->homing_mode);
}

static void answer(falcon_model *m) {
    if (m->mute) return;
    uint8_t pkt[FALCON_PACKET_SIZE];
    if (m->garbage) {
        /* Line noise that never contains a frame start. */
        for (int i = 0; i < FALCON_PACKET_SIZE; i++) {
            uint8_t b = (uint8_t)(next_random(m) * 256);
            pkt[i] = b == '<' ? 0x00 : b;
        }
    } else {
        falcon_report r;
        falcon_model_encoders(m, r.encoder);
        r.buttons = m->buttons;
        r.homed = m->homed;
        falcon_encode_report(&r, pkt);
    }
    rx_put(m, pkt, sizeof pkt);
}

static void running_byte(falcon_model *m, uint8_t b) {
    if (m->cmd_len == 0 && b != '<') {
        m->bad_commands++;
        return;
    }
    m->cmd_buf[m->cmd_len++] = b;
    if (m->cmd_len < FALCON_PACKET_SIZE) return;
    m->cmd_len = 0;
    falcon_command c;
    if (!falcon_decode_command(m->cmd_buf, &c)) {
        m->bad_commands++;
        return;
    }
    apply_command(m, &c);
    answer(m);
}

static void loader_byte(falcon_model *m, uint8_t b) {
    static const uint8_t hello[] = {0x0a, 0x43, 0x0d};
    static const uint8_t reply[] = {0x0a, 0x44, 0x2c, 0x0d};
    switch (m->stage) {
    case MODEL_LOADER:
        if (m->baud != FTDI_BAUD_LOADER) return; /* wrong rate: framing errors, nothing heard */
        if (m->line_len < sizeof m->line) m->line[m->line_len++] = b;
        if (m->line_len >= sizeof hello &&
            memcmp(m->line + m->line_len - sizeof hello, hello, sizeof hello) == 0) {
            if (m->deaf_hellos > 0) {
                m->deaf_hellos--;
                m->line_len = 0;
                break;
            }
            rx_put(m, reply, sizeof reply);
            m->stage = MODEL_LOADER_SYNC;
            m->line_len = 0;
        }
        break;
    case MODEL_LOADER_SYNC:
        if (m->baud == FTDI_BAUD_IMAGE && !m->dtr && b == 0x41) {
            rx_put(m, &b, 1);
            m->stage = MODEL_LOADER_IMAGE;
            m->image_len = 0;
        }
        break;
    case MODEL_LOADER_IMAGE: {
        if (m->baud != FTDI_BAUD_IMAGE) return;
        uint8_t echo = (int)m->image_len == m->corrupt_echo_at ? (uint8_t)(b ^ 0x5a) : b;
        rx_put(m, &echo, 1);
        m->image[m->image_len++] = b;
        if (m->image_len == MODEL_IMAGE_SIZE) {
            uint8_t expected[MODEL_IMAGE_SIZE];
            falcon_model_fake_image(expected);
            /* A wrong image does not boot: the DSP stays silent in its loader. */
            m->stage = memcmp(expected, m->image, MODEL_IMAGE_SIZE) == 0 ? MODEL_RUNNING : MODEL_LOADER;
            m->image_len = 0;
            m->line_len = 0;
        }
        break;
    }
    case MODEL_RUNNING: break;
    }
}

void falcon_model_host_write(falcon_model *m, const uint8_t *data, size_t n) {
    for (size_t i = 0; i < n; i++) {
        if (m->stage == MODEL_RUNNING) {
            if (m->baud == FTDI_BAUD_NORMAL) running_byte(m, data[i]);
        } else {
            loader_byte(m, data[i]);
        }
    }
}
