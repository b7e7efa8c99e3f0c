# Blender Line Art on a mesh file (scripts/lineart_bench.sh runs it): feature
# lines (silhouettes, creases, borders) seen from a perspective camera, baked
# to strokes for one frame; prints the seconds of import and of the Line Art
# calculation. Usage: blender -b -P lineart.py -- MESH.ply SIZE EYE TARGET FOV
import bpy, sys, time, math
argv = sys.argv[sys.argv.index("--") + 1:]
path, size = argv[0], int(argv[1])
eye = [float(v) for v in argv[2].split(",")]
target = [float(v) for v in argv[3].split(",")]
fov = float(argv[4])
bpy.ops.wm.read_factory_settings(use_empty=True)
t0 = time.time()
bpy.ops.import_mesh.ply(filepath=path)
t1 = time.time()
scene = bpy.context.scene
scene.frame_start = scene.frame_end = 1
scene.render.resolution_x = size
scene.render.resolution_y = size
cam_data = bpy.data.cameras.new("cam")
cam_data.angle = math.radians(fov)
cam = bpy.data.objects.new("cam", cam_data)
scene.collection.objects.link(cam)
cam.location = eye
import mathutils
d = mathutils.Vector(target) - mathutils.Vector(eye)
cam.rotation_euler = d.to_track_quat('-Z', 'Y').to_euler()
scene.camera = cam
bpy.ops.object.gpencil_add(type='LRT_SCENE')
gp = bpy.context.object
t2 = time.time()
bpy.ops.object.lineart_bake_strokes()
t3 = time.time()
strokes = sum(len(f.strokes) for l in gp.data.layers for f in l.frames)
print("lineart import_s=%.3f lineart_s=%.3f strokes=%d" % (t1 - t0, t3 - t2, strokes))
