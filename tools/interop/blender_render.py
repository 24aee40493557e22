# Renders an imported .glb the way a Blender user would see it, for
# docs/formats.md (not a test): the glTF's camera, a sun along the view (the
# headlight), donut's background, Cycles on the CPU.
#   blender -b --factory-startup --python tools/interop/blender_render.py -- FILE.glb OUT.png [WIDTHxHEIGHT]
import sys

# Debian 12's Blender 3.4 glTF importer uses numpy.bool, which numpy 1.24
# removed; set the alias before the importer is imported.
import numpy
if "bool" not in vars(numpy):  # (hasattr would warn)
    numpy.bool = bool

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
glb, out = args[0], args[1]
width, height = (int(v) for v in (args[2] if len(args) > 2 else "640x360").split("x"))

for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj, do_unlink=True)
bpy.ops.import_scene.gltf(filepath=glb)
scene = bpy.context.scene
camera = next(o for o in bpy.data.objects if o.type == "CAMERA")
scene.camera = camera
sun = bpy.data.objects.new("headlight", bpy.data.lights.new("headlight", type="SUN"))
sun.data.energy = 3.0
sun.matrix_world = camera.matrix_world  # a sun shines along its -Z, as the camera looks
scene.collection.objects.link(sun)
world = bpy.data.worlds.new("donut") if scene.world is None else scene.world
scene.world = world
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.0144, 0.0144, 0.0174, 1.0)  # sRGB 0.12, 0.14
world.node_tree.nodes["Background"].inputs["Strength"].default_value = 1.0
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 64
scene.cycles.use_denoising = False  # Debian builds Blender without OpenImageDenoise
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
