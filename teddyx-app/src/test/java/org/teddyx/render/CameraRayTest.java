package org.teddyx.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class CameraRayTest {
    @Test
    void theRayThroughAPointsProjectionPassesThroughThePoint() {
        Random random = new Random(5);
        double[] bounds = {-1, -2, -0.5, 1, 2, 0.5};
        double a = 0.7;
        ViewPose pose = new ViewPose(new double[] {Math.cos(a), 0, -Math.sin(a), 0, 1, 0, Math.sin(a), 0, Math.cos(a)}, 1.3);
        CameraMatrices camera = CameraMatrices.fit(bounds, pose, 640, 480);
        double[] w = new double[4];
        for (int i = 0; i < 50; i++) {
            double x = random.nextDouble() - 0.5, y = 2 * random.nextDouble() - 1, z = random.nextDouble() - 0.5;
            camera.project(x, y, z, 640, 480, w);
            double[] ray = camera.ray(w[0], w[1], 640, 480);
            // Distance from (x, y, z) to the ray's line: |(p - o) x d|.
            double px = x - ray[0], py = y - ray[1], pz = z - ray[2];
            double cx = py * ray[5] - pz * ray[4], cy = pz * ray[3] - px * ray[5], cz = px * ray[4] - py * ray[3];
            assertEquals(0, Math.sqrt(cx * cx + cy * cy + cz * cz), 1e-9, "point " + i);
            assertEquals(1, Math.sqrt(ray[3] * ray[3] + ray[4] * ray[4] + ray[5] * ray[5]), 1e-12);
        }
    }
}
