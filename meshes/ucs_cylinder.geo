// The uniaxial compression (UCS) specimen of Lin et al. (2021), 4.2.3: a cylinder of
// Transjurane sandstone 80 mm across and 160 mm tall, in unstructured tetrahedra of one
// size (the paper meshes it at 6 to 10 mm). Every interior face is cohesive (prm/ucs.prm:
// Cohesive interfaces = all), so the mesh needs no inner groups. ljcz meshes it through
// gmsh with Mesh/Element size as element_size; by hand:
//   gmsh -3 -format msh41 -setnumber element_size 0.02 ucs_cylinder.geo -o ucs_20mm.msh
// mesh_seed picks another mesh of the same size (gmsh's Mesh.RandomSeed; 1 is gmsh's
// default): benchmarks/ucs_mesh_study.py --seeds compares the peaks of such realisations.
//
// Physical groups: "bottom" (z = 0, on the held platen), "top" (z = 0.16, on the moving
// platen), "side" (the free mantle), "rock" (the volume). Units: m.

SetFactory("OpenCASCADE");
DefineConstant[ element_size = 0.008 ];  // cell size [m]
DefineConstant[ mesh_seed = 1 ];         // realisation of the mesh

R = 0.04;   // radius
H = 0.16;   // height
e = 1e-6;   // bounding-box slack

Cylinder(1) = {0, 0, 0, 0, 0, H, R};

Mesh.MeshSizeMin = element_size;
Mesh.MeshSizeMax = element_size;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Optimize = 1;
Mesh.RandomSeed = mesh_seed;

bottom() = Surface In BoundingBox{-R - e, -R - e, -e, R + e, R + e, e};
top() = Surface In BoundingBox{-R - e, -R - e, H - e, R + e, R + e, H + e};
side() = Surface{:};
side() -= {bottom(), top()};
Physical Surface("bottom") = bottom();
Physical Surface("top") = top();
Physical Surface("side") = side();
Physical Volume("rock") = {1};
