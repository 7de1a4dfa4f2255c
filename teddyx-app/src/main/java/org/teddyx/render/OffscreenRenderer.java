package org.teddyx.render;

import com.jogamp.opengl.GL2;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLProfile;
import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import org.teddyx.mesh.TriangleMesh;

/**
 * Renders a mesh into an offscreen OpenGL drawable and reads the pixels back: for tests, for the
 * {@code figures} command and for thumbnails. Needs an X display (Xvfb is enough).
 */
public final class OffscreenRenderer {
    private OffscreenRenderer() {}

    /** A rendered frame: RGB bytes, bottom row first as {@code glReadPixels} returns them. */
    public record Frame(int width, int height, byte[] rgb, double[] projection, double[] modelView) {
        public int red(int x, int y) {
            return rgb[3 * (y * width + x)] & 0xff;
        }

        public int green(int x, int y) {
            return rgb[3 * (y * width + x) + 1] & 0xff;
        }

        public int blue(int x, int y) {
            return rgb[3 * (y * width + x) + 2] & 0xff;
        }

        /** Top row first, as image files store it. */
        public BufferedImage toImage() {
            BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
            for (int y = 0; y < height; y++) {
                for (int x = 0; x < width; x++) {
                    img.setRGB(x, height - 1 - y, (red(x, y) << 16) | (green(x, y) << 8) | blue(x, y));
                }
            }
            return img;
        }
    }

    /** Renders {@code mesh} fitted to the view under the viewer rotation {@code rotation3}. */
    public static Frame render(TriangleMesh mesh, int width, int height, double[] rotation3) {
        GLProfile profile = GLProfile.get(GLProfile.GL2);
        GLCapabilities caps = new GLCapabilities(profile);
        caps.setOnscreen(false);
        caps.setDepthBits(24);
        GLAutoDrawable drawable = GLDrawableFactory.getFactory(profile)
                .createOffscreenAutoDrawable(null, caps, null, width, height);
        try {
            drawable.display(); // creates the context
            var ctx = drawable.getContext();
            ctx.makeCurrent();
            try {
                GL2 gl = drawable.getGL().getGL2();
                double[] bounds = mesh.bounds();
                double[] nf = Camera.nearFar(bounds, 1, MeshRenderer.FOVY_DEGREES);
                double[] projection = Camera.perspective(MeshRenderer.FOVY_DEGREES, (double) width / height, nf[0], nf[1]);
                double[] modelView = Camera.fitModelView(bounds, rotation3, 1, MeshRenderer.FOVY_DEGREES);
                gl.glViewport(0, 0, width, height);
                MeshRenderer.init(gl);
                MeshRenderer.draw(gl, MeshBuffers.of(mesh), projection, modelView);
                gl.glFinish();
                ByteBuffer pixels = ByteBuffer.allocateDirect(width * height * 3);
                gl.glPixelStorei(GL2.GL_PACK_ALIGNMENT, 1);
                gl.glReadPixels(0, 0, width, height, GL2.GL_RGB, GL2.GL_UNSIGNED_BYTE, pixels);
                byte[] rgb = new byte[width * height * 3];
                pixels.get(rgb);
                return new Frame(width, height, rgb, projection, modelView);
            } finally {
                ctx.release();
            }
        } finally {
            drawable.destroy();
        }
    }

    /** Whether a GL2 context can be had at all here (false with no display). */
    public static boolean available() {
        try {
            return GLProfile.isAvailable(GLProfile.GL2);
        } catch (RuntimeException | LinkageError e) {
            return false;
        }
    }

}
