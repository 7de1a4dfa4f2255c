package org.teddyx.sculpt;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.teddyx.falcon.HDAL;
import org.teddyx.falcon.StubServoLoop;
import org.teddyx.haptics.ViewTransform;

class ToolServoOpTest {
    @Test
    void theDevicePositionReachesSculptingInTheFiguresFrameEngagedByButtonOneUntilStopped() throws Exception {
        StubServoLoop loop = new StubServoLoop();
        ToolInput input = new ToolInput();
        ViewTransform view = new ViewTransform(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0.01, new double[] {1, 2, 3});
        ToolServoOp op = new ToolServoOp(loop, view, input);
        loop.createServoOp(op, false);
        double[] got = new double[6];

        loop.moveTool(0.01, -0.02, 0.005);
        loop.tick();
        assertEquals(ToolInput.Kind.NONE, input.read(got), "no button: not engaged");
        loop.pressButtons(HDAL.HDL_BUTTON_1);
        loop.tick();
        assertEquals(ToolInput.Kind.POINT, input.read(got));
        assertArrayEquals(new double[] {2, 0, 3.5}, new double[] {got[0], got[1], got[2]}, 1e-12,
                "device metres / 0.01 m per unit + the centre");
        loop.pressButtons(HDAL.HDL_BUTTON_2);
        loop.tick();
        assertEquals(ToolInput.Kind.NONE, input.read(got), "another button does not engage");

        loop.pressButtons(HDAL.HDL_BUTTON_1);
        op.stop();
        loop.tick();
        assertEquals(ToolInput.Kind.NONE, input.read(got), "stopped: let go");
        assertEquals(0, loop.liveServoOps(), "and gone from the loop");
    }
}
