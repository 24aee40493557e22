# Imports donut's exports into Blender and checks what a user would get:
#   blender -b --factory-startup --python tools/interop/blender_import.py -- SPEC.json
# SPEC.json lists the files: [{"path": ..., "vertices": N, "volume": V,
# "uv": true, "material": true, "normal_map": true, "merge_seam": true,
# "uv_group": "name"}, ...].
# For each: the vertex count as written, 0 boundary and 0 non-manifold edges
# (glTF: after merging the seam's repeated vertices by distance, as
# "Merge by Distance" does), a UV layer and a material where written (and a
# Normal Map node fed by an image where the glTF has a normalTexture), and
# the signed volume within 1e-4 relative of the expected one; files of one
# uv_group must give their common vertices the same UVs. Prints one line per
# file (and per pair compared) and exits 1 on any failure.
import json
import sys

# Debian 12's Blender 3.4 glTF importer uses numpy.bool, which numpy 1.24
# removed; the importer works once the alias is back. It must be set before
# the importer is imported.
import numpy
if "bool" not in vars(numpy):  # (hasattr would warn)
    numpy.bool = bool

import bmesh
import bpy


def clear_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    for mesh in list(bpy.data.meshes):
        bpy.data.meshes.remove(mesh)
    for material in list(bpy.data.materials):
        bpy.data.materials.remove(material)


def import_file(path):
    ext = path.rsplit(".", 1)[-1].lower()
    if ext in ("glb", "gltf"):
        bpy.ops.import_scene.gltf(filepath=path)
    elif ext == "obj":
        bpy.ops.wm.obj_import(filepath=path)
    elif ext == "ply":
        bpy.ops.import_mesh.ply(filepath=path)
    elif ext == "stl":
        bpy.ops.import_mesh.stl(filepath=path)
    else:
        raise ValueError(f"{path}: no importer for .{ext}")
    meshes = [o for o in bpy.data.objects if o.type == "MESH"]
    if len(meshes) != 1:
        raise ValueError(f"{path}: {len(meshes)} mesh objects imported, expected 1")
    return meshes[0]


def has_normal_map(material):
    if material is None or not material.use_nodes:
        return False
    for node in material.node_tree.nodes:
        if node.type == "NORMAL_MAP":
            inputs = node.inputs["Color"].links
            return bool(inputs) and inputs[0].from_node.type == "TEX_IMAGE" and inputs[0].from_node.image is not None
    return False


# The UVs each vertex has in its faces, by vertex index: a vertex off the
# seam has one, a seam vertex (OBJ) more.
def vertex_uvs(mesh):
    uvs = {}
    layer = mesh.uv_layers.active.data
    for loop in mesh.loops:
        u, v = layer[loop.index].uv
        uvs.setdefault(loop.vertex_index, set()).add((round(u, 5), round(v, 5)))
    return uvs


# Files of one uv_group must give their common vertices (the first ones:
# glTF writes its seam repeats last) the same UVs in Blender, whatever the
# format's own convention (OBJ's t up, glTF's down).
def check_uv_groups():
    ok = True
    for group, files in uv_groups.items():
        (first, reference), others = files[0], files[1:]
        for path, uvs in others:
            shared = [i for i in reference if i in uvs and len(reference[i]) == 1 and len(uvs[i]) == 1]
            worst = max((max(abs(a - b) for a, b in zip(next(iter(reference[i])), next(iter(uvs[i])))) for i in shared),
                        default=float("inf"))
            good = len(shared) > len(reference) // 2 and worst <= 1e-4
            ok = ok and good
            print(f"blender: UVs of {path} and {first}: {len(shared)} vertices compared, worst difference {worst:.3g}"
                  + (": ok" if good else ": differ"), flush=True)
    return ok


uv_groups = {}


def check(spec):
    clear_scene()
    obj = import_file(spec["path"])
    mesh = obj.data
    problems = []
    found = {"vertices": len(mesh.vertices), "uv_layers": len(mesh.uv_layers), "materials": len(mesh.materials)}
    if found["vertices"] != spec["vertices"]:
        problems.append(f"{found['vertices']} vertices, {spec['vertices']} written")
    if spec.get("uv") and found["uv_layers"] < 1:
        problems.append("no UV layer")
    if spec.get("material") and found["materials"] < 1:
        problems.append("no material")
    if spec.get("normal_map") and not has_normal_map(mesh.materials[0] if mesh.materials else None):
        problems.append("no normal map image in the material")
    if spec.get("uv_group") and mesh.uv_layers:
        uv_groups.setdefault(spec["uv_group"], []).append((spec["path"], vertex_uvs(mesh)))
    bm = bmesh.new()
    bm.from_mesh(mesh)
    if spec.get("merge_seam"):
        before = len(bm.verts)
        bmesh.ops.remove_doubles(bm, verts=bm.verts, dist=1e-6)
        found["merged"] = before - len(bm.verts)
    found["boundary"] = sum(1 for e in bm.edges if e.is_boundary)
    found["non_manifold"] = sum(1 for e in bm.edges if not e.is_manifold)
    found["volume"] = bm.calc_volume(signed=True)
    bm.free()
    if found["boundary"]:
        problems.append(f"{found['boundary']} boundary edges")
    if found["non_manifold"]:
        problems.append(f"{found['non_manifold']} non-manifold edges")
    relative = abs(found["volume"] - spec["volume"]) / abs(spec["volume"])
    found["volume_error"] = relative
    if not relative <= 1e-4:
        problems.append(f"volume {found['volume']:.8g}, expected {spec['volume']:.8g} (relative error {relative:.3g})")
    print(f"blender {bpy.app.version_string}: {spec['path']}: {json.dumps(found)}"
          + (": " + "; ".join(problems) if problems else ": ok"), flush=True)
    return not problems


def main():
    specs = json.load(open(sys.argv[sys.argv.index("--") + 1]))
    results = [check(s) for s in specs]
    sys.exit(0 if all(results) and check_uv_groups() else 1)


main()
