/**
 * A haptic session around the servo loop: which device (Falcon, simulated, SpaceMouse, mouse) and
 * how it is remembered, the servo op that feels the figure, the mouse's own 1 kHz loop, the
 * snapshots the window draws, and recordings of every tick.
 */
package org.teddyx.feel;
