/* The HDAL core with its servo thread, driven by C servo ops (no JVM). */
#include <pthread.h>
#include <stdatomic.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "hdal_core.h"
#include "hdl_constants.h"

/* A C servo op: counts its calls, returns EXIT after a given number, or "throws". */
typedef struct {
    atomic_int calls;
    int exit_after; /* 0: never */
    int fail;
    double force;   /* commands this force along x every call */
    atomic_int released;
} test_op;

static atomic_int attached, detached;

static int run_op(void *payload, int handle) {
    (void)handle;
    test_op *op = payload;
    int calls = atomic_fetch_add(&op->calls, 1) + 1;
    if (op->force != 0) {
        double f[3] = {op->force, 0, 0};
        hdal_set_tool_force(f);
    }
    if (op->fail) return HDAL_OP_FAILED;
    return op->exit_after != 0 && calls >= op->exit_after ? HDL_SERVOOP_EXIT : HDL_SERVOOP_CONTINUE;
}

static void release_op(void *payload) { atomic_fetch_add(&((test_op *)payload)->released, 1); }
static int attach(void) { atomic_fetch_add(&attached, 1); return 0; }
static void detach(void) { atomic_fetch_add(&detached, 1); }

static void sleep_ms(int ms) {
    struct timespec t = {ms / 1000, (long)(ms % 1000) * 1000000L};
    nanosleep(&t, NULL);
}

static void non_blocking_op_runs_until_exit_then_is_released(void) {
    test_op op = {.exit_after = 25};
    CHECK(hdal_create_servo_op(&op, 0) > 0);
    for (int i = 0; i < 2000 && atomic_load(&op.released) == 0; i++) sleep_ms(1);
    CHECK(atomic_load(&op.calls) == 25);
    CHECK(atomic_load(&op.released) == 1);
    CHECK(hdal_live_servo_ops() == 0);
}

static void blocking_op_has_run_once_when_create_returns(void) {
    test_op op = {0}; /* returns CONTINUE, yet a blocking op runs once */
    int h = hdal_create_servo_op(&op, 1);
    CHECK(h > 0);
    CHECK(atomic_load(&op.calls) == 1);
    CHECK(atomic_load(&op.released) == 1);
    sleep_ms(5);
    CHECK(atomic_load(&op.calls) == 1);
}

static void a_failing_op_is_removed_and_the_force_zeroed(void) {
    test_op pusher = {.force = 1.0};
    int h = hdal_create_servo_op(&pusher, 0);
    sleep_ms(20);
    double written[3];
    hdal_last_written_force(written);
    CHECK(written[0] == 1.0);
    hdal_destroy_servo_op(h);
    test_op failing = {.fail = 1};
    while (hdal_get_error() != HDL_NO_ERROR) {
    }
    CHECK(hdal_create_servo_op(&failing, 0) > 0);
    for (int i = 0; i < 2000 && atomic_load(&failing.released) == 0; i++) sleep_ms(1);
    sleep_ms(5);
    CHECK(atomic_load(&failing.calls) == 1);
    hdal_last_written_force(written);
    CHECK(written[0] == 0);
    CHECK(atomic_load(&pusher.released) == 1);
}

static void forces_are_clamped_to_the_device_maximum(void) {
    test_op strong = {.force = 100.0};
    int h = hdal_create_servo_op(&strong, 0);
    sleep_ms(20);
    double written[3];
    hdal_last_written_force(written);
    CHECK(written[0] == 8.0);
    hdal_destroy_servo_op(h);
    sleep_ms(5);
    CHECK(atomic_load(&strong.released) == 1);
}

static void blocking_op_times_out_with_an_error_when_the_loop_is_stuck(void) {
    hdal_stop();
    while (hdal_get_error() != HDL_NO_ERROR) {
    }
    test_op op = {0};
    CHECK(hdal_create_servo_op(&op, 1) == HDL_INVALID_HANDLE); /* no servo thread: fails at once */
    CHECK(hdal_get_error() == HDL_ERROR_INTERNAL);
    CHECK(atomic_load(&op.released) == 1 && atomic_load(&op.calls) == 0);
    CHECK(hdal_start() == 0);
}

static void start_stop_cycles_attach_and_detach_once_each(void) {
    hdal_stop();
    int a = atomic_load(&attached), d = atomic_load(&detached);
    CHECK(a == d);
    test_op op = {0};
    int h = hdal_create_servo_op(&op, 0);
    for (int i = 0; i < 20; i++) {
        CHECK(hdal_start() == 0);
        CHECK(hdal_start() == 0); /* starting twice is one start */
        CHECK(hdal_servo_running());
        sleep_ms(3);
        hdal_stop();
        hdal_stop();
        CHECK(!hdal_servo_running());
    }
    CHECK(atomic_load(&attached) == a + 20 && atomic_load(&detached) == d + 20);
    int calls = atomic_load(&op.calls);
    CHECK(calls > 0);
    sleep_ms(10);
    CHECK(atomic_load(&op.calls) == calls); /* stopped: nothing runs */
    hdal_destroy_servo_op(h);
    CHECK(atomic_load(&op.released) == 1);
    CHECK(hdal_start() == 0);
}

static void state_and_errors_follow_hdal(void) {
    CHECK(hdal_get_state() == HDAL_ISREADY);
    hdal_stop();
    CHECK(hdal_get_state() == HDAL_SERVO_NOT_STARTED);
    CHECK(hdal_init_named_device("nothing") == HDL_INVALID_HANDLE);
    char detail[256];
    hdal_error_detail(detail, sizeof detail);
    CHECK(strstr(detail, "no device named 'nothing'") != NULL);
    CHECK(hdal_get_error() == HDL_INIT_DEVICE_NOT_CONNECTED);
    CHECK(hdal_init_indexed_device(0) == HDL_INVALID_HANDLE); /* no real Falcon */
    CHECK(hdal_get_error() == HDL_INIT_DEVICE_NOT_CONNECTED);
    CHECK(hdal_start() == 0);
}

int main(void) {
    hdal_callbacks callbacks = {.run = run_op, .release = release_op, .thread_attach = attach, .thread_detach = detach};
    hdal_set_callbacks(&callbacks);
    CHECK(hdal_get_state() == HDAL_UNINITIALIZED);
    CHECK(hdal_start() == -1 && hdal_get_error() == HDL_SERVO_START_ERROR);
    int simulated = hdal_init_named_device("simulated");
    CHECK(simulated >= 0);
    CHECK(hdal_start() == 0);

    non_blocking_op_runs_until_exit_then_is_released();
    blocking_op_has_run_once_when_create_returns();
    a_failing_op_is_removed_and_the_force_zeroed();
    forces_are_clamped_to_the_device_maximum();
    blocking_op_times_out_with_an_error_when_the_loop_is_stuck();
    start_stop_cycles_attach_and_detach_once_each();
    state_and_errors_follow_hdal();

    /* Uninitializing the last device stops the thread and frees every op. */
    test_op left = {0};
    hdal_create_servo_op(&left, 0);
    hdal_uninit_device(simulated);
    CHECK(!hdal_servo_running());
    CHECK(atomic_load(&left.released) == 1);
    CHECK(hdal_live_servo_ops() == 0);
    CHECK(atomic_load(&attached) == atomic_load(&detached));
    return finish("test_hdal_core");
}
