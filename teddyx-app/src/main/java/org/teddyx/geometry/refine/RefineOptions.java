package org.teddyx.geometry.refine;

/**
 * How {@link QuadricRefiner} refines a mesh.
 *
 * @param iterations relax-and-project passes over the vertices
 * @param relaxation the fraction of the way each pass moves a vertex towards its evenly spaced
 *        position before projecting it back onto its quadric (0, 1]
 * @param sharpAngle radians by which the faces at an edge must turn for it to be sharp (the
 *        thesis: arctan(2 sqrt 2)); pi or more turns sharp-edge handling off
 * @param minimumNeighbours the points a quadric needs around its vertex (the thesis: 10)
 * @param offset how far off the surface the oriented points lie, in units of the patch size (the thesis: 0.05)
 * @param offsetWeight their weight against 1 for the points on the surface (the thesis: 0.01)
 * @param fitSolver how the quadric fits are solved: the normal equations with QR as their
 *        fall-back (the default), or always QR (the slower reference)
 */
public record RefineOptions(int iterations, double relaxation, double sharpAngle, int minimumNeighbours,
        double offset, double offsetWeight, QuadricFit.Solver fitSolver) {

    public RefineOptions {
        if (iterations < 0) {
            throw new IllegalArgumentException("iterations must be at least 0, got " + iterations);
        }
        if (!(relaxation > 0 && relaxation <= 1)) {
            throw new IllegalArgumentException("relaxation must be in (0, 1], got " + relaxation);
        }
        if (!(sharpAngle > 0)) {
            throw new IllegalArgumentException("sharp angle must be positive, got " + sharpAngle);
        }
        if (minimumNeighbours < 9) {
            throw new IllegalArgumentException("a quadric has 10 coefficients: need at least 9 neighbours, got "
                    + minimumNeighbours);
        }
        if (!(offset > 0) || !(offsetWeight > 0)) {
            throw new IllegalArgumentException("offset and its weight must be positive, got " + offset + ", " + offsetWeight);
        }
        if (fitSolver == null) {
            throw new IllegalArgumentException("a fit solver is needed");
        }
    }

    /** The thesis's parameters, with 5 iterations of half-way relaxation. */
    public static RefineOptions defaults() {
        return new RefineOptions(5, 0.5, SharpEdges.THESIS_ANGLE, 10, 0.05, 0.01, QuadricFit.Solver.NORMAL_EQUATIONS);
    }

    public RefineOptions withIterations(int k) {
        return new RefineOptions(k, relaxation, sharpAngle, minimumNeighbours, offset, offsetWeight, fitSolver);
    }

    public RefineOptions withSharpAngle(double radians) {
        return new RefineOptions(iterations, relaxation, radians, minimumNeighbours, offset, offsetWeight, fitSolver);
    }

    public RefineOptions withRelaxation(double fraction) {
        return new RefineOptions(iterations, fraction, sharpAngle, minimumNeighbours, offset, offsetWeight, fitSolver);
    }

    public RefineOptions withFitSolver(QuadricFit.Solver solver) {
        return new RefineOptions(iterations, relaxation, sharpAngle, minimumNeighbours, offset, offsetWeight, solver);
    }
}
