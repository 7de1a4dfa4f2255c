package org.teddyx.ui;

/** This build has no pipeline stage to turn the stroke into overlays or a figure. */
public final class PipelineUnavailableException extends Exception {
    private static final long serialVersionUID = 1L;

    public PipelineUnavailableException(String message) {
        super(message);
    }
}
