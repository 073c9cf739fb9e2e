// A block 0.1 m wide and 0.2 m tall cut through its centre by a straight cohesive line
// inclined at `angle` degrees to the x axis, meshed with unstructured triangles. Pulled
// along y on rollers, the interface carries a uniform traction whose shear-to-normal
// ratio is tan(angle) (tests/scene_mesh.py).
//
//   gmsh -2 -format msh41 inclined_interface.geo
//
// Physical groups: "bottom", "top" (rollers), "corner" (the point (0, 0), held in x),
// "interface" (interior), "block".

DefineConstant[ element_size = 0.01 ];  // cell size [m]
DefineConstant[ angle = 30 ];           // inclination of the interface [degree]

width  = 0.1;
height = 0.2;
rise   = 0.5 * width * Tan(angle * Pi / 180);

Point(1) = {0, 0, 0, element_size};
Point(2) = {width, 0, 0, element_size};
Point(3) = {width, height / 2 + rise, 0, element_size};
Point(4) = {0, height / 2 - rise, 0, element_size};
Point(5) = {width, height, 0, element_size};
Point(6) = {0, height, 0, element_size};

Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Line(5) = {3, 5};
Line(6) = {5, 6};
Line(7) = {6, 4};

Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Curve Loop(2) = {-3, 5, 6, 7};
Plane Surface(2) = {2};

Physical Curve("bottom") = {1};
Physical Curve("top") = {6};
Physical Curve("interface") = {3};
Physical Point("corner") = {1};
Physical Surface("block") = {1, 2};
