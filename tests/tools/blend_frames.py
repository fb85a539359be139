"""In an animated `planet.blend`: prints `LP_RANGE start end fps`, then for frames 1 to 4
`LP_FRAME f` and the frames' objects that show (tests/suite/animation.rs).

    blender -b planet.blend --python blend_frames.py
"""

import bpy

s = bpy.context.scene
print("LP_RANGE", s.frame_start, s.frame_end, s.render.fps)
for f in range(1, 5):
    s.frame_set(f)
    vis = sorted(o.name for o in s.objects if "_" in o.name and o.matrix_world.to_scale().x > 0.5)
    print("LP_FRAME", f, " ".join(vis))
