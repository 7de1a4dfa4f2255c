package org.teddyx.figures;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.Arrays;
import org.teddyx.mesh.TriangleMesh;

/**
 * A software drawing of a mesh: an orthographic view under a rotation, faces flat-shaded and
 * painted back to front, with their edges to show how the mesh is built (Illustration 19) or
 * without. Needs no OpenGL, so the illustrations can be drawn where there is no display.
 */
public final class MeshDrawing {
    private MeshDrawing() {}

    /**
     * @param rotation3 the viewer's rotation, a column-major 3x3 (as {@link org.teddyx.render.Camera} uses)
     * @param edges whether to draw the faces' edges
     */
    public static BufferedImage draw(TriangleMesh mesh, int width, int height, double[] rotation3, boolean edges) {
        int n = mesh.vertexCount();
        double[] sx = new double[n], sy = new double[n], sz = new double[n];
        double minX = Double.MAX_VALUE, minY = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        for (int v = 0; v < n; v++) {
            double x = mesh.x(v), y = mesh.y(v), z = mesh.z(v);
            sx[v] = rotation3[0] * x + rotation3[3] * y + rotation3[6] * z;
            sy[v] = rotation3[1] * x + rotation3[4] * y + rotation3[7] * z;
            sz[v] = rotation3[2] * x + rotation3[5] * y + rotation3[8] * z;
            minX = Math.min(minX, sx[v]);
            maxX = Math.max(maxX, sx[v]);
            minY = Math.min(minY, sy[v]);
            maxY = Math.max(maxY, sy[v]);
        }
        double margin = 0.06 * Math.min(width, height);
        double scale = Math.min((width - 2 * margin) / Math.max(maxX - minX, 1e-12), (height - 2 * margin) / Math.max(maxY - minY, 1e-12));
        double ox = (width - scale * (maxX - minX)) / 2 - scale * minX, oy = (height - scale * (maxY - minY)) / 2 - scale * minY;
        int faces = mesh.triangleCount();
        Integer[] order = new Integer[faces];
        double[] depth = new double[faces];
        for (int t = 0; t < faces; t++) {
            order[t] = t;
            depth[t] = sz[mesh.corner(t, 0)] + sz[mesh.corner(t, 1)] + sz[mesh.corner(t, 2)];
        }
        Arrays.sort(order, (a, b) -> Double.compare(depth[a], depth[b])); // farthest (most negative z) first
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, width, height);
            g.setStroke(new BasicStroke(0.8f));
            double[] normal = new double[3];
            for (int t : order) {
                mesh.faceNormal(t, normal);
                double facing = rotation3[2] * normal[0] + rotation3[5] * normal[1] + rotation3[8] * normal[2];
                if (facing <= 0) {
                    continue; // facing away: hidden behind the front of a closed mesh
                }
                Path2D.Double path = new Path2D.Double();
                for (int c = 0; c < 3; c++) {
                    int v = mesh.corner(t, c);
                    double px = ox + scale * sx[v], py = height - (oy + scale * sy[v]);
                    if (c == 0) {
                        path.moveTo(px, py);
                    } else {
                        path.lineTo(px, py);
                    }
                }
                path.closePath();
                int shade = (int) (110 + 140 * facing);
                Color fill = new Color(shade, shade * 8 / 10, shade * 6 / 10);
                g.setColor(fill);
                g.fill(path);
                g.setColor(edges ? new Color(60, 50, 40) : fill);
                g.draw(path); // without edges, the outline closes the hairline gaps between faces
            }
        } finally {
            g.dispose();
        }
        return image;
    }
}
