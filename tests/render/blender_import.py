"""Run by Blender (blender -b --factory-startup --python THIS -- FILE.glb [--animated] LINK...): imports a .glb
written by `robosandbox gltf` with Blender's own glTF importer and checks that every link named on the command
line is an object of the scene, that the robot's meshes came in and, with --animated, that the file's animation
became actions with keyframes. Prints one JSON line; exits 1 when anything is missing."""
import json
import sys

import bpy
import numpy

# Debian 12's Blender 3.4 glTF importer still writes numpy.bool, an alias numpy 1.24 removed: give it back
if not hasattr(numpy, "bool"):
    numpy.bool = bool

args = sys.argv[sys.argv.index("--") + 1:]
path, animated = args[0], "--animated" in args
links = [a for a in args[1:] if a != "--animated"]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
names = {o.name for o in bpy.data.objects}
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
actions = [a for a in bpy.data.actions if any(len(c.keyframe_points) > 1 for c in a.fcurves)]
report = {"objects": len(names), "meshes": len(meshes), "actions": len(actions),
          "missing": sorted(set(links) - names)}
print("blender_import: " + json.dumps(report))
sys.exit(1 if report["missing"] or not meshes or (animated and not actions) else 0)
