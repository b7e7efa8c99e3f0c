#!/usr/bin/env python3
"""Writes the glTF test models of tests/data/gltf and tests/data/bad.

A unit cube [0,1]^3 in glTF's y-up coordinates, indexed, with normals, a
red material, under a node moved by (2, 0, 0) and turned 90 degrees about
glTF's y; a second node with the same mesh (an instance) scaled by 0.5; a
camera node. The same as .gltf (embedded buffer), .gltf with an external
.bin, and .glb; then broken variants for the bad-input table."""
import base64, json, math, struct, sys, os, copy

here = os.path.dirname(os.path.abspath(__file__))
bad = os.path.join(here, '..', 'bad')

P = [(0,0,0),(1,0,0),(1,1,0),(0,1,0),(0,0,1),(1,0,1),(1,1,1),(0,1,1)]
# faces counter-clockwise seen from outside
Q = [(0,3,2,1),(4,5,6,7),(0,1,5,4),(1,2,6,5),(2,3,7,6),(3,0,4,7)]
tris = []
for a,b,c,d in Q: tris += [a,b,c, a,c,d]
normals = []
for p in P: normals.append(tuple((x-0.5)/math.sqrt(0.75) for x in p))
pos = b''.join(struct.pack('<3f', *p) for p in P)
nor = b''.join(struct.pack('<3f', *n) for n in normals)
idx = b''.join(struct.pack('<H', i) for i in tris)
blob = pos + nor + idx
while len(blob) % 4: blob += b'\0'

s = math.sqrt(0.5)
def model(uri):
    return {
        "asset": {"version": "2.0", "generator": "sightline tests"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2]}],
        "nodes": [
            {"name": "cube", "mesh": 0, "translation": [2, 0, 0], "rotation": [0, s, 0, s]},
            {"name": "small", "mesh": 0, "scale": [0.5, 0.5, 0.5], "translation": [-2, 0, 0]},
            {"name": "eye", "camera": 0, "translation": [0, 1, 8]},
        ],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.01, "aspectRatio": 1.5}}],
        "meshes": [{"name": "cube", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.1, 0.1, 1]}}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [0,0,0], "max": [1,1,1]},
            {"bufferView": 1, "componentType": 5126, "count": 8, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": 36, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
            {"buffer": 0, "byteOffset": len(pos), "byteLength": len(nor)},
            {"buffer": 0, "byteOffset": len(pos) + len(nor), "byteLength": len(idx)},
        ],
        "buffers": [dict({"byteLength": len(blob)}, **({"uri": uri} if uri else {}))],
    }

def write_gltf(path, m):
    with open(path, 'w') as f: json.dump(m, f, indent=1)

def write_glb(path, m, bin_blob):
    j = json.dumps(m).encode()
    while len(j) % 4: j += b' '
    chunks = struct.pack('<II', len(j), 0x4E4F534A) + j
    if bin_blob is not None: chunks += struct.pack('<II', len(bin_blob), 0x004E4942) + bin_blob
    with open(path, 'wb') as f: f.write(struct.pack('<III', 0x46546C67, 2, 12 + len(chunks)) + chunks)

data_uri = 'data:application/octet-stream;base64,' + base64.b64encode(blob).decode()
write_gltf(os.path.join(here, 'cubes.gltf'), model(data_uri))
write_gltf(os.path.join(here, 'cubes_external.gltf'), model('cubes.bin'))
with open(os.path.join(here, 'cubes.bin'), 'wb') as f: f.write(blob)
write_glb(os.path.join(here, 'cubes.glb'), model(None), blob)

def broken(name, change):
    m = model(data_uri); change(m); write_gltf(os.path.join(bad, name), m)
broken('gltf_accessor_past_view.gltf', lambda m: m['accessors'][0].update(count=9))
far = bytearray(blob); far[len(pos) + len(nor) + 10] = 9  # index 5 of the triangles: 9
write_glb(os.path.join(bad, 'gltf_index_out_of_range.glb'), model(None), bytes(far))
broken('gltf_cycle.gltf', lambda m: m['nodes'][0].update(children=[1]) or m['nodes'][1].update(children=[0]))
broken('gltf_view_past_buffer.gltf', lambda m: m['bufferViews'][1].update(byteLength=4000))
broken('gltf_integer_positions.gltf', lambda m: m['accessors'][0].update(componentType=5123))
broken('gltf_missing_mesh.gltf', lambda m: m['nodes'][0].update(mesh=7))
broken('gltf_sparse.gltf', lambda m: m['accessors'][0].update(sparse={"count": 1, "indices": {"bufferView": 2, "componentType": 5123}, "values": {"bufferView": 0}}))
broken('gltf_singular.gltf', lambda m: m['nodes'][0].update(scale=[1, 0, 1]))
broken('gltf_not_triangles.gltf', lambda m: m['accessors'][2].update(count=35) or m['bufferViews'][2].update(byteLength=70))
mm = model('missing.bin'); write_gltf(os.path.join(bad, 'gltf_missing_buffer.gltf'), mm)
with open(os.path.join(bad, 'gltf_truncated.glb'), 'wb') as f:
    write_glb('/tmp/_t.glb', model(None), blob); f.write(open('/tmp/_t.glb', 'rb').read()[:200])
with open(os.path.join(bad, 'gltf_garbage.gltf'), 'w') as f: f.write('{"asset": {"version": "2.0"}, "nodes": [')
nan = model(None); nan_blob = struct.pack('<3f', float('nan'), 0, 0) + blob[12:]
write_glb(os.path.join(bad, 'gltf_nan.glb'), nan, nan_blob)
