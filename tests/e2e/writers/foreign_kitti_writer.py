#!/usr/bin/env python3
"""Rewrites a simulated sequence the way other people's converters write SemanticKITTI folders.

Not dynalabel's writer: no point_info/ side-car, no dynalabel.json, points in the order the
sensor fired them, no-return rays left out, poses in the left-camera frame with a real KITTI
Tr. Two styles:
  ouster  scan stamp = sweep start; points column by column (all beams of a firing together)
  kitti   scan stamp = mid-sweep; points ring by ring from the top beam, each ring starting
          where the car looks forward, intensity as reflectance in 0-1 (as in the KITTI
          odometry .bin files; dynalabel's simulator writes 0-1000)
Usage: foreign_kitti_writer.py STYLE SOURCE_SEQUENCE_DIR OUT_SEQUENCE_DIR
Standard library only (the CI machine has no numpy).
"""
import array
import math
import os
import struct
import sys

# Velodyne-to-camera transform of the KITTI odometry recordings of 2011-09-30.
TR = [[-1.857739385241e-03, -9.999659513510e-01, -8.039975204516e-03, -4.784029760483e-03],
      [-6.481465826011e-03, 8.051860151134e-03, -9.999466081774e-01, -7.337429464231e-02],
      [9.999773098287e-01, -1.805528627661e-03, -6.496203536139e-03, -3.339968064433e-01],
      [0.0, 0.0, 0.0, 1.0]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def inverse_rigid(m):
    r = [[m[j][i] for j in range(3)] for i in range(3)]
    t = [-sum(r[i][k] * m[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [t[0]], r[1] + [t[1]], r[2] + [t[2]], [0.0, 0.0, 0.0, 1.0]]


def read_kitti_matrices(path):
    out = []
    for line in open(path):
        v = [float(x) for x in line.split()]
        if len(v) == 12:
            out.append([v[0:4], v[4:8], v[8:12], [0.0, 0.0, 0.0, 1.0]])
    return out


def main(style, src, dst):
    names = sorted(f[:-4] for f in os.listdir(os.path.join(src, "velodyne")) if f.endswith(".bin"))
    os.makedirs(os.path.join(dst, "velodyne"), exist_ok=True)
    os.makedirs(os.path.join(dst, "labels"), exist_ok=True)
    for name in names:
        xyzi = array.array("f")
        xyzi.frombytes(open(os.path.join(src, "velodyne", name + ".bin"), "rb").read())
        labels = array.array("I")
        labels.frombytes(open(os.path.join(src, "labels", name + ".label"), "rb").read())
        info = open(os.path.join(src, "point_info", name + ".bin"), "rb").read()
        n = len(labels)
        keep = []
        for i in range(n):
            x, y, z = xyzi[4 * i], xyzi[4 * i + 1], xyzi[4 * i + 2]
            if x * x + y * y + z * z <= 0.0:
                continue  # no return: left out
            ring, column, _ = struct.unpack_from("<HHf", info, 8 * i)
            if style == "ouster":
                key = (column, ring)
            else:
                # Ring by ring; inside a ring counter-clockwise from straight ahead.
                yaw = math.atan2(y, x)
                key = (ring, yaw if yaw >= 0.0 else yaw + 2.0 * math.pi)
            keep.append((key, i))
        keep.sort()
        out_xyzi, out_labels = array.array("f"), array.array("I")
        for _, i in keep:
            out_xyzi.extend(xyzi[4 * i:4 * i + 3])
            out_xyzi.append(min(1.0, xyzi[4 * i + 3] / 1000.0) if style == "kitti" else xyzi[4 * i + 3])
            out_labels.append(labels[i])
        open(os.path.join(dst, "velodyne", name + ".bin"), "wb").write(out_xyzi.tobytes())
        open(os.path.join(dst, "labels", name + ".label"), "wb").write(out_labels.tobytes())
    # Poses of the LiDAR (dynalabel writes identity calib) into the camera frame: P = Tr L Tr^-1.
    tr_inv = inverse_rigid(TR)
    with open(os.path.join(dst, "poses.txt"), "w") as f:
        for lidar in read_kitti_matrices(os.path.join(src, "poses.txt")):
            p = matmul(matmul(TR, lidar), tr_inv)
            f.write(" ".join("%.12e" % p[r][c] for r in range(3) for c in range(4)) + "\n")
    with open(os.path.join(dst, "calib.txt"), "w") as f:
        f.write("Tr: " + " ".join("%.12e" % TR[r][c] for r in range(3) for c in range(4)) + "\n")
    # Stamps relative to the first scan, as KITTI's times.txt has them.
    times = [float(t) for t in open(os.path.join(src, "times.txt")).read().split()]
    with open(os.path.join(dst, "times.txt"), "w") as f:
        for t in times:
            f.write("%.6e\n" % (t - times[0]))


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in ("ouster", "kitti"):
        sys.exit(__doc__)
    main(*sys.argv[1:])
