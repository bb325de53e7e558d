"""Writes one triangle mesh as a glTF 2.0 file with an embedded buffer (the asset generators'
shared writer: scripts/make_ma3_drogue_gltf.py, scripts/make_c12_receiver_gltf.py).

Vertices are in vtr's body frame (x forward, y left, z up), metres; glTF is +Y up, +Z front, so a
vtr point (x, y, z) is written as glTF (y, z, x). Indices are uint32, positions float32.
"""
import base64
import json
import struct


def write_gltf(path, name, vertices, faces, generator):
    """Writes `vertices` (x, y, z tuples, m) and `faces` (counter-clockwise index triples) to
    `path` as a single-node, single-primitive glTF; returns the glTF-axis bounds (lo, hi)."""
    gl = [(y, z, x) for (x, y, z) in vertices]  # vtr (x, y, z) -> glTF (y, z, x)
    idx = b"".join(struct.pack("<3I", *t) for t in faces)
    pos = b"".join(struct.pack("<3f", *p) for p in gl)
    data = idx + pos
    lo = [min(p[i] for p in gl) for i in range(3)]
    hi = [max(p[i] for p in gl) for i in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": generator},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": name}],
        "meshes": [{"name": name, "primitives": [{"attributes": {"POSITION": 1}, "indices": 0,
                                                  "mode": 4}]}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(data).decode()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(idx), "target": 34963},
            {"buffer": 0, "byteOffset": len(idx), "byteLength": len(pos), "target": 34962}],
        "accessors": [
            {"bufferView": 0, "componentType": 5125, "count": 3 * len(faces), "type": "SCALAR"},
            {"bufferView": 1, "componentType": 5126, "count": len(gl), "type": "VEC3",
             "min": lo, "max": hi}],
    }
    with open(path, "w") as out:
        json.dump(doc, out, indent=1)
        out.write("\n")
    return lo, hi
