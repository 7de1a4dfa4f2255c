package org.teddyx.geometry.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.teddyx.cli.Main;
import org.teddyx.geometry.inflation.ElevationMode;
import org.teddyx.geometry.inflation.InflatedFigure;
import org.teddyx.geometry.inflation.PlanarFigure;
import org.teddyx.geometry.joining.NewPart;
import org.teddyx.geometry.stroke.InvalidStrokeException;
import org.teddyx.geometry.stroke.Stroke;
import org.teddyx.geometry.triangulation.TriangulationMethod;
import org.teddyx.mesh.TriangleMesh;
import org.teddyx.samples.PenBlobs;
import org.teddyx.testing.FigureStrokes;

/**
 * The figures come out bit for bit as they did before the stroke kept one form from the
 * sketchpad to the mesh (the y flip moved from the flat figure to where a stroke is read or
 * drawn): the same vertex coordinates and the same triangles in the same order, for the samples,
 * the test strokes and random strokes, in both elevation modes, faithful and beautified, the
 * Poisson inflation and the thesis's approximate CDT; the joined part of a stroke in a figure's
 * plane; and the {@code figures} command's PNGs byte for byte. No oracle can say a refactoring
 * kept an order, so the expected values are fingerprints of the code before it.
 */
class FigureFingerprintTest {
    // Taken from the code before the change, in the order of figures(); the "beautified teddy" ones
    // again when Teddy's mode on the default route took its heights from the medial radius (the
    // disc inflation), a change of the figure on purpose, and the "beautified thesis" ones (with
    // PART, the teddy sample in the thesis's mode on the default route) when the thesis's mode
    // followed it, its heights lowered by the thesis's measure; the beautified chordal ones of the
    // strokes with a sharp corner or a thin part (and PART) again when sharp corners were rounded
    // and such figures graded to the medial radius.
    private static final List<String> FIGURES = List.of(
            "ten-point faithful thesis ef7ea7b23a4860b2 d1c39a71fc839859 d1c39a71fc839859",
            "ten-point faithful teddy e214bb7dfffb976d b33b25b4d0f2908d b33b25b4d0f2908d",
            "ten-point faithful poisson 735e014098faf4f5 fdbe60ed8805ca03 fdbe60ed8805ca03",
            "ten-point beautified thesis 735e014098faf4f5 dfd29477f454a2fd 6dd45459e182f804",
            "ten-point beautified teddy 735e014098faf4f5 1760fddf799b0de3 94e8151b0d68fd32",
            "ten-point beautified poisson 735e014098faf4f5 fdbe60ed8805ca03 9307118182ee406a",
            "ten-point thesis cdt f01dae32fb25151c 7d6b0bf2d437c08a 7d6b0bf2d437c08a",
            "ten-point refined ef7ea7b23a4860b2 d1c39a71fc839859 40b842ec6be3385e",
            "teddy faithful thesis 3e5d2d37ec3a44f2 66b06f63d26199d8 66b06f63d26199d8",
            "teddy faithful teddy 4a28954acfe031eb fd4a9d2fc80edc34 fd4a9d2fc80edc34",
            "teddy faithful poisson 7eb6a7e19b314dda e27dada7331a7b00 e27dada7331a7b00",
            "teddy beautified thesis 7eb6a7e19b314dda 28ca6b48de7b561a 8d250e475de83a46",
            "teddy beautified teddy 7eb6a7e19b314dda a7df062fc83de4e6 17cfd356c27fd9a5",
            "teddy beautified poisson 7eb6a7e19b314dda e27dada7331a7b00 7ad93a431265fa71",
            "teddy thesis cdt 1a3be436b470c468 f1e300d6b8302767 f1e300d6b8302767",
            "teddy refined 3e5d2d37ec3a44f2 66b06f63d26199d8 bb40544494066ba7",
            "bean faithful thesis fc752c1c0921028e a375b2b3f00c4be a375b2b3f00c4be",
            "bean faithful teddy 704c513f4306b94d 6eed7e3db74f3c5a 6eed7e3db74f3c5a",
            "bean faithful poisson 6ade472efba112cd 58465820e6f7c79c 58465820e6f7c79c",
            "bean beautified thesis 6ade472efba112cd f68e89bf1e4a3354 17ca10e29e46c71f",
            "bean beautified teddy 6ade472efba112cd a06da727c0d51b2c dd414f8f427a6744",
            "bean beautified poisson 6ade472efba112cd 58465820e6f7c79c d3c17e5d0c9aa73a",
            "bean thesis cdt 7038b73b3ee74c73 c4ddda8ec33b44ff c4ddda8ec33b44ff",
            "bean refined fc752c1c0921028e a375b2b3f00c4be 513d036329d1f6f0",
            "elongated faithful thesis ff5cad731894b2a6 4e9bb5e3e7515172 4e9bb5e3e7515172",
            "elongated faithful teddy 10e8be096562c184 89febd1d8c19a1c2 89febd1d8c19a1c2",
            "elongated faithful poisson d173126b53dc0c01 8c21f0f02a3b3bdf 8c21f0f02a3b3bdf",
            "elongated beautified thesis d173126b53dc0c01 5f3d4bda10dfa9e3 7acdf10c09a7359",
            "elongated beautified teddy d173126b53dc0c01 2e95aa9aed0d73cf f13df3388ecf913a",
            "elongated beautified poisson d173126b53dc0c01 8c21f0f02a3b3bdf 6660a0e6d31b27a0",
            "elongated thesis cdt f1a4edabbcb4ac84 26ca607f5b767c2a 26ca607f5b767c2a",
            "elongated refined ff5cad731894b2a6 4e9bb5e3e7515172 69e11871981c2874",
            "blob.json faithful thesis 7ccd3739c7d1743 d296b6a5a2cc6ab4 d296b6a5a2cc6ab4",
            "blob.json faithful teddy f41e78c8d0a85c27 ad9cdb75c7944974 ad9cdb75c7944974",
            "blob.json faithful poisson e8ff6ec8df0c7407 4523751e67c67b07 4523751e67c67b07",
            "blob.json beautified thesis e8ff6ec8df0c7407 fb2221ec50044a27 7538a3179e8111a",
            "blob.json beautified teddy e8ff6ec8df0c7407 75772a43c4335b87 678f18512b0e0c5d",
            "blob.json beautified poisson e8ff6ec8df0c7407 4523751e67c67b07 643e562dadaf05ed",
            "blob.json thesis cdt 58e6dcba04edb836 3654bf06d85ccb22 3654bf06d85ccb22",
            "blob.json refined 7ccd3739c7d1743 d296b6a5a2cc6ab4 6930a181936bd46f",
            "corner-loops.json faithful thesis 2a1c4c67279121d9 30f0f1f9c33109f9 30f0f1f9c33109f9",
            "corner-loops.json faithful teddy 14e5b90d93106deb c1a6c03153a28e9d c1a6c03153a28e9d",
            "corner-loops.json faithful poisson 762e9ccf1e5b672f b8969d5a54fddd9f b8969d5a54fddd9f",
            "corner-loops.json beautified thesis 762e9ccf1e5b672f 9741b43252326164 7606dd131febeaf3",
            "corner-loops.json beautified teddy 762e9ccf1e5b672f f88ea80be313e844 456c8def676a47dd",
            "corner-loops.json beautified poisson 762e9ccf1e5b672f b8969d5a54fddd9f fb84de6bf57b480a",
            "corner-loops.json thesis cdt 828d1ccfc3024a35 3c8b84db46410b03 3c8b84db46410b03",
            "corner-loops.json refined 2a1c4c67279121d9 30f0f1f9c33109f9 e31da4c72192e2af",
            "figure-eight.json faithful thesis refused: invalid stroke: it crosses itself: segment 0-1 (400.0, 300.0)-(411.514, 312.543) at lines 5-6 meets segment 60-61 (400.0, 300.0)-(388.486, 312.543) at lines 65-66, and both loops it makes are too large to cut off (50.0% and 50.0% of the area)",
            "figure-eight.json faithful teddy refused: invalid stroke: it crosses itself: segment 0-1 (400.0, 300.0)-(411.514, 312.543) at lines 5-6 meets segment 60-61 (400.0, 300.0)-(388.486, 312.543) at lines 65-66, and both loops it makes are too large to cut off (50.0% and 50.0% of the area)",
            "figure-eight.json faithful poisson refused: invalid stroke: it crosses itself: segment 0-1 (400.0, 300.0)-(411.514, 312.543) at lines 5-6 meets segment 60-61 (400.0, 300.0)-(388.486, 312.543) at lines 65-66, and both loops it makes are too large to cut off (50.0% and 50.0% of the area)",
            "figure-eight.json beautified thesis refused: invalid stroke: it crosses itself: segment 0-1 (400.0, 300.0)-(411.514, 312.543) at lines 5-6 meets segment 60-61 (400.0, 300.0)-(388.486, 312.543) at lines 65-66, and both loops it makes are too large to cut off (50.0% and 50.0% of the area)",
            "figure-eight.json beautified teddy refused: invalid stroke: it crosses itself: segment 0-1 (400.0, 300.0)-(411.514, 312.543) at lines 5-6 meets segment 60-61 (400.0, 300.0)-(388.486, 312.543) at lines 65-66, and both loops it makes are too large to cut off (50.0% and 50.0% of the area)",
            "figure-eight.json beautified poisson refused: invalid stroke: it crosses itself: segment 0-1 (400.0, 300.0)-(411.514, 312.543) at lines 5-6 meets segment 60-61 (400.0, 300.0)-(388.486, 312.543) at lines 65-66, and both loops it makes are too large to cut off (50.0% and 50.0% of the area)",
            "figure-eight.json thesis cdt refused: invalid stroke: it crosses itself: segment 0-1 (400.0, 300.0)-(411.514, 312.543) at lines 5-6 meets segment 60-61 (400.0, 300.0)-(388.486, 312.543) at lines 65-66, and both loops it makes are too large to cut off (50.0% and 50.0% of the area)",
            "figure-eight.json refined refused: invalid stroke: it crosses itself: segment 0-1 (400.0, 300.0)-(411.514, 312.543) at lines 5-6 meets segment 60-61 (400.0, 300.0)-(388.486, 312.543) at lines 65-66, and both loops it makes are too large to cut off (50.0% and 50.0% of the area)",
            "overshoot.json faithful thesis 4f32a576bcab5192 2e73754eb99cf6e5 2e73754eb99cf6e5",
            "overshoot.json faithful teddy cacf5927c4043fb1 4ca53c1ea7ad4c75 4ca53c1ea7ad4c75",
            "overshoot.json faithful poisson 1700c19a80ab0ec0 e4dfb51ade7c7654 e4dfb51ade7c7654",
            "overshoot.json beautified thesis 1700c19a80ab0ec0 85c7a4c787daf80 1ea0ce21f9f6d594",
            "overshoot.json beautified teddy 1700c19a80ab0ec0 1bdddc9c6d6c2cc4 e087307e43cff3da",
            "overshoot.json beautified poisson 1700c19a80ab0ec0 e4dfb51ade7c7654 91b5cd20fa15a0a9",
            "overshoot.json thesis cdt b3a16f975b7eff7 4f82a01d675f37c0 4f82a01d675f37c0",
            "overshoot.json refined 4f32a576bcab5192 2e73754eb99cf6e5 69c550c5c1433910",
            "blob 21/0 (218 points) faithful thesis 7c396c0a19e835ce d5837fbf5946c87e d5837fbf5946c87e",
            "blob 21/0 (218 points) faithful teddy e92dcd09394e71eb 528797ca3105e1c6 528797ca3105e1c6",
            "blob 21/0 (218 points) faithful poisson 6c9c7548c8ad5328 29d22cad621f87d4 29d22cad621f87d4",
            "blob 21/0 (218 points) beautified thesis 6c9c7548c8ad5328 8a3fa88ce6868acc 80d27edde517374d",
            "blob 21/0 (218 points) beautified teddy 6c9c7548c8ad5328 da9b4d88a54199a0 ca1627d7443bd257",
            "blob 21/0 (218 points) beautified poisson 6c9c7548c8ad5328 29d22cad621f87d4 6ba206b322bb0c23",
            "blob 21/0 (218 points) thesis cdt fab206a56d202a37 62cbc3855bc685 62cbc3855bc685",
            "blob 21/0 (218 points) refined 7c396c0a19e835ce d5837fbf5946c87e e81d6c26f5f52bb8",
            "blob 21/1 (250 points) faithful thesis 1a550044756fa26a cee19ce242802d89 cee19ce242802d89",
            "blob 21/1 (250 points) faithful teddy e2df1038e3bdafde 558cbfc13bd71c1 558cbfc13bd71c1",
            "blob 21/1 (250 points) faithful poisson b304ae570cf60918 39a07d0a734ccd11 39a07d0a734ccd11",
            "blob 21/1 (250 points) beautified thesis b304ae570cf60918 4151ccc29d342029 e0a28c8a3e5b3440",
            "blob 21/1 (250 points) beautified teddy b304ae570cf60918 805f3275aa1a8331 4734c2928421e10c",
            "blob 21/1 (250 points) beautified poisson b304ae570cf60918 39a07d0a734ccd11 6348422f3ffe7e48",
            "blob 21/1 (250 points) thesis cdt 2b34692175f26b51 f2ae0b53eaa793fc f2ae0b53eaa793fc",
            "blob 21/1 (250 points) refined 1a550044756fa26a cee19ce242802d89 ac674e2da9796ff",
            "blob 21/2 (223 points) faithful thesis 6d3e6727186ede9c e82281cc0cf23bee e82281cc0cf23bee",
            "blob 21/2 (223 points) faithful teddy 41db336d54f4119c ccb3a70a70382396 ccb3a70a70382396",
            "blob 21/2 (223 points) faithful poisson 576b3a33d30c5b4d e5e72669eebcffab e5e72669eebcffab",
            "blob 21/2 (223 points) beautified thesis 576b3a33d30c5b4d 4f84f9c87df6ed67 d0febb8964968cb6",
            "blob 21/2 (223 points) beautified teddy 576b3a33d30c5b4d c7fb775262227d1f edf756b08341b95b",
            "blob 21/2 (223 points) beautified poisson 576b3a33d30c5b4d e5e72669eebcffab b6a7c4d2ede991a0",
            "blob 21/2 (223 points) thesis cdt a5c47720673c551f 876490c7125ea8fd 876490c7125ea8fd",
            "blob 21/2 (223 points) refined 6d3e6727186ede9c e82281cc0cf23bee 2139610834ebc03",
            "pen 40 faithful thesis d5209e1bd3582dd1 77599a760e7d4572 77599a760e7d4572",
            "pen 40 faithful teddy 3e227bd98e953f53 82653088378246c2 82653088378246c2",
            "pen 40 faithful poisson c6459faeb1bddfcd 9ec2ddcd731e9efb 9ec2ddcd731e9efb",
            "pen 40 beautified thesis c6459faeb1bddfcd bd89c7368f678e35 87db63af6525d159",
            "pen 40 beautified teddy c6459faeb1bddfcd ec6f264ab6b6aac5 3a73c1ef14642ecc",
            "pen 40 beautified poisson c6459faeb1bddfcd 9ec2ddcd731e9efb b192f0ae894e8bbc",
            "pen 40 thesis cdt 3b1723d3956c8bef bcb12481871b0ec4 bcb12481871b0ec4",
            "pen 40 refined d5209e1bd3582dd1 77599a760e7d4572 3415b186df3c072a",
            "pen 150 faithful thesis a6d37272af38faad cd7bd766a2981063 cd7bd766a2981063",
            "pen 150 faithful teddy 5a0fab5d43f439bd 9916e5361675a7af 9916e5361675a7af",
            "pen 150 faithful poisson 9669492d9c5404b1 b5012da27c967f9d b5012da27c967f9d",
            "pen 150 beautified thesis 9669492d9c5404b1 279ce3438239af54 6bb25c7775a1b657",
            "pen 150 beautified teddy 9669492d9c5404b1 645076138e6181c e1951cc747761700",
            "pen 150 beautified poisson 9669492d9c5404b1 b5012da27c967f9d 50ba97c6c7506b01",
            "pen 150 thesis cdt a260dc7db05aadc6 49c43e3b7b16cd8c 49c43e3b7b16cd8c",
            "pen 150 refined a6d37272af38faad cd7bd766a2981063 2e13e8de5eee5599");
    private static final List<String> PICTURES = List.of(
            "exact/bean-1-stroke.png b8f6e6fa0f5a9100",
            "exact/bean-2-convex-split.png 708eb7b5ebf6a5fc",
            "exact/bean-3-approximate-cdt.png 2c24ee4991e6171f",
            "exact/bean-4-cdt.png 7b8766e48a318df5",
            "exact/bean-5-chordal-axis.png d34ac0723cf4c192",
            "exact/bean-6-pruning.png f13378486fcd882c",
            "exact/bean-7-final.png bb8a5522083f0edb",
            "exact/drawing-1-optimal-vertex-alignment.png 2416cf201dea2fce",
            "exact/drawing-2-typical-vertex-alignment.png 145d3300e3255384",
            "exact/elongated-1-stroke.png 94868f074b313a95",
            "exact/elongated-2-convex-split.png 7967b13db156bb3d",
            "exact/elongated-3-approximate-cdt.png 74fc1bc2e3382519",
            "exact/elongated-4-cdt.png abe3890136a9a65f",
            "exact/elongated-5-chordal-axis.png f4041625693e6f81",
            "exact/elongated-6-pruning.png 931d0c6aff60b62b",
            "exact/elongated-7-final.png fcd17db6297aa74b",
            "exact/illustration-01-simple-10-point-shape.png 510a53a089f8836b",
            "exact/illustration-02-splits-of-10-point-figure.png ccb173588640735e",
            "exact/illustration-03-example-from-teddy.png e5b60358cada5f20",
            "exact/illustration-04-splits-in-teddy-example.png 3211735d567c223",
            "exact/illustration-05-original-convex-polygon.png 25126f3fe68e3544",
            "exact/illustration-06-splitting-points-into-lr-subsets.png 3b25ab9d3ac81bc9",
            "exact/illustration-07-draw-edges-and-begin-merging.png d24d1a2996ee103",
            "exact/illustration-08-base-edge-and-initial-candidates.png d7bf56d5ca99672",
            "exact/illustration-09-circumcircle-contains-next-candidate.png 9d2a639d4a01c24",
            "exact/illustration-10-edge-deleted.png 6365c7e9c5e23834",
            "exact/illustration-11-selecting-a-new-base-point.png ed78f63bc53ef788",
            "exact/illustration-12-new-base-point-drawn.png 30c0dfa3eb46d142",
            "exact/illustration-13-left-and-right-subsets-merged.png d1c2c753ae755aa4",
            "exact/illustration-14-cdt-of-sub-polygon.png 42059e4c43ef8b3b",
            "exact/illustration-15-completed-triangulation.png 797f934487a80d7e",
            "exact/illustration-16-initial-chordal-axis.png 6ad34b5cfe2d7ad3",
            "exact/illustration-17-pruning-algorithm.png 50d52683945811ed",
            "exact/illustration-18-final-triangulation-after-fanning-extrema.png 3906f83833376052",
            "exact/illustration-19-mesh-construction.png f9139e0539cdb45a",
            "exact/illustration-20-humps.png 74905c922d81a0bb",
            "exact/illustration-20-humps.txt e37a5498c70acb84",
            "exact/illustration-21-igarashi-triangulation.png 14485e51a6c6e62e",
            "exact/illustration-22-igarashi-before-smoothing.png 4eeebcd866dc604a",
            "exact/illustration-23-igarashi-after-smoothing.png 3cc983dc33f7f147",
            "exact/illustration-24-bean-triangulation.png 40694838577f9a62",
            "exact/illustration-25-bean-before-smoothing.png f6e37c548e54c38d",
            "exact/illustration-26-bean-after-smoothing.png 34a44ecb56f6b42d",
            "exact/teddy-1-stroke.png e5b60358cada5f20",
            "exact/teddy-2-convex-split.png 3211735d567c223",
            "exact/teddy-3-approximate-cdt.png 797f934487a80d7e",
            "exact/teddy-4-cdt.png ea43dd11e5c0e9f3",
            "exact/teddy-5-chordal-axis.png 6ad34b5cfe2d7ad3",
            "exact/teddy-6-pruning.png 50d52683945811ed",
            "exact/teddy-7-final.png 3906f83833376052",
            "exact/ten-point-1-stroke.png 510a53a089f8836b",
            "exact/ten-point-2-convex-split.png ccb173588640735e",
            "exact/ten-point-3-approximate-cdt.png debe9dea74b9f0c",
            "exact/ten-point-4-cdt.png ea4332e3fa853cae",
            "exact/ten-point-5-chordal-axis.png 306a136c4b836d64",
            "exact/ten-point-6-pruning.png ab0921bd67b341d5",
            "exact/ten-point-7-final.png 700beda362e7a027",
            "exact/ten-point-illustration-05-original-convex-polygon.png c3cb97d043681854",
            "exact/ten-point-illustration-06-splitting-points-into-lr-subsets.png 337f98306b6841c8",
            "exact/ten-point-illustration-07-draw-edges-and-begin-merging.png f4f17af6238d001f",
            "exact/ten-point-illustration-08-base-edge-and-initial-candidates.png 249f8f30d4a79257",
            "exact/ten-point-illustration-09-circumcircle-contains-next-candidate.png 2660e804bd562d8b",
            "exact/ten-point-illustration-10-edge-deleted.png f76e5647bbd598fd",
            "exact/ten-point-illustration-11-selecting-a-new-base-point.png 1e213fe4a20c9853",
            "exact/ten-point-illustration-12-new-base-point-drawn.png 41b1136fbad0970b",
            "exact/ten-point-illustration-13-left-and-right-subsets-merged.png bbb694262e234d9f",
            "exact/ten-point-illustration-14-cdt-of-sub-polygon.png 7460b2d03ef22ae9",
            "thesis/bean-1-stroke.png b8f6e6fa0f5a9100",
            "thesis/bean-2-convex-split.png 708eb7b5ebf6a5fc",
            "thesis/bean-3-approximate-cdt.png 2c24ee4991e6171f",
            "thesis/bean-4-cdt.png 7b8766e48a318df5",
            "thesis/bean-5-chordal-axis.png d34ac0723cf4c192",
            "thesis/bean-6-pruning.png f13378486fcd882c",
            "thesis/bean-7-final.png bb8a5522083f0edb",
            "thesis/drawing-1-optimal-vertex-alignment.png 2416cf201dea2fce",
            "thesis/drawing-2-typical-vertex-alignment.png 145d3300e3255384",
            "thesis/elongated-1-stroke.png 94868f074b313a95",
            "thesis/elongated-2-convex-split.png 7967b13db156bb3d",
            "thesis/elongated-3-approximate-cdt.png 74fc1bc2e3382519",
            "thesis/elongated-4-cdt.png abe3890136a9a65f",
            "thesis/elongated-5-chordal-axis.png f4041625693e6f81",
            "thesis/elongated-6-pruning.png 931d0c6aff60b62b",
            "thesis/elongated-7-final.png fcd17db6297aa74b",
            "thesis/illustration-01-simple-10-point-shape.png 510a53a089f8836b",
            "thesis/illustration-02-splits-of-10-point-figure.png ccb173588640735e",
            "thesis/illustration-03-example-from-teddy.png e5b60358cada5f20",
            "thesis/illustration-04-splits-in-teddy-example.png 3211735d567c223",
            "thesis/illustration-05-original-convex-polygon.png 25126f3fe68e3544",
            "thesis/illustration-06-splitting-points-into-lr-subsets.png 3b25ab9d3ac81bc9",
            "thesis/illustration-07-draw-edges-and-begin-merging.png d24d1a2996ee103",
            "thesis/illustration-08-base-edge-and-initial-candidates.png d7bf56d5ca99672",
            "thesis/illustration-09-circumcircle-contains-next-candidate.png 9d2a639d4a01c24",
            "thesis/illustration-10-edge-deleted.png 6365c7e9c5e23834",
            "thesis/illustration-11-selecting-a-new-base-point.png ed78f63bc53ef788",
            "thesis/illustration-12-new-base-point-drawn.png 30c0dfa3eb46d142",
            "thesis/illustration-13-left-and-right-subsets-merged.png d1c2c753ae755aa4",
            "thesis/illustration-14-cdt-of-sub-polygon.png 42059e4c43ef8b3b",
            "thesis/illustration-15-completed-triangulation.png 797f934487a80d7e",
            "thesis/illustration-16-initial-chordal-axis.png 6ad34b5cfe2d7ad3",
            "thesis/illustration-17-pruning-algorithm.png 50d52683945811ed",
            "thesis/illustration-18-final-triangulation-after-fanning-extrema.png 3906f83833376052",
            "thesis/illustration-19-mesh-construction.png 96e6f3a64191d2aa",
            "thesis/illustration-20-humps.png 38cd0debf6d825ae",
            "thesis/illustration-20-humps.txt 5d4ca39d8bd57dab",
            "thesis/illustration-21-igarashi-triangulation.png 3f0b3344357b1135",
            "thesis/illustration-22-igarashi-before-smoothing.png 4914668c4fd27d3c",
            "thesis/illustration-23-igarashi-after-smoothing.png e84f09720972f695",
            "thesis/illustration-24-bean-triangulation.png c796d7e938b0821e",
            "thesis/illustration-25-bean-before-smoothing.png ebe1b037008d628c",
            "thesis/illustration-26-bean-after-smoothing.png 186a371d4f570438",
            "thesis/teddy-1-stroke.png e5b60358cada5f20",
            "thesis/teddy-2-convex-split.png 3211735d567c223",
            "thesis/teddy-3-approximate-cdt.png 797f934487a80d7e",
            "thesis/teddy-4-cdt.png ea43dd11e5c0e9f3",
            "thesis/teddy-5-chordal-axis.png 6ad34b5cfe2d7ad3",
            "thesis/teddy-6-pruning.png 50d52683945811ed",
            "thesis/teddy-7-final.png 3906f83833376052",
            "thesis/ten-point-1-stroke.png 510a53a089f8836b",
            "thesis/ten-point-2-convex-split.png ccb173588640735e",
            "thesis/ten-point-3-approximate-cdt.png debe9dea74b9f0c",
            "thesis/ten-point-4-cdt.png ea4332e3fa853cae",
            "thesis/ten-point-5-chordal-axis.png 306a136c4b836d64",
            "thesis/ten-point-6-pruning.png ab0921bd67b341d5",
            "thesis/ten-point-7-final.png 700beda362e7a027",
            "thesis/ten-point-illustration-05-original-convex-polygon.png c3cb97d043681854",
            "thesis/ten-point-illustration-06-splitting-points-into-lr-subsets.png 337f98306b6841c8",
            "thesis/ten-point-illustration-07-draw-edges-and-begin-merging.png f4f17af6238d001f",
            "thesis/ten-point-illustration-08-base-edge-and-initial-candidates.png 249f8f30d4a79257",
            "thesis/ten-point-illustration-09-circumcircle-contains-next-candidate.png 2660e804bd562d8b",
            "thesis/ten-point-illustration-10-edge-deleted.png f76e5647bbd598fd",
            "thesis/ten-point-illustration-11-selecting-a-new-base-point.png 1e213fe4a20c9853",
            "thesis/ten-point-illustration-12-new-base-point-drawn.png 41b1136fbad0970b",
            "thesis/ten-point-illustration-13-left-and-right-subsets-merged.png bbb694262e234d9f",
            "thesis/ten-point-illustration-14-cdt-of-sub-polygon.png 7460b2d03ef22ae9");

    /** The strokes: the samples, the test strokes, seeded random blobs and pen-like blobs on whole pixels. */
    private static List<FigureStrokes.Named> strokes() throws IOException {
        List<FigureStrokes.Named> out = new ArrayList<>(FigureStrokes.samples());
        out.addAll(FigureStrokes.testStrokes());
        out.addAll(FigureStrokes.blobs(21, 3));
        Random rnd = new Random(21);
        for (int n : new int[] {40, 150}) {
            Stroke s = PenBlobs.of(n, rnd);
            double[] x = s.xs(), y = s.ys();
            for (int i = 0; i < n; i++) {
                // Whole pixels, as the mouse gives them: ties in x and y, collinear runs.
                x[i] = Math.rint(x[i]);
                y[i] = Math.rint(y[i]);
            }
            out.add(new FigureStrokes.Named("pen blob", "pen " + n, Stroke.of(x, y, null)));
        }
        return out;
    }

    /** Each stroke's figures under every option that reaches the code that changed. */
    private static List<String> figures() throws IOException {
        FigureOptions chordal = FigureOptions.DEFAULT;
        List<String> out = new ArrayList<>();
        for (FigureStrokes.Named named : strokes()) {
            for (Route route : Route.values()) {
                for (ElevationMode mode : ElevationMode.values()) {
                    FigureOptions o = chordal.withRoute(route).withInflation(chordal.inflation().withMode(mode));
                    out.add(named.name() + " " + route.word() + " " + mode.word() + " " + fingerprint(named.stroke(), o));
                }
                out.add(named.name() + " " + route.word() + " poisson "
                        + fingerprint(named.stroke(), chordal.withRoute(route).withInflationKind(InflationKind.POISSON)));
            }
            out.add(named.name() + " thesis cdt " + fingerprint(named.stroke(),
                    chordal.faithful().withMethod(TriangulationMethod.THESIS).withThesisStages(true)));
            out.add(named.name() + " refined " + fingerprint(named.stroke(), chordal.faithful().withRefinement(true).withRefineIterations(2)));
        }
        return out;
    }

    @Test
    void everyFigureHasTheSameVerticesAndTrianglesInTheSameOrderAsBefore() throws IOException {
        assertEquals(String.join("\n", FIGURES), String.join("\n", figures()));
    }

    @Test
    void aPartDrawnInAFiguresPlaneHasTheSameVerticesAndTrianglesAsBefore() {
        // The joining's stroke lies in the figure's plane, y up: the teddy sample turned so.
        Stroke teddy = FigureStrokes.samples().get(1).stroke();
        double[] y = teddy.ys();
        for (int i = 0; i < y.length; i++) {
            y[i] = -y[i];
        }
        assertEquals(PART, Long.toHexString(fingerprint(NewPart.of(Stroke.of(teddy.xs(), y, null), -1))));
    }

    private static final String PART = "8d250e475de83a46";

    @Test
    void theFiguresCommandWritesTheSamePicturesByteForByte(@TempDir Path dir) throws IOException, InterruptedException {
        List<String> got = new ArrayList<>();
        for (String method : new String[] {"exact", "thesis"}) {
            Path sub = dir.resolve(method);
            Files.createDirectories(sub);
            // In a JVM of its own with no display: with one (the CI's Xvfb) the shaded 3D
            // illustrations (20, 22, 23, 25, 26) are rendered by OpenGL, whose pixels depend on the
            // machine's driver; without, in software, the same bytes everywhere.
            ProcessBuilder command = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"), Main.class.getName(),
                    "figures", "--method", method, "-o", sub.toString());
            command.environment().remove("DISPLAY");
            Process p = command.redirectErrorStream(true).redirectOutput(dir.resolve(method + ".log").toFile()).start();
            int status = p.waitFor();
            assertEquals(0, status, Files.readString(dir.resolve(method + ".log"), StandardCharsets.UTF_8));
            try (Stream<Path> files = Files.list(sub)) {
                for (Path f : files.sorted().toList()) {
                    got.add(method + "/" + f.getFileName() + " " + Long.toHexString(fingerprint(Files.readAllBytes(f))));
                }
            }
        }
        assertEquals(String.join("\n", PICTURES), String.join("\n", got));
    }

    /** The fingerprints of a stroke's flat figure, its inflated mesh and its final mesh, or the refusal's message. */
    private static String fingerprint(Stroke stroke, FigureOptions options) {
        Figure f;
        try {
            f = TeddyPipeline.build(stroke, options);
        } catch (InvalidStrokeException e) {
            return "refused: " + e.getMessage();
        }
        PlanarFigure planar = f.planar();
        InflatedFigure inflated = f.inflated();
        long h = fingerprint(planar.xy(), planar.triangles());
        h = mix(mix(h, planar.axisEdges()), planar.chordal());
        h = mix(h, inflated.spine());
        return Long.toHexString(h) + " " + Long.toHexString(fingerprint(inflated.mesh())) + " " + Long.toHexString(fingerprint(f.mesh()));
    }

    private static long fingerprint(TriangleMesh mesh) {
        return fingerprint(mesh.positions(), mesh.triangles());
    }

    /** An order-sensitive 64-bit hash (FNV-1a) of every coordinate's bits and every triangle index in turn. */
    private static long fingerprint(double[] coordinates, int[] indices) {
        return mix(mix(0xcbf29ce484222325L, coordinates), indices);
    }

    private static long fingerprint(byte[] bytes) {
        long h = 0xcbf29ce484222325L;
        for (byte b : bytes) {
            h = (h ^ (b & 0xff)) * 0x100000001b3L;
        }
        return h;
    }

    private static long mix(long h, double[] values) {
        h = step(h, values.length);
        for (double v : values) {
            h = step(h, Double.doubleToRawLongBits(v));
        }
        return h;
    }

    private static long mix(long h, int[] values) {
        h = step(h, values.length);
        for (int v : values) {
            h = step(h, v);
        }
        return h;
    }

    private static long mix(long h, boolean[] values) {
        h = step(h, values.length);
        for (boolean v : values) {
            h = step(h, v ? 1 : 0);
        }
        return h;
    }

    private static long step(long h, long v) {
        for (int i = 0; i < 8; i++) {
            h = (h ^ ((v >>> (8 * i)) & 0xff)) * 0x100000001b3L;
        }
        return h;
    }
}
