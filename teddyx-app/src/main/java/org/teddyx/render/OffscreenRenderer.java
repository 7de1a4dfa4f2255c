package org.teddyx.render;

import com.jogamp.opengl.GL2;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLProfile;
import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import org.teddyx.mesh.TriangleMesh;

/**
 * Renders the mesh viewing pane's scene into an offscreen OpenGL drawable and reads the pixels
 * back: for tests, for the render benchmark and for thumbnails. Needs an X display (Xvfb is enough).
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

        public CameraMatrices camera() {
            return new CameraMatrices(projection, modelView);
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

    /** How the figure reaches OpenGL: both call {@code glDrawArrays} once per frame. */
    public enum Upload {
        /** Vertex buffer objects filled once ({@link GpuMesh}), as the viewer draws. */
        VERTEX_BUFFERS,
        /** Client-side arrays read by the driver on every frame, as the thesis drew. */
        CLIENT_ARRAYS
    }

    /** Renders {@code mesh} fitted to the view under the viewer rotation {@code rotation3}. */
    public static Frame render(TriangleMesh mesh, int width, int height, double[] rotation3) {
        return render(MeshBuffers.of(mesh), mesh.bounds(), new ViewPose(rotation3, 1), null, Upload.VERTEX_BUFFERS,
                width, height);
    }

    /** Renders the viewer's scene: {@code figure} (of the given bounds) under {@code pose}, with the cursor if not null. */
    public static Frame render(MeshBuffers figure, double[] bounds, ViewPose pose, CursorSnapshot cursor, Upload upload,
                               int width, int height) {
        try (Surface s = Surface.open(width, height)) {
            GL2 gl = s.gl();
            CameraMatrices camera = CameraMatrices.fit(bounds, pose, width, height);
            if (upload == Upload.VERTEX_BUFFERS) {
                GpuMesh gpu = GpuMesh.upload(gl, figure);
                MeshRenderer.drawScene(gl, camera, gpu::draw, cursor);
                gpu.dispose(gl);
            } else {
                MeshRenderer.drawScene(gl, camera, g -> MeshRenderer.drawArrays(g, figure), cursor);
            }
            return s.read(camera);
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

    /**
     * An offscreen GL2 drawable whose context is current on the opening thread until closed:
     * many frames can be drawn into it (the render benchmark does).
     */
    public static final class Surface implements AutoCloseable {
        private final GLAutoDrawable drawable;
        private final GLContext context;
        private final int width;
        private final int height;

        private Surface(GLAutoDrawable drawable, int width, int height) {
            this.drawable = drawable;
            this.context = drawable.getContext();
            this.width = width;
            this.height = height;
        }

        /** A {@code width} x {@code height} surface with a depth buffer, initialised for the figure. */
        public static Surface open(int width, int height) {
            GLProfile profile = GLProfile.get(GLProfile.GL2);
            GLCapabilities caps = new GLCapabilities(profile);
            caps.setOnscreen(false);
            caps.setDepthBits(24);
            GLAutoDrawable drawable = GLDrawableFactory.getFactory(profile)
                    .createOffscreenAutoDrawable(null, caps, null, width, height);
            drawable.display(); // creates the context
            Surface s = new Surface(drawable, width, height);
            s.context.makeCurrent();
            GL2 gl = s.gl();
            gl.glViewport(0, 0, width, height);
            MeshRenderer.init(gl);
            return s;
        }

        public GL2 gl() {
            return drawable.getGL().getGL2();
        }

        public int width() {
            return width;
        }

        public int height() {
            return height;
        }

        /** Waits for drawing to finish and reads the frame back. */
        public Frame read(CameraMatrices camera) {
            GL2 gl = gl();
            gl.glFinish();
            ByteBuffer pixels = ByteBuffer.allocateDirect(width * height * 3);
            gl.glPixelStorei(GL2.GL_PACK_ALIGNMENT, 1);
            gl.glReadPixels(0, 0, width, height, GL2.GL_RGB, GL2.GL_UNSIGNED_BYTE, pixels);
            byte[] rgb = new byte[width * height * 3];
            pixels.get(rgb);
            return new Frame(width, height, rgb, camera.projection(), camera.modelView());
        }

        @Override
        public void close() {
            try {
                context.release();
            } finally {
                drawable.destroy();
            }
        }
    }
}
