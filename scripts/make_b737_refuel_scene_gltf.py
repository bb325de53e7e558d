#!/usr/bin/env python3
"""Authors the ground-refuelling scene meshes in models/assets/ (glTF 2.0, embedded buffers).

Seed 001 (Yildirim et al.) refuels a parked Boeing 737-400 through the pressure refuelling adaptor
of its single-point refuelling station. What is modelled (nominal, 737-class, not Boeing data):

  Aircraft frame F (vtr body axes: x forward, y left, z up), origin on the fuselage axis at the
  fore-aft station of the refuelling panel. The lower part of the fuselage (a circular cylinder
  of diameter 3.76 m, 14 m long, cut 0.47 m above its axis), the right wing (y < 0) from inside
  the fuselage to 9 m from the axis: a flat-bottomed tapered slab (chord 5.9 m at 1 m, 3.3 m at
  9 m, 4.11 m at the station), 25 deg leading-edge sweep, 6 deg dihedral; its lower surface is a
  plane from 6 % chord aft. The refuelling station sits in that lower surface, 6.5 m outboard of
  the axis (outboard of the engine) and 0.6 m aft of the leading edge: a rectangular opening
  0.35 m (fore-aft) x 0.30 m (spanwise, along the surface), a recess 0.08 m deep into the wing
  with a dark interior, and its access door open (hinged on the opening's forward edge, swung
  110 deg down). The adaptor's flange sits on the recess ceiling, so its mating face is 0.014 m
  inside the opening. Files:
      b737_lower_fuselage_wing_root.gltf  fuselage section + right wing with the opening (paint)
      b737_refuel_recess.gltf             the recess walls and ceiling (dark interior)
      b737_refuel_door.gltf               the open access door (a 0.012 m plate)
  The MS24484-5-class 2.5 in adaptor (interfaces/refuelling_adaptor.h, nominal figures) in its
  frame A (origin at the centre of the mating face, +z out of the face, +x towards lug 0):
      ms24484_adaptor.gltf  face ring, bore, recessed poppet, body, three lugs, flange; three glTF
                            materials (machined aluminium, anodised poppet, grey flange) whose
                            base colours vtr multiplies into the body's scenario material (a 1x1
                            white base-colour texture makes vtr keep the per-primitive colours).

Every primitive carries flat NORMALs and a pbrMetallicRoughness material. glTF is +Y up, +Z front,
so a vtr point (x, y, z) is written as glTF (y, z, x) (scripts/gltf_writer.py). Run from the
repository root:
    python3 scripts/make_b737_refuel_scene_gltf.py          # writes the four files
    python3 scripts/make_b737_refuel_scene_gltf.py --check  # exit 1 if a committed file differs
"""
import base64
import json
import math
import struct
import sys
import zlib

GENERATOR = "vtr scripts/make_b737_refuel_scene_gltf.py"

# --- aircraft (frame F), metres -------------------------------------------------------------
FUSELAGE_R = 1.88                 # 3.76 m diameter (737 fuselage width)
FUSELAGE_X0, FUSELAGE_X1 = -7.0, 7.0
FUSELAGE_CUT_RAD = 0.25           # the arc runs 0.25 rad above the horizontal on each side
FUSELAGE_SEGMENTS = 64

WING_S0, WING_S1 = 1.0, 9.0       # spanwise stations s = |y|: root (inside fuselage), outer end
CHORD0, CHORD1 = 5.9, 3.3         # chord at WING_S0, WING_S1
TC0, TC1 = 0.15, 0.11             # thickness / chord at WING_S0, WING_S1
LOWER_Z0 = -1.35                  # lower surface at WING_S0 (low wing)
DIHEDRAL_DEG = 6.0
SWEEP_LE_DEG = 25.0
FLAT_FROM = 0.06                  # the lower surface is planar from this chord fraction aft
CHORD_POINTS = 20                 # upper-surface points, leading to trailing edge

PANEL_S = 6.5                     # station of the opening's centre, |y|
PANEL_LE_OFFSET = 0.6             # local leading edge ahead of the opening's centre (x)
OPENING_X = 0.35                  # opening, fore-aft
OPENING_W = 0.30                  # opening, spanwise along the surface
RECESS_DEPTH = 0.08
DOOR_THICKNESS = 0.012            # models/b737_refuel_panel.h: kDoorThickness_m
DOOR_OPEN_DEG = 110.0             # kDoorOpen_deg
ADAPTOR_BASE_DEPTH = 0.066        # flange bottom below the face (kFlangeBottomZ_m)

# --- adaptor (frame A), metres; interfaces/refuelling_adaptor.h holds the same figures -----------
FACE_R, BORE_R = 0.0445, 0.0318
POPPET_R, POPPET_Z = 0.0300, -0.010
BODY_R, BODY_Z0, BODY_Z1 = 0.0445, 0.0, -0.060
LUG_R0, LUG_R1, LUG_WIDTH_DEG, LUG_Z0, LUG_Z1 = 0.0445, 0.0560, 30.0, -0.012, -0.020
FLANGE_R, FLANGE_Z0, FLANGE_Z1 = 0.075, -0.060, -0.066
ROUND = 96                        # segments around the adaptor (lug edges fall on them: 96 / 12)

TAN_D = math.tan(math.radians(DIHEDRAL_DEG))
SIN_D, COS_D = math.sin(math.radians(DIHEDRAL_DEG)), math.cos(math.radians(DIHEDRAL_DEG))


class Mesh:
    """Vertices and counter-clockwise triangles."""

    def __init__(self):
        self.v, self.f = [], []

    def point(self, p):
        self.v.append(tuple(float(c) for c in p))
        return len(self.v) - 1

    def tri(self, a, b, c):
        self.f.append((a, b, c))

    def quad(self, a, b, c, d):
        """Quad a-b-c-d, counter-clockwise seen from the side it faces."""
        self.f += [(a, b, c), (a, c, d)]

    def polygon(self, pts):
        """Convex planar polygon given counter-clockwise seen from the side it faces."""
        idx = [self.point(p) for p in pts]
        for k in range(1, len(idx) - 1):
            self.tri(idx[0], idx[k], idx[k + 1])


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


# --- aircraft ----------------------------------------------------------------------------------

def fuselage(mesh):
    """Closed prism: the circular segment below z = R sin(cut), from x0 to x1."""
    n = FUSELAGE_SEGMENTS
    a0, a1 = math.pi - FUSELAGE_CUT_RAD, 2 * math.pi + FUSELAGE_CUT_RAD
    ring = [(FUSELAGE_R * math.cos(a0 + (a1 - a0) * k / n), FUSELAGE_R *
             math.sin(a0 + (a1 - a0) * k / n)) for k in range(n + 1)]
    back = [mesh.point((FUSELAGE_X0, y, z)) for y, z in ring]
    front = [mesh.point((FUSELAGE_X1, y, z)) for y, z in ring]
    m = len(ring)
    for k in range(m):  # arc quads and, for k = m - 1, the flat top between the cut edges
        j = (k + 1) % m
        mesh.quad(back[k], back[j], front[j], front[k])
    for k in range(1, m - 1):  # caps (convex section)
        mesh.tri(front[0], front[k], front[k + 1])
        mesh.tri(back[0], back[k + 1], back[k])


def chord(s):
    return CHORD0 + (CHORD1 - CHORD0) * (s - WING_S0) / (WING_S1 - WING_S0)


def thickness(s):
    return chord(s) * (TC0 + (TC1 - TC0) * (s - WING_S0) / (WING_S1 - WING_S0))


def x_le(s):
    return PANEL_LE_OFFSET - (s - PANEL_S) * math.tan(math.radians(SWEEP_LE_DEG))


def z_lower(s):
    return LOWER_Z0 + (s - WING_S0) * TAN_D


def naca(u):
    """Normalised symmetric NACA 4-digit half-thickness, 0 at both ends, about 1 at u = 0.3."""
    return 10 * (0.2969 * math.sqrt(u) - 0.1260 * u - 0.3516 * u * u + 0.2843 * u ** 3 -
                 0.1036 * u ** 4)


def section(s):
    """(x, z) points of the section at station s: from the trailing edge over the upper surface
    to the leading edge, then aft along the lower surface's leading-edge curve to the start of its
    flat part (FLAT_FROM); the flat part closes the loop back to the trailing edge."""
    c, t, z0, xl = chord(s), thickness(s), z_lower(s), x_le(s)
    upper = []
    for k in range(CHORD_POINTS + 1):
        u = 1.0 - k / CHORD_POINTS
        upper.append((xl - u * c, z0 + t * (0.25 * (1 - u) + 0.75 * naca(u))))
    lower_le = []
    for k in range(1, 5):
        u = FLAT_FROM * k / 4
        lower_le.append((xl - u * c, z0 + 0.25 * t * (1 - u / FLAT_FROM) ** 2))
    return upper + lower_le  # last point: the start of the flat lower surface


def wing(mesh):
    """The right wing (y = -s): lofted upper surface and leading edge, planar lower surface
    with the rectangular opening, both end faces closed."""
    hs = 0.5 * OPENING_W * COS_D  # the opening's spanwise half-width in s
    stations = sorted(set([WING_S0 + (WING_S1 - WING_S0) * k / 16 for k in range(17)] +
                          [PANEL_S - hs, PANEL_S + hs]))
    stations = [s for s in stations if not (PANEL_S - hs < s < PANEL_S + hs)]
    loops = []
    for s in stations:
        loops.append([mesh.point((x, -s, z)) for x, z in section(s)])
    m = len(loops[0])
    for a, b in zip(loops, loops[1:]):  # a inboard, b outboard
        for k in range(m - 1):
            # the loop runs TE -> upper -> LE -> lower: outward faces
            mesh.quad(a[k], b[k], b[k + 1], a[k + 1])
    # planar lower surface: from the flat start (loop[-1]) aft to the trailing edge (loop[0])
    x0 = -0.5 * OPENING_X
    x1 = 0.5 * OPENING_X
    for i in range(len(stations) - 1):
        a, b = loops[i], loops[i + 1]
        sa, sb = stations[i], stations[i + 1]
        if abs(sa - (PANEL_S - hs)) < 1e-12 and abs(sb - (PANEL_S + hs)) < 1e-12:
            # the opening's band: the strip ahead of the opening and the strip behind it
            pa0 = mesh.point((x0, -sa, z_lower(sa)))
            pa1 = mesh.point((x1, -sa, z_lower(sa)))
            pb0 = mesh.point((x0, -sb, z_lower(sb)))
            pb1 = mesh.point((x1, -sb, z_lower(sb)))
            mesh.quad(a[-1], b[-1], pb1, pa1)   # ahead (forward of x1), facing down
            mesh.quad(pa0, pb0, b[0], a[0])     # behind (aft of x0)
        else:
            mesh.quad(a[-1], b[-1], b[0], a[0])
    for loop, sign in ((loops[0], 1), (loops[-1], -1)):  # end faces (fans from the centroid)
        cx = sum(mesh.v[i][0] for i in loop) / m
        cz = sum(mesh.v[i][2] for i in loop) / m
        c = mesh.point((cx, mesh.v[loop[0]][1], cz))
        for k in range(m):
            j = (k + 1) % m
            if sign > 0:  # the inboard end faces +y
                mesh.tri(c, loop[k], loop[j])
            else:
                mesh.tri(c, loop[j], loop[k])


def panel_frame():
    """Centre of the opening on the lower skin, inward (up) normal, fore-aft and outboard unit
    vectors along the surface (frame F)."""
    centre = (0.0, -PANEL_S, z_lower(PANEL_S))
    n_up = (0.0, SIN_D, COS_D)
    e_x = (1.0, 0.0, 0.0)
    e_s = (0.0, -COS_D, SIN_D)
    return centre, n_up, e_x, e_s


def recess(mesh):
    """Four walls and the ceiling of the recess, facing into the cavity."""
    c, n, ex, es = panel_frame()
    hx, hw = 0.5 * OPENING_X, 0.5 * OPENING_W

    def corner(i, j, depth):
        return add(add(add(c, scale(ex, i * hx)), scale(es, j * hw)), scale(n, depth))

    bottom = [corner(-1, -1, 0), corner(1, -1, 0), corner(1, 1, 0), corner(-1, 1, 0)]
    top = [corner(-1, -1, RECESS_DEPTH), corner(1, -1, RECESS_DEPTH), corner(1, 1, RECESS_DEPTH),
           corner(-1, 1, RECESS_DEPTH)]
    mesh.polygon(top)  # the ceiling faces down (into the cavity)
    for k in range(4):
        j = (k + 1) % 4
        mesh.polygon([bottom[k], bottom[j], top[j], top[k]])


def door(mesh):
    """The open door: a plate hinged on the opening's forward edge, swung DOOR_OPEN_DEG down."""
    c, n, ex, es = panel_frame()
    hx, hw = 0.5 * OPENING_X, 0.5 * OPENING_W
    th = math.radians(DOOR_OPEN_DEG)
    hinge = add(c, scale(ex, hx))
    # closed, the plate runs from the hinge towards -x; opening turns that towards -n (down)
    d = add(scale(ex, -math.cos(th)), scale(n, -math.sin(th)))
    t = (d[1] * es[2] - d[2] * es[1], d[2] * es[0] - d[0] * es[2], d[0] * es[1] - d[1] * es[0])
    corners = []
    for a in (0.0, OPENING_X):
        for w in (-hw, hw):
            for b in (0.0, DOOR_THICKNESS):
                corners.append(add(add(add(hinge, scale(d, a)), scale(es, w)), scale(t, b)))
    # box corner index = 4 a + 2 w + b; faces of the box
    box = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    for q in box:
        pts = [corners[i] for i in q]
        mesh.polygon(pts)
    # make the box consistently outward: flip a face whose normal points at the centre
    centre = scale(tuple(sum(p[i] for p in corners) for i in range(3)), 1 / 8)
    for k in range(len(mesh.f) - 12, len(mesh.f), 1):
        a, b, cc = (mesh.v[i] for i in mesh.f[k])
        u = tuple(b[i] - a[i] for i in range(3))
        v = tuple(cc[i] - a[i] for i in range(3))
        nrm = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        out = tuple(a[i] - centre[i] for i in range(3))
        if sum(nrm[i] * out[i] for i in range(3)) < 0:
            f = mesh.f[k]
            mesh.f[k] = (f[0], f[2], f[1])


# --- adaptor -----------------------------------------------------------------------------------

def circle(r, z, k):
    a = 2 * math.pi * k / ROUND
    return (r * math.cos(a), r * math.sin(a), z)


def annulus_up(mesh, r0, r1, z, down=False):
    """Flat annulus r0..r1 (r0 = 0: a disc) in the plane z, facing +z (or -z)."""
    for k in range(ROUND):
        p = [circle(r0, z, k), circle(r1, z, k), circle(r1, z, k + 1), circle(r0, z, k + 1)]
        if r0 == 0.0:
            p = p[1:]
        mesh.polygon(p[::-1] if down else p)


def tube(mesh, r, z0, z1, inward=False):
    """Cylinder wall of radius r between z0 > z1, facing out (or in)."""
    for k in range(ROUND):
        p = [circle(r, z1, k), circle(r, z1, k + 1), circle(r, z0, k + 1), circle(r, z0, k)]
        mesh.polygon(p[::-1] if inward else p)


def lug(mesh, i):
    """Block r LUG_R0..LUG_R1 over 30 deg about lug_angle(i), z LUG_Z0..LUG_Z1."""
    per = ROUND * LUG_WIDTH_DEG / 360.0
    assert abs(per - round(per)) < 1e-9
    per = int(round(per))
    k0 = i * ROUND // 3 - per // 2
    for k in range(k0, k0 + per):
        top = [circle(LUG_R0, LUG_Z0, k), circle(LUG_R1, LUG_Z0, k), circle(LUG_R1, LUG_Z0, k + 1),
               circle(LUG_R0, LUG_Z0, k + 1)]
        mesh.polygon(top)
        mesh.polygon([circle(LUG_R0, LUG_Z1, k), circle(LUG_R0, LUG_Z1, k + 1),
                      circle(LUG_R1, LUG_Z1, k + 1), circle(LUG_R1, LUG_Z1, k)])
        mesh.polygon([circle(LUG_R1, LUG_Z1, k), circle(LUG_R1, LUG_Z1, k + 1),
                      circle(LUG_R1, LUG_Z0, k + 1), circle(LUG_R1, LUG_Z0, k)])
    for k, sign in ((k0, -1), (k0 + per, 1)):  # side faces
        p = [circle(LUG_R0, LUG_Z1, k), circle(LUG_R1, LUG_Z1, k), circle(LUG_R1, LUG_Z0, k),
             circle(LUG_R0, LUG_Z0, k)]
        mesh.polygon(p if sign < 0 else p[::-1])


def adaptor_parts():
    aluminium, poppet, flange = Mesh(), Mesh(), Mesh()
    annulus_up(aluminium, BORE_R, FACE_R, 0.0)             # face ring
    tube(aluminium, BORE_R, 0.0, POPPET_Z, inward=True)    # bore wall
    annulus_up(aluminium, POPPET_R, BORE_R, POPPET_Z)      # bore floor around the poppet
    annulus_up(poppet, 0.0, POPPET_R, POPPET_Z)            # poppet
    tube(aluminium, BODY_R, BODY_Z0, BODY_Z1)              # body
    for i in range(3):
        lug(aluminium, i)
    annulus_up(flange, BODY_R, FLANGE_R, FLANGE_Z0)        # flange top around the body
    tube(flange, FLANGE_R, FLANGE_Z0, FLANGE_Z1)           # flange rim
    annulus_up(flange, 0.0, FLANGE_R, FLANGE_Z1, down=True)  # flange bottom (on the panel)
    return [("machined_aluminium", (0.91, 0.92, 0.92), 1.0, 0.3, aluminium),
            ("anodised_poppet", (0.22, 0.22, 0.24), 0.8, 0.5, poppet),
            ("flange_grey", (0.45, 0.46, 0.47), 0.5, 0.6, flange)]


# --- writer ------------------------------------------------------------------------------------

def white_png():
    """A 1x1 white RGB PNG (deterministic bytes)."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
    raw = b"\x00\xff\xff\xff"
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def gltf_text(name, parts, textured):
    """glTF text of one node whose mesh has one primitive per (material, colour, metallic,
    roughness, Mesh) part; vertices are split per triangle so that each carries its flat normal."""
    data = b""
    views, accessors, primitives, materials = [], [], [], []

    def view(blob, target):
        nonlocal data
        while len(data) % 4:
            data += b"\x00"
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(blob),
                      "target": target})
        data += blob
        return len(views) - 1

    for mi, (mat, colour, metallic, roughness, mesh) in enumerate(parts):
        pos, nrm = [], []
        for (a, b, c) in mesh.f:
            pa, pb, pc = mesh.v[a], mesh.v[b], mesh.v[c]
            u = [pb[i] - pa[i] for i in range(3)]
            v = [pc[i] - pa[i] for i in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            ln = math.sqrt(sum(x * x for x in n)) or 1.0
            n = [x / ln for x in n]
            for p in (pa, pb, pc):
                pos.append((p[1], p[2], p[0]))  # vtr (x, y, z) -> glTF (y, z, x)
                nrm.append((n[1], n[2], n[0]))
        count = len(pos)
        idx = struct.pack("<%dI" % count, *range(count))
        iv = view(idx, 34963)
        pv = view(b"".join(struct.pack("<3f", *p) for p in pos), 34962)
        nv = view(b"".join(struct.pack("<3f", *p) for p in nrm), 34962)
        lo = [min(p[i] for p in pos) for i in range(3)]
        hi = [max(p[i] for p in pos) for i in range(3)]
        base = len(accessors)
        accessors += [
            {"bufferView": iv, "componentType": 5125, "count": count, "type": "SCALAR"},
            {"bufferView": pv, "componentType": 5126, "count": count, "type": "VEC3",
             "min": lo, "max": hi},
            {"bufferView": nv, "componentType": 5126, "count": count, "type": "VEC3"}]
        attributes = {"POSITION": base + 1, "NORMAL": base + 2}
        if textured:
            tv = view(b"\x00" * (8 * count), 34962)
            accessors.append({"bufferView": tv, "componentType": 5126, "count": count,
                              "type": "VEC2"})
            attributes["TEXCOORD_0"] = base + 3
        primitives.append({"attributes": attributes, "indices": base, "material": mi, "mode": 4})
        pbr = {"baseColorFactor": [colour[0], colour[1], colour[2], 1.0],
               "metallicFactor": metallic, "roughnessFactor": roughness}
        if textured:
            pbr["baseColorTexture"] = {"index": 0}
        materials.append({"name": mat, "pbrMetallicRoughness": pbr})
    doc = {
        "asset": {"version": "2.0", "generator": GENERATOR},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": name}],
        "meshes": [{"name": name, "primitives": primitives}],
        "materials": materials,
        "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64," +
                     base64.b64encode(data).decode()}],
        "bufferViews": views,
        "accessors": accessors,
    }
    if textured:
        doc["textures"] = [{"source": 0, "sampler": 0}]
        doc["samplers"] = [{"magFilter": 9728, "minFilter": 9728}]
        doc["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(white_png()).decode()}]
    return json.dumps(doc, indent=1) + "\n"


def outputs():
    airframe, rec, dr = Mesh(), Mesh(), Mesh()
    fuselage(airframe)
    wing(airframe)
    recess(rec)
    door(dr)
    return {
        "models/assets/b737_lower_fuselage_wing_root.gltf":
            gltf_text("lower_fuselage_wing_root",
                      [("paint_white", (0.85, 0.86, 0.88), 0.0, 0.5, airframe)], False),
        "models/assets/b737_refuel_recess.gltf":
            gltf_text("refuel_recess", [("recess_dark", (0.05, 0.05, 0.05), 0.0, 0.8, rec)],
                      False),
        "models/assets/b737_refuel_door.gltf":
            gltf_text("refuel_door", [("paint_grey", (0.6, 0.61, 0.63), 0.0, 0.5, dr)], False),
        "models/assets/ms24484_adaptor.gltf": gltf_text("ms24484_adaptor", adaptor_parts(), True),
    }


if __name__ == "__main__":
    check = "--check" in sys.argv[1:]
    stale = []
    for path, text in outputs().items():
        if check:
            try:
                with open(path) as f:
                    same = f.read() == text
            except OSError:
                same = False
            if not same:
                stale.append(path)
        else:
            with open(path, "w") as f:
                f.write(text)
    if stale:
        print("out of date (run python3 scripts/make_b737_refuel_scene_gltf.py): " +
              ", ".join(stale))
        sys.exit(1)
