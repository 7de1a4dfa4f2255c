package org.teddyx.haptics;

import java.util.Arrays;
import java.util.stream.Collectors;
import org.teddyx.io.Quoted;

/** How the Collider turns the tool sphere's contacts with the mesh into a force. */
public enum ForceModel {
    /**
     * The thesis's final design (Section IV, "Open Dynamics Engine"): each contact's face normal
     * recomputed from the graphic mesh, duplicate and parallel normals dropped keeping the deepest
     * contact, the rest summed scaled by depth, times a stiffness based on the cursor's size.
     */
    THESIS("thesis"),
    /** The thesis's first attempt: the contact normals as ode4j reports them, summed by depth. */
    NAIVE("naive"),
    /**
     * A god-object / virtual proxy (Zilles and Salisbury 1995, Ruspini et al. 1997): a proxy sphere
     * that never enters the mesh follows the device, and a spring pulls the device to it.
     */
    PROXY("proxy");

    private final String word;

    ForceModel(String word) {
        this.word = word;
    }

    /** The name on the command line and in settings. */
    public String word() {
        return word;
    }

    /** The model named {@code word}; the message lists the valid names otherwise. */
    public static ForceModel parse(String word) {
        for (ForceModel m : values()) {
            if (m.word.equals(word)) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown force model " + Quoted.of(word) + "; expected one of "
                + Arrays.stream(values()).map(ForceModel::word).collect(Collectors.joining(", ")));
    }
}
