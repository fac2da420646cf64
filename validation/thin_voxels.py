#!/usr/bin/env python3
"""The voxel-thinning skeleton peer of the validation suite.

Reads a binary volume (uint8, x fastest) and thins it with scikit-image's skeletonize_3d, Lee,
Kashyap and Chu's 1994 thinning, the packaged voxel thinning Debian has (python3-skimage). ITK's own
3D thinning is a remote module that Debian's ITK 5.2 does not ship.

  thin_voxels.py IN.raw OUT.txt NX NY NZ SX SY SZ   (sizes in voxels, spacings in mm)

OUT.txt: "euler_object E", "euler_skeleton E" (both 26-connected, by skimage.measure.euler_number),
then one skeleton voxel per line: "i j k radius_mm", the radius being the Euclidean distance from
its centre to the nearest outer voxel centre (the maximal inscribed ball of the voxel skeleton).
Exit 3 if scikit-image is missing, so that the caller can say what to install.
"""
import sys

try:
    import numpy as np
    from scipy.ndimage import distance_transform_edt
    from skimage.measure import euler_number
    from skimage.morphology import skeletonize_3d
except ImportError as error:
    sys.stderr.write(f"voxel thinning needs Debian's python3-skimage (apt-get install python3-skimage): {error}\n")
    sys.exit(3)


def main():
    if len(sys.argv) != 9:
        sys.stderr.write(__doc__)
        return 2
    source, target = sys.argv[1], sys.argv[2]
    nx, ny, nz = (int(v) for v in sys.argv[3:6])
    sx, sy, sz = (float(v) for v in sys.argv[6:9])
    mask = np.fromfile(source, dtype=np.uint8)
    if mask.size != nx * ny * nz:
        sys.stderr.write(f"{source}: {mask.size} voxels, expected {nx * ny * nz}\n")
        return 1
    mask = mask.reshape((nz, ny, nx)) > 0
    skeleton = skeletonize_3d(mask.astype(np.uint8)) > 0
    radius = distance_transform_edt(mask, sampling=(sz, sy, sx))
    k, j, i = np.nonzero(skeleton)
    with open(target, "w") as out:
        out.write(f"euler_object {euler_number(mask, connectivity=3)}\n")
        out.write(f"euler_skeleton {euler_number(skeleton, connectivity=3)}\n")
        for a, b, c, r in zip(i, j, k, radius[k, j, i]):
            out.write(f"{a} {b} {c} {r:.17g}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
