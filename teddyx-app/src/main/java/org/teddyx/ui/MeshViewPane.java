package org.teddyx.ui;

import com.jogamp.opengl.GL2;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLProfile;
import com.jogamp.opengl.awt.GLJPanel;
import java.awt.Dimension;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.render.Camera;
import org.teddyx.render.MeshBuffers;
import org.teddyx.render.MeshRenderer;

/** The mesh viewing pane: the figure drawn with JOGL from vertex and normal buffers. */
public final class MeshViewPane extends GLJPanel implements GLEventListener {
    private static final long serialVersionUID = 1L;

    private transient volatile TriangleMesh mesh;
    private transient volatile MeshBuffers buffers;
    private int width = 1;
    private int height = 1;

    public MeshViewPane(TriangleMesh initial) {
        super(new GLCapabilities(GLProfile.get(GLProfile.GL2)));
        setPreferredSize(new Dimension(520, 480));
        addGLEventListener(this);
        setMesh(initial);
    }

    /** Shows another figure; safe from any thread. */
    public void setMesh(TriangleMesh m) {
        this.buffers = MeshBuffers.of(m);
        this.mesh = m;
        repaint();
    }

    public TriangleMesh mesh() {
        return mesh;
    }

    @Override
    public void init(GLAutoDrawable drawable) {
        MeshRenderer.init(drawable.getGL().getGL2());
    }

    @Override
    public void reshape(GLAutoDrawable drawable, int x, int y, int w, int h) {
        width = Math.max(1, w);
        height = Math.max(1, h);
    }

    @Override
    public void display(GLAutoDrawable drawable) {
        GL2 gl = drawable.getGL().getGL2();
        TriangleMesh m = mesh;
        double[] bounds = m.bounds();
        double[] nf = Camera.nearFar(bounds, 1, MeshRenderer.FOVY_DEGREES);
        double[] projection = Camera.perspective(MeshRenderer.FOVY_DEGREES, (double) width / height, nf[0], nf[1]);
        double[] modelView = Camera.fitModelView(bounds, Camera.identityRotation(), 1, MeshRenderer.FOVY_DEGREES);
        MeshRenderer.draw(gl, buffers, projection, modelView);
    }

    @Override
    public void dispose(GLAutoDrawable drawable) {
        // Buffers are client-side arrays: nothing to free on the GL side.
    }
}
