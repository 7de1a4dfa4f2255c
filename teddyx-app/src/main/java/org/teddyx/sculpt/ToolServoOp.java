package org.teddyx.sculpt;

import org.teddyx.falcon.HDAL;
import org.teddyx.falcon.ServoLoop;
import org.teddyx.falcon.ServoOp;
import org.teddyx.haptics.ViewTransform;

/**
 * A servo op beside one that already renders the force (the window's device session): each tick
 * it only reads where the device is and whether a button engages the tool, and hands both to the
 * sculpting thread through the {@link ToolInput}, in the figure's frame of that moment's view.
 * {@link SculptServoOp} does the same and runs the Collider itself, for a loop of its own.
 * Allocates nothing, never waits.
 */
public final class ToolServoOp extends ServoOp {
    private final ServoLoop loop;
    private volatile ViewTransform view;
    private final ToolInput input;
    private final int engageButtons;
    private final double[] position = new double[3];
    private final double[] inFigure = new double[3];
    private volatile boolean stopped;

    /** @param view where the figure sits in the workspace; {@link #setView} when it turns */
    public ToolServoOp(ServoLoop loop, ViewTransform view, ToolInput input, int engageButtons) {
        this.loop = loop;
        this.view = view;
        this.input = input;
        this.engageButtons = engageButtons;
    }

    /** Button 1 engages the tool. */
    public ToolServoOp(ServoLoop loop, ViewTransform view, ToolInput input) {
        this(loop, view, input, HDAL.HDL_BUTTON_1);
    }

    /** Where the figure sits in the workspace from the next tick on; any thread. */
    public void setView(ViewTransform v) {
        view = v;
    }

    /** Lets go of the tool and leaves the loop at its next tick; any thread. */
    public void stop() {
        stopped = true;
    }

    @Override
    public int doIt() {
        if (stopped) {
            input.release();
            return HDAL.HDL_SERVOOP_EXIT;
        }
        loop.toolPosition(position);
        int buttons = loop.toolButtons();
        view.toMesh(position[0], position[1], position[2], inFigure);
        input.publishPoint(inFigure[0], inFigure[1], inFigure[2], (buttons & engageButtons) != 0);
        return HDAL.HDL_SERVOOP_CONTINUE;
    }
}
