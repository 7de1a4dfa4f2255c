package org.teddyx.testing;

import java.math.BigDecimal;

/**
 * Signs of orientation determinants for the mesh checker, exact: a floating-point value is
 * trusted when it is larger than its worst rounding error (Shewchuk's first error bounds),
 * otherwise the determinant is evaluated again in exact decimal arithmetic. Independent of the
 * product's own predicates on purpose.
 */
final class ExactSigns {
    private static final double EPS = Math.ulp(1.0) / 2;
    private static final double ORIENT2D_BOUND = (3 + 16 * EPS) * EPS;
    private static final double ORIENT3D_BOUND = (7 + 56 * EPS) * EPS;

    private ExactSigns() {}

    /** Sign of the 2D orientation of a, b, c: +1 counter-clockwise, -1 clockwise, 0 collinear. */
    static int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
        double left = (ax - cx) * (by - cy), right = (ay - cy) * (bx - cx);
        double det = left - right;
        double bound = ORIENT2D_BOUND * (Math.abs(left) + Math.abs(right));
        if (Math.abs(det) > bound) {
            return det > 0 ? 1 : -1;
        }
        BigDecimal acx = d(ax).subtract(d(cx)), acy = d(ay).subtract(d(cy));
        BigDecimal bcx = d(bx).subtract(d(cx)), bcy = d(by).subtract(d(cy));
        return acx.multiply(bcy).subtract(acy.multiply(bcx)).signum();
    }

    /**
     * Sign of the 3D orientation of point d against triangle a, b, c (points of the flat array
     * {@code p}): +1 when d lies on the side the right-hand normal of a, b, c points to, -1 on the
     * other side, 0 when the four are coplanar.
     */
    static int orient3d(double[] p, int a, int b, int c, int d) {
        double adx = p[3 * a] - p[3 * d], ady = p[3 * a + 1] - p[3 * d + 1], adz = p[3 * a + 2] - p[3 * d + 2];
        double bdx = p[3 * b] - p[3 * d], bdy = p[3 * b + 1] - p[3 * d + 1], bdz = p[3 * b + 2] - p[3 * d + 2];
        double cdx = p[3 * c] - p[3 * d], cdy = p[3 * c + 1] - p[3 * d + 1], cdz = p[3 * c + 2] - p[3 * d + 2];
        double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
        double cdxady = cdx * ady, adxcdy = adx * cdy;
        double adxbdy = adx * bdy, bdxady = bdx * ady;
        double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
        double permanent = (Math.abs(bdxcdy) + Math.abs(cdxbdy)) * Math.abs(adz)
                + (Math.abs(cdxady) + Math.abs(adxcdy)) * Math.abs(bdz)
                + (Math.abs(adxbdy) + Math.abs(bdxady)) * Math.abs(cdz);
        int sign;
        if (Math.abs(det) > ORIENT3D_BOUND * permanent) {
            sign = det > 0 ? 1 : -1;
        } else {
            sign = exact3d(p, a, b, c, d);
        }
        // det is (a-d) . ((b-d) x (c-d)), which is negative when d is on the normal's side.
        return -sign;
    }

    private static int exact3d(double[] p, int a, int b, int c, int d) {
        BigDecimal[] ad = diff(p, a, d), bd = diff(p, b, d), cd = diff(p, c, d);
        BigDecimal x = bd[1].multiply(cd[2]).subtract(bd[2].multiply(cd[1]));
        BigDecimal y = bd[2].multiply(cd[0]).subtract(bd[0].multiply(cd[2]));
        BigDecimal z = bd[0].multiply(cd[1]).subtract(bd[1].multiply(cd[0]));
        return ad[0].multiply(x).add(ad[1].multiply(y)).add(ad[2].multiply(z)).signum();
    }

    private static BigDecimal[] diff(double[] p, int a, int b) {
        return new BigDecimal[] {d(p[3 * a]).subtract(d(p[3 * b])), d(p[3 * a + 1]).subtract(d(p[3 * b + 1])),
            d(p[3 * a + 2]).subtract(d(p[3 * b + 2]))};
    }

    private static BigDecimal d(double v) {
        return new BigDecimal(v);
    }
}
