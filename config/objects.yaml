# humanoid_skills: the graspable objects (docs/method.md §1). src/tools/generate_urdf writes
# urdf/objects/<name>.urdf (and urdf/meshes/<name>.stl for meshes) from this file; the feature
# library reads it again for the exact shape (analytic SDFs).
# Units: m, kg/m^3. Sizes keep every object about 0.12 m across (docs/method.md §1), except cube_small,
# the 0.06 m cube of the one-hand preset grasp_hand_quick (docs/training.md says why).
density: 300.0            # kg/m^3 (light wood); the object mass follows from its volume
objects:
  cube:        {shape: box, size: [0.12, 0.12, 0.12]}          # training object
  cube_small:  {shape: box, size: [0.06, 0.06, 0.06]}          # one-hand training object (grasp_hand_quick)
  sphere:      {shape: sphere, radius: 0.06}
  cuboid:      {shape: box, size: [0.16, 0.08, 0.12]}
  cylinder:    {shape: cylinder, radius: 0.06, length: 0.12}   # axis along z
  tetrahedron: {shape: tetrahedron, edge: 0.14}                # convex hull in ODE
  octahedron:  {shape: octahedron, edge: 0.10}
  icosahedron: {shape: icosahedron, edge: 0.065}
  # The torus's centre is not inside it (docs/method.md §4 encapsulation rule). ODE collides it as a ring of
  # capsules; the features use its exact analytic SDF. Axis of symmetry along z.
  torus:       {shape: torus, major_radius: 0.045, minor_radius: 0.02, collision_capsules: 16}
