#!/usr/bin/env python3
"""Authors the MA-3 drogue meshes in models/assets/ (glTF 2.0, embedded buffers).

Body frame of the drogue (vtr): x along the drogue axis, pointing at the receiver; origin at the
centre of the canopy ring. Sizes after seed 000 Sec. 2.2 / 3.3 and Fig. 12b: the canopy ring is
27 in (0.6858 m) across with a 4 in retro-reflective band; the canopy fabric narrows forward to
the centre body, a 0.26 m coupling 0.30-0.60 m ahead of the ring. glTF is +Y up, +Z front, so a
vtr point (x, y, z) is written as glTF (y, z, x). Run from the repository root:
    python3 scripts/make_ma3_drogue_gltf.py
"""
import math

import gltf_writer

SEGMENTS = 48
RING_R, RING_W, RING_T = 0.3429, 0.1016, 0.01
CANOPY_FRONT_X, CANOPY_FRONT_R = 0.32, 0.14
BODY_X0, BODY_X1, BODY_R = 0.30, 0.60, 0.13


def annulus(x, r_in, r_out, t):
    """Thick flat ring in the y-z plane centred at x: both faces and both walls."""
    v, f = [], []
    for k in range(SEGMENTS):
        a = 2 * math.pi * k / SEGMENTS
        c, s = math.cos(a), math.sin(a)
        for dx in (-t / 2, t / 2):
            v += [(x + dx, r_in * c, r_in * s), (x + dx, r_out * c, r_out * s)]
    for k in range(SEGMENTS):
        i, j = 4 * k, 4 * ((k + 1) % SEGMENTS)
        # faces: back (dx = -t/2) indices i, i+1; front (+t/2) i+2, i+3
        f += [(i, j, j + 1), (i, j + 1, i + 1)]                  # back face
        f += [(i + 2, i + 3, j + 3), (i + 2, j + 3, j + 2)]      # front face
        f += [(i + 1, j + 1, j + 3), (i + 1, j + 3, i + 3)]      # outer wall
        f += [(i, i + 2, j + 2), (i, j + 2, j)]                  # inner wall
    return v, f


def frustum_shell(x0, r0, x1, r1):
    """Open cone surface between two circles, drawn from both sides (a fabric shell)."""
    v, f = [], []
    for k in range(SEGMENTS):
        a = 2 * math.pi * k / SEGMENTS
        v += [(x0, r0 * math.cos(a), r0 * math.sin(a)), (x1, r1 * math.cos(a), r1 * math.sin(a))]
    for k in range(SEGMENTS):
        i, j = 2 * k, 2 * ((k + 1) % SEGMENTS)
        f += [(i, j, j + 1), (i, j + 1, i + 1), (i, j + 1, j), (i, i + 1, j + 1)]
    return v, f


def closed_cylinder(x0, x1, r):
    v, f = [(x0, 0.0, 0.0), (x1, 0.0, 0.0)], []
    for k in range(SEGMENTS):
        a = 2 * math.pi * k / SEGMENTS
        v += [(x0, r * math.cos(a), r * math.sin(a)), (x1, r * math.cos(a), r * math.sin(a))]
    for k in range(SEGMENTS):
        i, j = 2 + 2 * k, 2 + 2 * ((k + 1) % SEGMENTS)
        f += [(i, i + 1, j + 1), (i, j + 1, j), (0, j, i), (1, i + 1, j + 1)]
    return v, f


def write_gltf(path, name, mesh):
    vertices, faces = mesh
    gltf_writer.write_gltf(path, name, vertices, faces, "vtr scripts/make_ma3_drogue_gltf.py")


if __name__ == "__main__":
    write_gltf("models/assets/ma3_canopy_ring.gltf", "canopy_ring",
               annulus(0.0, RING_R - RING_W, RING_R, RING_T))
    write_gltf("models/assets/ma3_canopy.gltf", "canopy",
               frustum_shell(RING_T, RING_R - RING_W, CANOPY_FRONT_X, CANOPY_FRONT_R))
    write_gltf("models/assets/ma3_centre_body.gltf", "centre_body",
               closed_cylinder(BODY_X0, BODY_X1, BODY_R))
