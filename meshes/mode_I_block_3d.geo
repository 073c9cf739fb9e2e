// The Mode-I block in 3D (a 0.1 x 0.1 square prism 0.2 m tall), cut at mid-height by the
// cohesive surface "interface"; unstructured tetrahedra. ljcz meshes it through gmsh
// (Mesh/Element size sets element_size). mode_I_block_3d.msh, for the test, is
//   gmsh -3 -format msh41 mode_I_block_3d.geo     (element_size 0.05: 200 tetrahedra)
//
// Physical groups: "bottom" and "top" (the grips), "interface" (interior), "block".

SetFactory("OpenCASCADE");
DefineConstant[ element_size = 0.05 ];  // cell size [m]

width  = 0.1;
height = 0.2;
e      = 1e-6;  // bounding-box slack

Box(1) = {0, 0, 0, width, width, height / 2};
Box(2) = {0, 0, height / 2, width, width, height / 2};
// One shared surface at mid-height: the two halves are meshed conformingly across it.
BooleanFragments{ Volume{1, 2}; Delete; }{}

Mesh.MeshSizeMin = element_size;
Mesh.MeshSizeMax = element_size;

Physical Surface("bottom") = Surface In BoundingBox{-e, -e, -e, width + e, width + e, e};
Physical Surface("top") = Surface In BoundingBox{-e, -e, height - e, width + e, width + e, height + e};
Physical Surface("interface") = Surface In BoundingBox{-e, -e, height / 2 - e, width + e, width + e, height / 2 + e};
Physical Volume("block") = {1, 2};
