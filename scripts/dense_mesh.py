#!/usr/bin/env python3
"""Writes a glTF (with its .bin beside it) of one smooth, dense height-field mesh of about
TRIANGLES triangles over a mirror floor, for timing scene loads with and without LOD chains
(docs/memory.md). Usage:
  scripts/dense_mesh.py OUT.gltf [TRIANGLES]   (TRIANGLES defaults to 1000000)
Only the Python standard library."""
import json
import math
import os
import struct
import sys


def main():
    out = sys.argv[1]
    triangles = int(sys.argv[2]) if len(sys.argv) > 2 else 1000000
    n = max(2, int(math.sqrt(triangles / 2)) + 1)  # vertices per side
    positions, normals = bytearray(), bytearray()
    for j in range(n):
        for i in range(n):
            x, z = 2.0 * i / (n - 1) - 1.0, 2.0 * j / (n - 1) - 1.0
            y = 0.1 * math.sin(6.0 * x) * math.cos(5.0 * z)
            dx = 0.6 * math.cos(6.0 * x) * math.cos(5.0 * z)
            dz = -0.5 * math.sin(6.0 * x) * math.sin(5.0 * z)
            length = math.sqrt(dx * dx + 1.0 + dz * dz)
            positions += struct.pack("<3f", x, y + 0.5, z)
            normals += struct.pack("<3f", -dx / length, 1.0 / length, -dz / length)
    indices = bytearray()
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            indices += struct.pack("<6I", a, a + n, a + 1, a + 1, a + n, a + n + 1)
    floor_pos = struct.pack("<12f", -2, 0, -2, -2, 0, 2, 2, 0, 2, 2, 0, -2)
    floor_nor = struct.pack("<12f", *([0, 1, 0] * 4))
    floor_idx = struct.pack("<6I", 0, 1, 2, 0, 2, 3)
    chunks = [positions, normals, indices, floor_pos, floor_nor, floor_idx]
    binary, views = bytearray(), []
    for chunk, target in zip(chunks, [34962, 34962, 34963, 34962, 34962, 34963]):
        views.append({"buffer": 0, "byteOffset": len(binary), "byteLength": len(chunk), "target": target})
        binary += chunk
    count = n * n
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3",
         "min": [-1.0, 0.4, -1.0], "max": [1.0, 0.6, 1.0]},
        {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5125, "count": len(indices) // 4, "type": "SCALAR"},
        {"bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-2, 0, -2], "max": [2, 0, 2]},
        {"bufferView": 4, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 5, "componentType": 5125, "count": 6, "type": "SCALAR"}]
    bin_name = os.path.splitext(os.path.basename(out))[0] + ".bin"
    gltf = {
        "asset": {"version": "2.0", "generator": "scripts/dense_mesh.py"},
        "scene": 0, "scenes": [{"name": "dense_mesh", "nodes": [0, 1, 2, 3]}],
        "nodes": [{"name": "surface", "mesh": 0}, {"name": "mirror_floor", "mesh": 1},
                  {"name": "camera", "translation": [0.0, 1.6, 2.6],
                   "rotation": [-0.2588190, 0.0, 0.0, 0.9659258], "camera": 0},
                  {"name": "sun", "rotation": [-0.5, 0.0, 0.0, 0.8660254], "extensions": {
                      "KHR_lights_punctual": {"light": 0}}}],
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "sun", "type": "directional", "color": [1, 1, 1], "intensity": 3.0}]}},
        "meshes": [
            {"name": "surface", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1},
                                                "indices": 2, "material": 0}]},
            {"name": "mirror_floor", "primitives": [{"attributes": {"POSITION": 3, "NORMAL": 4},
                                                     "indices": 5, "material": 1}]}],
        "materials": [
            {"name": "clay", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.3, 1.0],
                                                      "metallicFactor": 0.0, "roughnessFactor": 0.9}},
            {"name": "mirror", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.9, 0.9, 1.0],
                                                        "metallicFactor": 1.0, "roughnessFactor": 0.0}}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.05, "zfar": 50.0}}],
        "accessors": accessors, "bufferViews": views,
        "buffers": [{"byteLength": len(binary), "uri": bin_name}]}
    with open(os.path.join(os.path.dirname(out) or ".", bin_name), "wb") as f:
        f.write(binary)
    with open(out, "w") as f:
        json.dump(gltf, f, indent=1)


if __name__ == "__main__":
    main()
