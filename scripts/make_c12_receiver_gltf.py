#!/usr/bin/env python3
"""Authors the C-12 receiver meshes in models/assets/ (glTF 2.0, embedded buffers).

A C-12-class twin turboprop (Beechcraft King Air 200 / C-12C), seed 003 Sec. 4.1's receiver.
Body frame (vtr): x forward, y left, z up; origin at the receiver's IMU, on the fuselage
centreline at the wing root's quarter chord. Sizes: span 16.16 m (seed 003 Eq. 5's value for the
C-12A's 54 ft 6 in), length 13.34 m (43 ft 9 in), fuselage 1.38 m wide and 1.44 m tall, a straight
tapered low wing (root chord 2.2 m, tip 1.0 m, 6 deg dihedral), a T-tail whose horizontal
stabiliser spans 5.6 m on top of the fin, and two nacelles with spinners and exhaust stacks
(2.55 m out). Three files, one material each:
    c12_receiver.gltf           airframe: fuselage, wing, fin, horizontal stabiliser
    c12_receiver_nacelles.gltf  the two engine nacelles with their spinners (warm in IR)
    c12_receiver_exhausts.gltf  the four exhaust stacks (hot in IR)
Every part is a closed, consistently wound (counter-clockwise from outside) surface; parts may
pass through one another but share no vertex. glTF is +Y up, +Z front, so a vtr point (x, y, z)
is written as glTF (y, z, x). Run from the repository root:
    python3 scripts/make_c12_receiver_gltf.py
"""
import math

import gltf_writer

SPAN = 16.16                      # seed 003 Eq. 5 (54 ft 6 in, as the seed converts it)
LENGTH = 13.34                    # 43 ft 9 in
NOSE_X = 5.6                      # nose tip ahead of the IMU
TAIL_X = NOSE_X - LENGTH          # tail-cone tip, -7.74
CABIN_W, CABIN_H = 0.69, 0.72     # fuselage half width, half height
CABIN_FRONT_X, CABIN_BACK_X = 2.8, -2.2
AROUND = 32                       # fuselage points per cross-section

WING_Z = -0.45                    # wing chord plane at the root (low wing)
ROOT_CHORD, TIP_CHORD = 2.2, 1.0  # quarter-chord line straight across at x = 0
DIHEDRAL_DEG = 6.0
ROOT_T, TIP_T = 0.15, 0.12        # thickness / chord
AIRFOIL_POINTS = 12               # per surface, between leading and trailing edge

FIN_ROOT_Z, FIN_TIP_Z = 0.35, 2.9
FIN_ROOT_LE, FIN_ROOT_CHORD = -5.0, 2.45
FIN_TIP_CHORD = 1.3
STAB_SPAN, STAB_Z = 5.6, 2.84
STAB_ROOT_CHORD, STAB_TIP_CHORD, STAB_SWEEP_DEG = 1.3, 0.75, 10.0

NACELLE_Y = 2.55
NACELLE_FRONT_X = 2.9             # nacelle lip; the spinner is ahead of it
NACELLE_W, NACELLE_H = 0.38, 0.46
SPINNER_R, SPINNER_L = 0.22, 0.55
NACELLE_AROUND = 24
STACK_R, STACK_L = 0.09, 0.42


def smoothstep(u):
    u = min(1.0, max(0.0, u))
    return u * u * (3 - 2 * u)


class Mesh:
    """Vertices and counter-clockwise triangles, built from lofted rings."""

    def __init__(self):
        self.v, self.f = [], []

    def loft(self, rings, cap0="centroid", cap1="centroid"):
        """Joins rings of equal size into a tube; each end is closed by a fan about the ring's
        centroid or, where a ring is a single point, by that point. The tube is turned so that
        its faces are counter-clockwise from outside (positive signed volume)."""
        start = len(self.f)
        ids = []
        for ring in rings:
            base = len(self.v)
            self.v += ring
            ids.append(list(range(base, base + len(ring))))
        for a, b in zip(ids, ids[1:]):
            if len(a) == 1 or len(b) == 1:  # apex
                apex, ring, flip = (a[0], b, False) if len(a) == 1 else (b[0], a, True)
                n = len(ring)
                for k in range(n):
                    t = (apex, ring[(k + 1) % n], ring[k])
                    self.f.append(t[::-1] if flip else t)
                continue
            n = len(a)
            for k in range(n):
                j = (k + 1) % n
                self.f += [(a[k], a[j], b[j]), (a[k], b[j], b[k])]
        for ring, cap, flip in ((ids[0], cap0, True), (ids[-1], cap1, False)):
            if len(ring) == 1 or cap is None:
                continue
            n = len(ring)
            c = tuple(sum(self.v[i][d] for i in ring) / n for d in range(3))
            centre = len(self.v)
            self.v.append(c)
            for k in range(n):
                t = (centre, ring[k], ring[(k + 1) % n])
                self.f.append(t[::-1] if flip else t)
        if signed_volume(self.v, self.f[start:]) < 0:
            self.f[start:] = [(a, c, b) for (a, b, c) in self.f[start:]]

    def add(self, other):
        base = len(self.v)
        self.v += other.v
        self.f += [(a + base, b + base, c + base) for (a, b, c) in other.f]


def signed_volume(v, f):
    vol = 0.0
    for a, b, c in f:
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = v[a], v[b], v[c]
        vol += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx))
    return vol / 6.0


def check_closed(name, mesh):
    """Every edge is used once in each direction (vertices welded by position)."""
    key = {}
    weld = [key.setdefault(tuple(round(x, 6) for x in p), len(key)) for p in mesh.v]
    edges = {}
    for t in mesh.f:
        ids = [weld[i] for i in t]
        if len(set(ids)) < 3:
            raise SystemExit(name + ": degenerate triangle")
        for k in range(3):
            e = (ids[k], ids[(k + 1) % 3])
            edges[e] = edges.get(e, 0) + 1
    for (a, b), n in edges.items():
        if n != 1 or edges.get((b, a)) != 1:
            raise SystemExit(name + ": not closed at edge %d-%d" % (a, b))
    if signed_volume(mesh.v, mesh.f) <= 0:
        raise SystemExit(name + ": wound inside out")


def ellipse_ring(x, yc, zc, w, h, n):
    return [(x, yc + w * math.cos(2 * math.pi * k / n), zc + h * math.sin(2 * math.pi * k / n))
            for k in range(n)]


def fuselage():
    """Elliptic cross-sections: an ellipsoidal nose, the cabin, an upswept tail cone."""
    stations = []
    for i in range(12):  # nose: half-ellipsoid from the tip back to the cabin
        u = math.cos(0.5 * math.pi * (i + 1) / 12)  # 1 (near the tip) -> 0 (cabin)
        x = CABIN_FRONT_X + (NOSE_X - CABIN_FRONT_X) * u
        s = math.sqrt(1 - u * u)
        stations.append((x, CABIN_W * s, CABIN_H * s, -0.12 * u))
    stations.append((0.5 * (CABIN_FRONT_X + CABIN_BACK_X), CABIN_W, CABIN_H, 0.0))
    tail_end = TAIL_X + 0.2
    for i in range(15):  # tail cone: taper and upsweep
        u = i / 14
        x = CABIN_BACK_X + (tail_end - CABIN_BACK_X) * u
        s = smoothstep(u)
        stations.append((x, CABIN_W - (CABIN_W - 0.16) * s, CABIN_H - (CABIN_H - 0.18) * s,
                         0.42 * s))
    rings = [[(NOSE_X, 0.0, -0.12)]]
    rings += [ellipse_ring(x, 0.0, zc, w, h, AROUND) for (x, w, h, zc) in stations]
    rings.append([(TAIL_X, 0.0, 0.42)])
    m = Mesh()
    m.loft(rings)
    return m


def airfoil(t):
    """Closed symmetric NACA 4-digit section: (s, n) with s the chord fraction aft of the
    leading edge and n the thickness offset per chord, trailing edge first, upper surface to
    the leading edge, then the lower surface back (no repeated point)."""
    xs = [0.5 * (1 - math.cos(math.pi * i / (AIRFOIL_POINTS + 1)))
          for i in range(AIRFOIL_POINTS + 2)]  # 0 (LE) .. 1 (TE)

    def half(x):
        return 5 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x ** 2 + 0.2843 * x ** 3 -
                        0.1036 * x ** 4)
    upper = [(x, half(x)) for x in reversed(xs[1:-1])]
    lower = [(x, -half(x)) for x in xs[1:-1]]
    return [(1.0, 0.0)] + upper + [(0.0, 0.0)] + lower


def lifting_surface(stations, place):
    """Lofts airfoil sections; stations: (station, le_x, chord, t/c); place(station, x, n) gives
    the vertex of chord point x (metres, forward positive) and thickness offset n (metres)."""
    rings = []
    for s, le, chord, t in stations:
        rings.append([place(s, le - a * chord, n * chord) for (a, n) in airfoil(t)])
    m = Mesh()
    m.loft(rings)
    return m


def wing():
    half = 0.5 * SPAN
    dz = math.tan(math.radians(DIHEDRAL_DEG))

    def chord(y):
        return ROOT_CHORD - (ROOT_CHORD - TIP_CHORD) * abs(y) / half

    def station(y):
        c = chord(y)
        return (y, 0.25 * c, c, ROOT_T - (ROOT_T - TIP_T) * abs(y) / half)
    ys = [-half, -NACELLE_Y, 0.0, NACELLE_Y, half]
    return lifting_surface([station(y) for y in ys],
                           lambda y, x, n: (x, y, WING_Z + abs(y) * dz + n))


def fin():
    tip_le = TAIL_X + 0.02 + FIN_TIP_CHORD  # trailing edge at the tip just inside the length
    stations = []
    for z in (FIN_ROOT_Z, FIN_TIP_Z):
        u = (z - FIN_ROOT_Z) / (FIN_TIP_Z - FIN_ROOT_Z)
        stations.append((z, FIN_ROOT_LE + (tip_le - FIN_ROOT_LE) * u,
                         FIN_ROOT_CHORD + (FIN_TIP_CHORD - FIN_ROOT_CHORD) * u, 0.12))
    return lifting_surface(stations, lambda z, x, n: (x, n, z)), tip_le


def stabiliser(root_le):
    half = 0.5 * STAB_SPAN
    sweep = math.tan(math.radians(STAB_SWEEP_DEG))

    def station(y):
        u = abs(y) / half
        return (y, root_le - abs(y) * sweep, STAB_ROOT_CHORD + (STAB_TIP_CHORD - STAB_ROOT_CHORD) * u,
                0.10)
    return lifting_surface([station(y) for y in (-half, 0.0, half)],
                           lambda y, x, n: (x, y, STAB_Z + n))


def nacelle(y0):
    """Body of revolution-like loft: spinner tip, spinner, the step out to the nacelle lip, the
    nacelle over and under the wing, and its tapered tail aft of the trailing edge."""
    z0 = WING_Z + NACELLE_Y * math.tan(math.radians(DIHEDRAL_DEG)) + 0.05
    rings = [[(NACELLE_FRONT_X + SPINNER_L, y0, z0)]]
    for i in range(1, 7):  # spinner: half-ellipsoid
        u = math.cos(0.5 * math.pi * i / 6)
        r = SPINNER_R * math.sqrt(1 - u * u)
        rings.append(ellipse_ring(NACELLE_FRONT_X + SPINNER_L * u, y0, z0, r, r, NACELLE_AROUND))
    for x, w, h, dz in ((NACELLE_FRONT_X, 0.30, 0.36, 0.0),
                        (NACELLE_FRONT_X - 0.4, 0.36, 0.44, -0.02),
                        (NACELLE_FRONT_X - 0.9, NACELLE_W, NACELLE_H, -0.03),
                        (NACELLE_FRONT_X - 3.1, NACELLE_W, NACELLE_H, -0.03),
                        (NACELLE_FRONT_X - 4.0, 0.28, 0.32, 0.02),
                        (NACELLE_FRONT_X - 4.6, 0.14, 0.15, 0.06)):
        rings.append(ellipse_ring(x, y0, z0 + dz, w, h, NACELLE_AROUND))
    rings.append([(NACELLE_FRONT_X - 4.9, y0, z0 + 0.08)])
    m = Mesh()
    m.loft(rings)
    return m, z0


def stack(p0, d):
    """Closed round tube from p0 (inside the nacelle) along unit d, STACK_L long."""
    a = (0.0, 0.0, 1.0)
    u = (d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0])
    nu = math.sqrt(sum(c * c for c in u))
    u = tuple(c / nu for c in u)
    w = (d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0])
    rings = []
    for s in (0.0, STACK_L):
        c = tuple(p0[i] + s * d[i] for i in range(3))
        rings.append([tuple(c[i] + STACK_R * (math.cos(2 * math.pi * k / 12) * u[i] +
                                              math.sin(2 * math.pi * k / 12) * w[i])
                            for i in range(3)) for k in range(12)])
    m = Mesh()
    m.loft(rings)
    return m


def write_gltf(path, name, mesh):
    check_closed(name, mesh)
    lo, hi = gltf_writer.write_gltf(path, name, mesh.v, mesh.f,
                                    "vtr scripts/make_c12_receiver_gltf.py")
    print("%s: %d triangles, %d vertices, x %.3f..%.3f y %.3f..%.3f z %.3f..%.3f" % (
        path, len(mesh.f), len(mesh.v), lo[2], hi[2], lo[0], hi[0], lo[1], hi[1]))


if __name__ == "__main__":
    airframe = Mesh()
    fin_mesh, fin_tip_le = fin()
    for part in (fuselage(), wing(), fin_mesh, stabiliser(fin_tip_le - 0.02)):
        airframe.add(part)
    nacelles, exhausts = Mesh(), Mesh()
    for side in (1.0, -1.0):
        n, z0 = nacelle(side * NACELLE_Y)
        nacelles.add(n)
        for out in (1.0, -1.0):  # one stack on each side of the nacelle, pointing aft and out
            d = (-0.6, 0.8 * out, 0.0)
            exhausts.add(stack((NACELLE_FRONT_X - 0.55, side * NACELLE_Y + 0.2 * out, z0 + 0.05), d))
    write_gltf("models/assets/c12_receiver.gltf", "airframe", airframe)
    write_gltf("models/assets/c12_receiver_nacelles.gltf", "nacelles", nacelles)
    write_gltf("models/assets/c12_receiver_exhausts.gltf", "exhausts", exhausts)
