#!/usr/bin/env python3
"""Writes a glTF of COUNT small mirrors on two facing walls (half on each), each mirror its own
mesh, for measuring what a reflection node costs (docs/memory.md). Usage:
  scripts/many_mirrors.py OUT.gltf [COUNT]   (COUNT defaults to 4000: about 2 MB)
Only the Python standard library."""
import base64
import json
import struct
import sys


def main():
    out = sys.argv[1]
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 4000
    columns = 50
    per_wall = (count + 1) // 2
    binary = bytearray()
    gltf = {
        "asset": {"version": "2.0", "generator": "scripts/many_mirrors.py"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "scene": 0, "scenes": [{"name": "many_mirrors", "nodes": []}],
        "nodes": [], "meshes": [], "accessors": [], "bufferViews": [],
        "materials": [
            {"name": "mirror", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.9, 0.9, 1.0],
                                                        "metallicFactor": 1.0, "roughnessFactor": 0.0}},
            {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.1, 0.1, 1.0],
                                                     "metallicFactor": 0.0, "roughnessFactor": 0.9}}],
        "cameras": [{"name": "camera", "type": "perspective",
                     "perspective": {"yfov": 0.9, "znear": 0.05, "zfar": 100.0}}],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "light", "type": "point", "color": [1, 1, 1], "intensity": 40.0}]}},
    }

    def view(data, target):
        while len(binary) % 4:
            binary.append(0)
        gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(binary),
                                    "byteLength": len(data), "target": target})
        binary.extend(data)
        return len(gltf["bufferViews"]) - 1

    def accessor(data, target, component, count_, kind, lo=None, hi=None):
        a = {"bufferView": view(data, target), "componentType": component, "count": count_, "type": kind}
        if lo is not None:
            a["min"], a["max"] = lo, hi
        gltf["accessors"].append(a)
        return len(gltf["accessors"]) - 1

    def add_mesh(name, positions, normal, material):
        pos = struct.pack("<12f", *[c for p in positions for c in p])
        nor = struct.pack("<12f", *(normal * 4))
        idx = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
        lo = [min(p[k] for p in positions) for k in range(3)]
        hi = [max(p[k] for p in positions) for k in range(3)]
        attributes = {"POSITION": accessor(pos, 34962, 5126, 4, "VEC3", lo, hi),
                      "NORMAL": accessor(nor, 34962, 5126, 4, "VEC3")}
        indices = accessor(idx, 34963, 5123, 6, "SCALAR")
        gltf["meshes"].append({"name": name, "primitives": [
            {"attributes": attributes, "indices": indices, "mode": 4, "material": material}]})
        return len(gltf["meshes"]) - 1

    def add_node(node):
        gltf["nodes"].append(node)
        gltf["scenes"][0]["nodes"].append(len(gltf["nodes"]) - 1)

    half = 0.09
    for i in range(count):
        wall, k = divmod(i, per_wall)
        row, column = divmod(k, columns)
        rows = (per_wall + columns - 1) // columns
        x, y = -5.0 + 0.2 * column, -0.2 * (rows // 2) + 0.2 * row  # centred at y = 0
        z, facing = (-5.0, 1.0) if wall == 0 else (5.0, -1.0)
        # Counter-clockwise seen from the side the mirror faces.
        quad = [(x - half, y - half, z), (x + half, y - half, z), (x + half, y + half, z),
                (x - half, y + half, z)]
        if facing < 0:
            quad.reverse()
        add_node({"name": "mirror_%d" % i, "mesh": add_mesh("mirror_%d" % i, quad, [0.0, 0.0, facing], 0)})
    box = [(-0.5, -0.5, 0.0), (0.5, -0.5, 0.0), (0.5, 0.5, 0.0), (-0.5, 0.5, 0.0)]
    add_node({"name": "red_card", "mesh": add_mesh("red_card", box, [0.0, 0.0, 1.0], 1)})
    add_node({"name": "camera", "translation": [0.0, 0.0, 4.0], "camera": 0})
    add_node({"name": "light", "translation": [0.0, 3.0, 0.0],
              "extensions": {"KHR_lights_punctual": {"light": 0}}})
    gltf["buffers"] = [{"byteLength": len(binary), "uri": "data:application/octet-stream;base64," +
                        base64.b64encode(bytes(binary)).decode("ascii")}]
    with open(out, "w") as f:
        json.dump(gltf, f, separators=(",", ":"))


if __name__ == "__main__":
    main()
