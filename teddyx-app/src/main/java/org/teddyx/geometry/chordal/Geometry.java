package org.teddyx.geometry.chordal;

import java.util.List;
import org.teddyx.geometry.Point2;
import org.teddyx.geometry.triangulation.Triangle;

/** Small constructions the chordal stage shares: midpoints, centroids, undirected edge keys. */
final class Geometry {
    private Geometry() {}

    static Point2 midpoint(Point2 a, Point2 b) {
        return new Point2(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y()));
    }

    static Point2 centroid(List<Point2> pts, Triangle t) {
        Point2 a = pts.get(t.a()), b = pts.get(t.b()), c = pts.get(t.c());
        return new Point2((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3);
    }

    /** A key for the undirected edge a-b. */
    static long edgeKey(int a, int b) {
        int lo = Math.min(a, b), hi = Math.max(a, b);
        return ((long) lo << 32) | hi;
    }
}
