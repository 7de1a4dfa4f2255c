"""Times Triangle's constrained Delaunay triangulation ('p') of one polygon, for bench cdt.

Reads the polygon as little-endian float64 x, y pairs from the file given, runs the warm-ups and
the runs asked for, and prints one line: the milliseconds of each run, space-separated, then the
number of triangles after a '#'. Exit status 3 when the triangle package is not installed.
"""
import sys
import time

try:
    import numpy
    import triangle
except ImportError as e:
    print("the Python packages numpy and triangle are not installed (%s)" % e, file=sys.stderr)
    sys.exit(3)


def main():
    path, warm_ups, runs = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    xy = numpy.fromfile(path, dtype="<f8").reshape(-1, 2)
    n = len(xy)
    segments = numpy.stack([numpy.arange(n), (numpy.arange(n) + 1) % n], axis=1).astype(numpy.int32)
    shape = {"vertices": xy, "segments": segments}
    result = None
    times = []
    for i in range(warm_ups + runs):
        t0 = time.perf_counter()
        result = triangle.triangulate(shape, "pQ")
        t1 = time.perf_counter()
        if i >= warm_ups:
            times.append((t1 - t0) * 1e3)
    print(" ".join("%.4f" % t for t in times) + " # %d" % len(result["triangles"]))


main()
