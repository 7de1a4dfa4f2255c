package org.teddyx.haptics.collision;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;

class BoxHierarchyTest {
    @Test
    void aSphereQueryFindsExactlyTheBoxesWithinTheSphereByClampedClosestPoints() {
        Random random = new Random(5);
        int hitsSeen = 0;
        for (int round = 0; round < 20; round++) {
            int count = 1 + random.nextInt(400);
            double[] boxes = new double[6 * count];
            for (int i = 0; i < count; i++) {
                for (int k = 0; k < 3; k++) {
                    double lo = 10 * random.nextDouble(), size = random.nextDouble();
                    boxes[6 * i + k] = lo;
                    boxes[6 * i + 3 + k] = lo + size;
                }
            }
            BoxTree tree = new BoxTree(boxes, count);
            int[] stack = new int[64], out = new int[count];
            for (int q = 0; q < 50; q++) {
                double x = 12 * random.nextDouble() - 1, y = 12 * random.nextDouble() - 1, z = 12 * random.nextDouble() - 1;
                double r = 2 * random.nextDouble();
                int n = tree.query(x, y, z, r, stack, out);
                int[] found = Arrays.copyOf(out, n);
                Arrays.sort(found);
                int[] expected = new int[count];
                int m = 0;
                for (int i = 0; i < count; i++) {
                    // The oracle: the box's point nearest the centre, by clamping, within r.
                    double cx = Math.min(Math.max(x, boxes[6 * i]), boxes[6 * i + 3]);
                    double cy = Math.min(Math.max(y, boxes[6 * i + 1]), boxes[6 * i + 4]);
                    double cz = Math.min(Math.max(z, boxes[6 * i + 2]), boxes[6 * i + 5]);
                    if (Math.sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz)) <= r) {
                        expected[m++] = i;
                    }
                }
                assertArrayEquals(Arrays.copyOf(expected, m), found, "round " + round + ", query " + q);
                hitsSeen += m;
            }
        }
        assertTrue(hitsSeen > 1000, "the queries met boxes: " + hitsSeen);
    }
}
