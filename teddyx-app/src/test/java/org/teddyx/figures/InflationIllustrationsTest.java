package org.teddyx.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.inflation.TestFigures;

class InflationIllustrationsTest {
    @Test
    void writesEveryIllustrationFrom19To26WithPicturesThatShowSomethingAndTheHumpsTable(@TempDir Path dir) throws Exception {
        PlanarFigure arms = TestFigures.threeArms();
        PlanarFigure sleeve = TestFigures.sleeveOfAbout(40);
        List<Path> files = InflationIllustrations.write(new InflationIllustrations.Inputs(arms, sleeve, arms, sleeve), dir);
        for (int n = 19; n <= 26; n++) {
            String prefix = "illustration-" + n + "-";
            assertTrue(files.stream().anyMatch(f -> f.getFileName().toString().startsWith(prefix)), "illustration " + n);
        }
        for (Path f : files) {
            if (f.toString().endsWith(".png")) {
                BufferedImage image = ImageIO.read(f.toFile());
                assertTrue(distinctColours(image) > 20, f + " is nearly blank");
            }
        }
        List<String> table = Files.readAllLines(dir.resolve("illustration-20-humps.txt"));
        assertEquals(6, table.size(), String.join("\n", table));
        assertTrue(table.get(2).startsWith("1 "), table.get(2));
    }

    private static int distinctColours(BufferedImage image) {
        java.util.Set<Integer> colours = new java.util.HashSet<>();
        for (int y = 0; y < image.getHeight(); y += 3) {
            for (int x = 0; x < image.getWidth(); x += 3) {
                colours.add(image.getRGB(x, y));
            }
        }
        return colours.size();
    }
}
