/*
 * falcon-emulator-run: runs a program (a JVM, typically) against an emulated Falcon, the way
 * umockdev-run runs one against recorded devices. Run it under umockdev-wrapper; the child
 * inherits the preload and the testbed. Usage:
 *
 *   falcon-emulator-run [--image FILE] [--firmware-loaded] [--home] [--unplug-after N]
 *                       [--report FILE] -- COMMAND [ARGS...]
 *
 *   --image FILE       write the fake firmware image the emulated loader accepts to FILE
 *   --firmware-loaded  start with the firmware running (default: the loader, no firmware)
 *   --home             once the host is polling, move the arms out and back in (homing)
 *   --unplug-after N   pull the plug after N command packets since homing
 *   --report FILE      write what the device observed, as key=value lines, when the program ends
 *
 * Exits with the program's status.
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "falcon_usbfs.h"

static void sleep_ms(int ms) {
    struct timespec t = {ms / 1000, (long)(ms % 1000) * 1000000L};
    nanosleep(&t, NULL);
}

static int usage(const char *why) {
    fprintf(stderr, "falcon-emulator-run: %s\nusage: falcon-emulator-run [--image FILE] [--firmware-loaded] [--home] "
                    "[--unplug-after N] [--report FILE] -- COMMAND [ARGS...]\n", why);
    return 2;
}

int main(int argc, char **argv) {
    const char *image_file = NULL, *report_file = NULL;
    int firmware_loaded = 0, home = 0;
    long unplug_after = -1;
    int i = 1;
    for (; i < argc && strcmp(argv[i], "--") != 0; i++) {
        if (strcmp(argv[i], "--image") == 0 && i + 1 < argc) image_file = argv[++i];
        else if (strcmp(argv[i], "--report") == 0 && i + 1 < argc) report_file = argv[++i];
        else if (strcmp(argv[i], "--firmware-loaded") == 0) firmware_loaded = 1;
        else if (strcmp(argv[i], "--home") == 0) home = 1;
        else if (strcmp(argv[i], "--unplug-after") == 0 && i + 1 < argc) unplug_after = atol(argv[++i]);
        else return usage("unknown option");
    }
    if (i + 1 >= argc) return usage("no command given after --");

    char msg[200];
    falcon_emulator *emu = falcon_emulator_new(firmware_loaded, msg, sizeof msg);
    if (emu == NULL) {
        fprintf(stderr, "falcon-emulator-run: %s\n", msg);
        return 1;
    }
    if (image_file != NULL) {
        uint8_t image[MODEL_IMAGE_SIZE];
        falcon_model_fake_image(image);
        FILE *f = fopen(image_file, "wb");
        if (f == NULL || fwrite(image, 1, sizeof image, f) != sizeof image || fclose(f) != 0) {
            fprintf(stderr, "falcon-emulator-run: cannot write %s\n", image_file);
            return 1;
        }
    }

    pid_t child = fork();
    if (child == 0) {
        execvp(argv[i + 1], argv + i + 1);
        fprintf(stderr, "falcon-emulator-run: cannot run %s\n", argv[i + 1]);
        _exit(127);
    }
    int status = 0, homing = 0, unplugged = 0;
    for (;;) {
        pid_t done = waitpid(child, &status, WNOHANG);
        if (done == child) break;
        falcon_model *m = falcon_emulator_lock(emu);
        /* The user homes the arms once the host polls the Falcon, in homing mode. */
        if (home && !homing && m->stage == MODEL_RUNNING && m->commands > 100 && m->last_command.homing_mode) {
            static const double path[][3] = {{0, 0, 0.125}, {0, 0, 0.153}, {0, 0, 0.153}, {0, 0, 0.124}, {0, 0, 0.125}};
            falcon_model_set_path(m, path, 5, 150);
            homing = 1;
        }
        int pull = unplug_after >= 0 && !unplugged && m->commands_since_homed >= (uint64_t)unplug_after;
        falcon_emulator_unlock(emu);
        if (pull) {
            falcon_emulator_unplug(emu);
            unplugged = 1;
        }
        sleep_ms(2);
    }
    if (report_file != NULL) {
        falcon_model *m = falcon_emulator_lock(emu);
        FILE *f = fopen(report_file, "w");
        if (f != NULL) {
            fprintf(f, "commands=%llu\nforced_commands=%llu\nbad_commands=%llu\ncommands_since_homed=%llu\n",
                    (unsigned long long)m->commands, (unsigned long long)m->forced_commands,
                    (unsigned long long)m->bad_commands, (unsigned long long)m->commands_since_homed);
            fprintf(f, "homed=%d\nstage=%s\nmax_force=%.6f\nlast_force=%.6f %.6f %.6f\n", m->homed,
                    m->stage == MODEL_RUNNING ? "running" : "loader", m->max_force, m->last_force[0],
                    m->last_force[1], m->last_force[2]);
            fprintf(f, "position=%.6f %.6f %.6f\nlast_motor=%d %d %d\nleds=%d\nunplugged=%d\n", m->pos[0], m->pos[1],
                    m->pos[2], m->last_command.motor[0], m->last_command.motor[1], m->last_command.motor[2],
                    m->last_command.leds, unplugged);
            fclose(f);
        }
        falcon_emulator_unlock(emu);
    }
    falcon_emulator_free(emu);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}
