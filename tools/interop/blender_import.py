# Imports donut's exports into Blender and checks what a user would get:
#   blender -b --factory-startup --python tools/interop/blender_import.py -- SPEC.json
# SPEC.json lists the files: [{"path": ..., "vertices": N, "volume": V,
# "uv": true, "material": true, "merge_seam": true, "uv_group": "name",
# "normal_map": false or {"width": W, "height": H, "mean": [r, g, b]}}, ...]
# (the normal map as the test read it from the exported PNG: its size and
# its mean 8-bit value per channel).
# For each: the vertex count as written, 0 boundary and 0 non-manifold edges
# unless the spec expects boundary loops (below), after merging the glTF's
# seam vertices by distance where "merge_seam" (as "Merge by Distance" does),
# a UV layer and a material where written, and
# the signed volume within 1e-4 relative of the expected one; files of one
# uv_group must give their common vertices the same UVs.
# Where a UV layer is written, its coordinates must be finite and lie in
# [0, 1] x [0, 1] (within 1e-6), covering it: the minimum 0 and the maximum
# 1 on both axes (donut's texture wraps the donut once each way, the seam's
# vertices carrying 1). Where the glTF has a normalTexture: a tangent-space
# Normal Map node feeding the Principled BSDF's Normal, its Color linked
# from an Image Texture node whose image is loaded: its size the exported
# normal map's, all its W x H pixels there, and their mean per channel that
# of the PNG within 0.05 (of 255). Prints one line per file (and per pair
# compared) and exits 1 on any failure.
# Open surfaces (issue 36: tube, sheet, crease) and creased ones are judged
# by what a CAD user checks, with optional spec fields:
# "boundary_loops": how many boundary edge loops (default 0: closed), each a
# simple cycle (every boundary vertex on exactly 2 boundary edges), with
# "loop_edges" the sorted edge counts expected; "merged": how many vertices
# Merge by Distance must remove (the glTF seam, a crease's copies), no more;
# "volume": null where there is no inside (then not measured); "front":
# {"direction": [x, y, z]} or {"from_axis": "z"}: every face's normal has a
# positive dot product with it (or with its centre's offset from that axis);
# "uv_affine": [{"uv": k, "coord": c, "a": a, "b": b}, ...]: at every face
# corner UV component k is a + b * (the vertex's coordinate c) within 1e-4
# (a parametrization known in closed form, e.g. the sheet's knot domain);
# "dump_boundary": a file to write the loops' vertex positions to, as
# [[[x, y, z], ...], ...] in loop order, for the test to judge. Edges with two
# faces must join them with the same winding (Blender's is_contiguous).
# DONUT_BLENDER_FAULT=a,b (for the tests' mutation checks) damages what was
# imported before it is checked, so the checks must fail: "unlink-normal-image"
# removes the link into the Normal Map's Color, "blank-normal-image" binds a
# new black image of the right size instead, "small-normal-image" scales the
# image to half its size (its mean kept), "missing-normal-image" points
# the image at a file that is not there (nothing loaded), "uv-out-of-range"
# moves one UV by +1.5 in u, "uv-nan" makes one UV NaN, "open-face" deletes
# one face (a hole: one more boundary loop), "flip-face" reverses one face's
# winding.
import json
import math
import os
import sys

# Debian 12's Blender 3.4 glTF importer uses numpy.bool, which numpy 1.24
# removed; the importer works once the alias is back. It must be set before
# the importer is imported.
import numpy
if "bool" not in vars(numpy):  # (hasattr would warn)
    numpy.bool = bool

import bmesh
import bpy
import mathutils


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


def normal_map_problems(material, expected):
    """What is wrong with the material's normal map; [] when nothing is."""
    if material is None or not material.use_nodes:
        return ["no node material"]
    nodes = [n for n in material.node_tree.nodes if n.type == "NORMAL_MAP"]
    if len(nodes) != 1:
        return [f"{len(nodes)} Normal Map nodes, expected 1"]
    node = nodes[0]
    problems = []
    if node.space != "TANGENT":
        problems.append(f"the Normal Map node is in {node.space} space, not TANGENT")
    if not any(link.to_node.type == "BSDF_PRINCIPLED" and link.to_socket.name == "Normal"
               for link in node.outputs["Normal"].links):
        problems.append("the Normal Map node does not feed the Principled BSDF's Normal")
    links = node.inputs["Color"].links
    if not links or links[0].from_node.type != "TEX_IMAGE":
        return problems + ["the Normal Map node's Color is not linked from an Image Texture node"]
    image = links[0].from_node.image
    if image is None:
        return problems + ["the Normal Map's Image Texture node has no image"]
    width, height = image.size
    pixels = numpy.empty(len(image.pixels), numpy.float32)  # floats in [0, 1], all channels
    image.pixels.foreach_get(pixels)
    if pixels.size == 0 or image.channels < 3 or pixels.size != width * height * image.channels:
        return problems + [f"the normal map image {image.name!r} is not loaded ({width} x {height}, "
                           f"{image.channels} channels, {pixels.size} pixel values)"]
    if (width, height) != (expected["width"], expected["height"]):
        problems.append(f"the normal map image {image.name!r} is {width} x {height}, "
                        f"the exported one {expected['width']} x {expected['height']}")
    mean = pixels.reshape(-1, image.channels)[:, :3].astype(numpy.float64).mean(axis=0) * 255.0
    worst = max(abs(a - b) for a, b in zip(mean, expected["mean"]))
    if not worst <= 0.05:
        problems.append(f"the normal map image's mean is {[round(float(m), 3) for m in mean]}, "
                        f"the exported PNG's {[round(m, 3) for m in expected['mean']]}")
    return problems


# The UV layer's coordinates: finite, in [0, 1] x [0, 1], reaching 0 and 1
# on both axes. Returns (problems, the range found).
def uv_problems(mesh):
    layer = mesh.uv_layers.active.data
    uv = numpy.empty(len(layer) * 2, numpy.float64)
    layer.foreach_get("uv", uv)
    uv = uv.reshape(-1, 2)
    if uv.size == 0:
        return ["an empty UV layer"], None
    if not numpy.isfinite(uv).all():
        return [f"{int((~numpy.isfinite(uv)).any(axis=1).sum())} UVs not finite"], None
    low, high = uv.min(axis=0), uv.max(axis=0)
    found = [[round(float(v), 7) for v in low], [round(float(v), 7) for v in high]]
    problems = []
    outside = int(((uv < -1e-6) | (uv > 1 + 1e-6)).any(axis=1).sum())
    if outside:
        problems.append(f"{outside} UVs outside [0, 1] x [0, 1] (they span {found})")
    elif not (numpy.abs(low) <= 1e-6).all() or not (numpy.abs(high - 1) <= 1e-6).all():
        problems.append(f"the UVs span {found}, not all of [0, 1] x [0, 1]")
    return problems, found


def inject_faults(mesh):
    material = mesh.materials[0] if mesh.materials else None
    normal = None
    if material is not None and material.use_nodes:
        normal = next((n for n in material.node_tree.nodes if n.type == "NORMAL_MAP"), None)
    image_node = normal.inputs["Color"].links[0].from_node if normal is not None and normal.inputs["Color"].links else None
    if "unlink-normal-image" in faults and normal is not None:
        for link in list(normal.inputs["Color"].links):
            material.node_tree.links.remove(link)
    if "blank-normal-image" in faults and image_node is not None:
        image_node.image = bpy.data.images.new("blank", image_node.image.size[0], image_node.image.size[1])
    if "small-normal-image" in faults and image_node is not None:
        image_node.image.scale(image_node.image.size[0] // 2, image_node.image.size[1] // 2)
    if "missing-normal-image" in faults and image_node is not None:
        image_node.image = bpy.data.images.new("missing", 4, 4)
        image_node.image.source = "FILE"
        image_node.image.filepath = "/nonexistent/donut_normal.png"
        image_node.image.reload()
    if mesh.uv_layers and ("uv-out-of-range" in faults or "uv-nan" in faults):
        uv = mesh.uv_layers.active.data[len(mesh.uv_layers.active.data) // 2].uv
        uv[0] = uv[0] + 1.5 if "uv-out-of-range" in faults else math.nan


faults = set(filter(None, os.environ.get("DONUT_BLENDER_FAULT", "").split(",")))


def inject_topology_faults(bm):
    bm.faces.ensure_lookup_table()
    inside = [f for f in bm.faces if not any(e.is_boundary for v in f.verts for e in v.link_edges)]
    middle = inside[len(inside) // 2]  # a face clear of the boundary: a hole of its own
    if "open-face" in faults:
        bmesh.ops.delete(bm, geom=[middle], context="FACES_ONLY")
    elif "flip-face" in faults:
        bmesh.ops.reverse_faces(bm, faces=[middle])


# The boundary edges as loops of vertices (each a list of BMVerts in order),
# or a problem when they are not simple cycles.
def boundary_loops(bm):
    edges = [e for e in bm.edges if e.is_boundary]
    around = {}
    for e in edges:
        for v in e.verts:
            around.setdefault(v.index, []).append(e)
    pinched = sum(1 for es in around.values() if len(es) != 2)
    if pinched:
        return None, f"{pinched} boundary vertices not on exactly 2 boundary edges"
    seen, loops = set(), []
    for start in edges:
        if start.index in seen:
            continue
        loop, edge, vertex = [], start, start.verts[0]
        while edge.index not in seen:
            seen.add(edge.index)
            loop.append(vertex)
            vertex = edge.other_vert(vertex)
            edge = next(e for e in around[vertex.index] if e is not edge)
        loops.append(loop)
    return loops, None


# Faces whose normal does not point to the spec's front.
def faces_not_in_front(bm, front):
    wrong = 0
    for f in bm.faces:
        if "direction" in front:
            toward = mathutils.Vector(front["direction"])
        else:
            axis = "xyz".index(front["from_axis"])
            toward = f.calc_center_median().copy()
            toward[axis] = 0.0
        wrong += f.normal.dot(toward) <= 0.0
    return wrong


# The face corners whose UV is not the spec's affine function of the position.
def uv_affine_problems(bm, rules):
    layer = bm.loops.layers.uv.active
    worst = 0.0
    for f in bm.faces:
        for corner in f.loops:
            for r in rules:
                expected = r["a"] + r["b"] * corner.vert.co[r["coord"]]
                worst = max(worst, abs(corner[layer].uv[r["uv"]] - expected))
    return worst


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


# Boundary loops as the spec expects, no non-manifold edge, one winding.
def topology_problems(bm, spec, found):
    problems = []
    found["boundary"] = sum(1 for e in bm.edges if e.is_boundary)
    found["non_manifold"] = sum(1 for e in bm.edges if not e.is_manifold and not e.is_boundary)
    found["inconsistent_winding"] = sum(1 for e in bm.edges if e.is_manifold and not e.is_contiguous)
    loops, pinched = boundary_loops(bm)
    if pinched:
        problems.append(pinched)
        loops = []
    found["loop_edges"] = sorted(len(loop) for loop in loops)
    if len(loops) != spec.get("boundary_loops", 0):
        problems.append(f"{len(loops)} boundary loops ({found['boundary']} boundary edges), "
                        f"expected {spec.get('boundary_loops', 0)}")
    elif "loop_edges" in spec and found["loop_edges"] != spec["loop_edges"]:
        problems.append(f"boundary loops of {found['loop_edges']} edges, expected {spec['loop_edges']}")
    if found["non_manifold"]:
        problems.append(f"{found['non_manifold']} non-manifold edges")
    if found["inconsistent_winding"]:
        problems.append(f"{found['inconsistent_winding']} edges between faces of opposite winding")
    if spec.get("dump_boundary"):
        with open(spec["dump_boundary"], "w") as out:
            json.dump([[list(v.co) for v in loop] for loop in loops], out)
    return problems


def check(spec):
    clear_scene()
    obj = import_file(spec["path"])
    mesh = obj.data
    problems = []
    inject_faults(mesh)
    found = {"vertices": len(mesh.vertices), "uv_layers": len(mesh.uv_layers), "materials": len(mesh.materials)}
    if found["vertices"] != spec["vertices"]:
        problems.append(f"{found['vertices']} vertices, {spec['vertices']} written")
    if spec.get("uv") and found["uv_layers"] < 1:
        problems.append("no UV layer")
    if spec.get("material") and found["materials"] < 1:
        problems.append("no material")
    if spec.get("uv") and mesh.uv_layers:
        uv, found["uv_range"] = uv_problems(mesh)
        problems += uv
    if spec.get("normal_map"):
        normal = normal_map_problems(mesh.materials[0] if mesh.materials else None, spec["normal_map"])
        found["normal_map"] = "bound and loaded" if not normal else "wrong"
        problems += normal
    if spec.get("uv_group") and mesh.uv_layers:
        uv_groups.setdefault(spec["uv_group"], []).append((spec["path"], vertex_uvs(mesh)))
    bm = bmesh.new()
    bm.from_mesh(mesh)
    inject_topology_faults(bm)
    if spec.get("merge_seam"):
        before = len(bm.verts)
        bmesh.ops.remove_doubles(bm, verts=bm.verts, dist=1e-6)
        found["merged"] = before - len(bm.verts)
        if "merged" in spec and found["merged"] != spec["merged"]:
            problems.append(f"Merge by Distance removed {found['merged']} vertices, expected {spec['merged']}")
    bm.verts.index_update()
    bm.edges.index_update()
    problems += topology_problems(bm, spec, found)
    if "front" in spec:
        found["faces_not_in_front"] = faces_not_in_front(bm, spec["front"])
        if found["faces_not_in_front"]:
            problems.append(f"{found['faces_not_in_front']} faces face away from {spec['front']}")
    if "uv_affine" in spec and bm.loops.layers.uv.active is not None:
        found["uv_affine_worst"] = uv_affine_problems(bm, spec["uv_affine"])
        if not found["uv_affine_worst"] <= 1e-4:
            problems.append(f"UVs off {spec['uv_affine']} by up to {found['uv_affine_worst']:.3g}")
    if spec["volume"] is not None:
        found["volume"] = bm.calc_volume(signed=True)
        relative = abs(found["volume"] - spec["volume"]) / abs(spec["volume"])
        found["volume_error"] = relative
        if not relative <= 1e-4:
            problems.append(f"volume {found['volume']:.8g}, expected {spec['volume']:.8g} (relative error {relative:.3g})")
    bm.free()
    print(f"blender {bpy.app.version_string}: {spec['path']}: {json.dumps(found)}"
          + (f" (faults injected: {', '.join(sorted(faults))})" if faults else "")
          + (": " + "; ".join(problems) if problems else ": ok"), flush=True)
    return not problems


def main():
    specs = json.load(open(sys.argv[sys.argv.index("--") + 1]))
    results = [check(s) for s in specs]
    sys.exit(0 if all(results) and check_uv_groups() else 1)


main()
