// The paper's Mode-I block (Lin et al. 2021, 4.2.1): 0.1 m wide, 0.2 m tall, plane strain,
// cut at mid-height by the cohesive line "interface". Two halves share that line, so it
// is a line of the mesh whatever the cells.
//
//   gmsh -2 -format msh41 mode_I_block.geo                      10 x 20 quadrilaterals, the
//                                                                built-in scene's cells
//   gmsh -2 -format msh41 -setnumber triangles 1 mode_I_block.geo -o mode_I_block_triangles.msh
//                                                                unstructured triangles
//
// Physical groups: "bottom" and "top" (the grips), "interface" (interior), "block".

DefineConstant[ element_size = 0.01 ];  // cell size [m]
DefineConstant[ triangles = 0 ];        // 1: unstructured triangles instead of quadrilaterals

width  = 0.1;
height = 0.2;

Point(1) = {0, 0, 0, element_size};
Point(2) = {width, 0, 0, element_size};
Point(3) = {width, height / 2, 0, element_size};
Point(4) = {0, height / 2, 0, element_size};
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

If (!triangles)
  cells_x = Round(width / element_size);
  cells_y = Round(height / 2 / element_size);
  Transfinite Curve{1, 3, 6} = cells_x + 1;
  Transfinite Curve{2, 4, 5, 7} = cells_y + 1;
  Transfinite Surface{1, 2};
  Recombine Surface{1, 2};
EndIf

Physical Curve("bottom") = {1};
Physical Curve("top") = {6};
Physical Curve("interface") = {3};
Physical Surface("block") = {1, 2};
