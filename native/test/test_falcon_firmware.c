/*
 * The FTDI setup sequences and the firmware loader, against the emulated Falcon reached through
 * an in-memory transport (no USB): the same device model the umockdev emulation uses.
 */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "test_random.h"
#include "falcon/falcon_firmware.h"
#include "falcon/falcon_ftdi.h"
#include "falcon_emulator/falcon_model.h"

typedef struct {
    falcon_model model;
    uint16_t requests[64][2];
    int n_requests;
} memory_line;

static falcon_result mem_control(void *self, uint8_t request, uint16_t value, char *msg, size_t size) {
    (void)msg, (void)size;
    memory_line *l = self;
    if (l->n_requests < 64) l->requests[l->n_requests][0] = request, l->requests[l->n_requests++][1] = value;
    falcon_model_control(&l->model, request, value);
    return FALCON_OK;
}

static falcon_result mem_write(void *self, const uint8_t *data, size_t n, int timeout_ms, char *msg, size_t size) {
    (void)timeout_ms, (void)msg, (void)size;
    falcon_model_host_write(&((memory_line *)self)->model, data, n);
    return FALCON_OK;
}

static falcon_result mem_read(void *self, uint8_t *data, size_t cap, size_t *got, int timeout_ms, char *msg,
                              size_t size) {
    (void)timeout_ms, (void)msg, (void)size;
    memory_line *l = self;
    /* One FTDI packet carries at most 62 payload bytes; an empty FIFO answers after the latency. */
    *got = falcon_model_take(&l->model, data, cap < 62 ? cap : 62);
    if (*got == 0) nanosleep(&(struct timespec){0, 1000000}, NULL);
    return FALCON_OK;
}

static const falcon_transport_ops memory_ops = {mem_control, mem_write, mem_read};

static void normal_mode_sends_the_documented_sequence(void) {
    memory_line l;
    memset(&l, 0, sizeof l);
    falcon_model_init(&l.model, true);
    falcon_transport t = {&memory_ops, &l};
    CHECK(falcon_ftdi_normal_mode(&t, NULL, 0) == FALCON_OK);
    /* purge RX, purge TX, latency 1 ms, baud divisor 2 (1.5 Mbaud), purge RX, purge TX */
    const uint16_t expected[][2] = {{0, 1}, {0, 2}, {9, 1}, {3, 2}, {0, 1}, {0, 2}};
    CHECK(l.n_requests == 6);
    CHECK(memcmp(l.requests, expected, sizeof expected) == 0);
}

static void loader_mode_sends_the_documented_sequence(void) {
    memory_line l;
    memset(&l, 0, sizeof l);
    falcon_model_init(&l.model, true);
    falcon_transport t = {&memory_ops, &l};
    CHECK(falcon_ftdi_loader_mode(&t, NULL, 0) == FALCON_OK);
    /* purge RX/TX, latency 16, baud 0x4138, 8N1, flow off, RTS low, DTR low, DTR high */
    const uint16_t expected[][2] = {{0, 1}, {0, 2}, {9, 16}, {3, 0x4138}, {4, 8}, {2, 0},
                                    {1, 0x0200}, {1, 0x0100}, {1, 0x0101}};
    CHECK(l.n_requests == 9);
    CHECK(memcmp(l.requests, expected, sizeof expected) == 0);
    CHECK(l.model.stage == MODEL_LOADER); /* the DTR edge reset the DSP */
}

static void a_fresh_falcon_has_no_firmware_and_loads_it(void) {
    memory_line l;
    memset(&l, 0, sizeof l);
    falcon_model_init(&l.model, false);
    falcon_transport t = {&memory_ops, &l};
    CHECK(!falcon_firmware_running(&t, 100));
    uint8_t image[MODEL_IMAGE_SIZE];
    falcon_model_fake_image(image);
    char msg[256] = "";
    CHECK(falcon_firmware_load(&t, image, sizeof image, msg, sizeof msg) == FALCON_OK);
    CHECK(l.model.stage == MODEL_RUNNING);
    CHECK(falcon_firmware_running(&t, 100));
    CHECK(l.model.commands > 0);
}

static void the_handshake_is_retried_until_the_loader_answers(void) {
    memory_line l;
    memset(&l, 0, sizeof l);
    falcon_model_init(&l.model, false);
    l.model.deaf_hellos = 5;
    falcon_transport t = {&memory_ops, &l};
    uint8_t image[MODEL_IMAGE_SIZE];
    falcon_model_fake_image(image);
    char msg[256] = "";
    CHECK(falcon_firmware_load(&t, image, sizeof image, msg, sizeof msg) == FALCON_OK);
    CHECK(l.model.stage == MODEL_RUNNING);
}

static void a_bad_echo_names_the_block_and_byte(void) {
    memory_line l;
    memset(&l, 0, sizeof l);
    falcon_model_init(&l.model, false);
    l.model.corrupt_echo_at = 1000;
    falcon_transport t = {&memory_ops, &l};
    uint8_t image[MODEL_IMAGE_SIZE];
    falcon_model_fake_image(image);
    char msg[256] = "";
    CHECK(falcon_firmware_load(&t, image, sizeof image, msg, sizeof msg) == FALCON_ERR_FIRMWARE);
    /* byte 1000 lies in block 1000 / 62 + 1 = 17 of 65 */
    CHECK(strstr(msg, "block 17 of 65") != NULL);
    CHECK(strstr(msg, "byte 1000") != NULL);
    printf("bad echo: %s\n", msg);
}

static void a_wrong_image_does_not_boot(void) {
    memory_line l;
    memset(&l, 0, sizeof l);
    falcon_model_init(&l.model, false);
    falcon_transport t = {&memory_ops, &l};
    uint8_t image[MODEL_IMAGE_SIZE];
    falcon_model_fake_image(image);
    image[77] ^= 1;
    char msg[256] = "";
    CHECK(falcon_firmware_load(&t, image, sizeof image, msg, sizeof msg) == FALCON_OK); /* echoes fine */
    CHECK(!falcon_firmware_running(&t, 100));
}

static void firmware_files_are_read_whole_and_errors_name_the_file(void) {
    char msg[256] = "";
    uint8_t *img = NULL;
    size_t n = 0;
    CHECK(falcon_firmware_read_file("/nonexistent/falcon.bin", &img, &n, msg, sizeof msg) == FALCON_ERR_FIRMWARE);
    CHECK(strstr(msg, "/nonexistent/falcon.bin") != NULL);
    char path[] = "/tmp/teddyx-fw-XXXXXX";
    int fd = mkstemp(path);
    CHECK(fd >= 0);
    FILE *f = fdopen(fd, "wb");
    uint8_t image[MODEL_IMAGE_SIZE];
    falcon_model_fake_image(image);
    fwrite(image, 1, sizeof image, f);
    fclose(f);
    CHECK(falcon_firmware_read_file(path, &img, &n, msg, sizeof msg) == FALCON_OK);
    CHECK(n == sizeof image && memcmp(img, image, n) == 0);
    free(img);
    f = fopen(path, "wb");
    fclose(f);
    CHECK(falcon_firmware_read_file(path, &img, &n, msg, sizeof msg) == FALCON_ERR_FIRMWARE);
    CHECK(strstr(msg, "empty") != NULL);
    remove(path);
}

int main(void) {
    normal_mode_sends_the_documented_sequence();
    loader_mode_sends_the_documented_sequence();
    a_fresh_falcon_has_no_firmware_and_loads_it();
    the_handshake_is_retried_until_the_loader_answers();
    a_bad_echo_names_the_block_and_byte();
    a_wrong_image_does_not_boot();
    firmware_files_are_read_whole_and_errors_name_the_file();
    return finish("test_falcon_firmware");
}
