// Semi-circular bend (SCB) specimen, plane strain (Lin et al. 2021, 4.2.1, after Wei et al.).
// The paper's Table 2 (the geometry) is lost: this is the ISRM-suggested specimen
// (Kuruppu et al. 2014), assumed: radius 25 mm, a straight notch 10 mm long and 1 mm wide
// on the symmetry axis with a rounded tip, supports 20 mm either side of the axis, the
// load pin at the top. Units: m. The thickness (20 mm) is the prm's (Mesh/Thickness).
//
// Physical groups:
//   "band"           the cohesive region: every face between two of its cells may crack.
//                    band_cells cells either side of the symmetry axis, from the notch tip
//                    up to top_gap below the top: the crack is free to leave the axis.
//   "body"           the rest (bonded faces), with the region under the load pin: there a
//                    region of cohesive faces only, all closed and without shear stiffness
//                    at rest (the Lennard-Jones law), lets the pin sink in without resistance
//   "load_pin"       1 mm of the top arc where the load is applied
//   "support_left", "support_right"   1 mm of the bottom edge at x = -20 mm, +20 mm
//   "notch"          the notch faces (free)
//   "ligament"       the symmetry axis from the notch tip to the band's top, inside the band:
//                    the straight crack path (cohesive on these faces only, the rest bonded)
//
// The band is as many cells wide whatever the element size: the compliance its cohesive
// faces add (about one layer of faces per cell, each 1/k0 before the peak) is then the
// same on every mesh, and a mesh study refines the bulk.
//
//   gmsh -2 -format msh41 -setnumber element_size 0.001 scb.geo -o scb_coarse.msh

DefineConstant[ element_size = 0.0005 ];  // cell size in the band [m]
DefineConstant[ band_cells = 3 ];         // band half-width in cells [-]
DefineConstant[ top_gap = 0.003 ];        // band top below the top of the specimen [m]
DefineConstant[ body_factor = 6 ];        // cell size far from the band, in element sizes [-]

R  = 0.025;                      // radius
a  = 0.010;                      // notch length (to the tip)
w  = 0.0005;                     // notch half-width (tip radius)
s  = 0.020;                      // support distance from the axis
c  = 0.0005;                     // half-width of a support's and of the pin's contact
b  = band_cells * element_size;  // band half-width
h  = element_size;
yt = R - top_gap;
yp = Sqrt(R * R - c * c);

Point(1)  = {-R, 0, 0, body_factor * h};
Point(2)  = {-s - c, 0, 0, 2 * h};
Point(3)  = {-s + c, 0, 0, 2 * h};
Point(4)  = {-w, 0, 0, 2 * h};
Point(5)  = {-w, a - w, 0, h};
Point(6)  = {0, a - w, 0, h};
Point(7)  = {0, a, 0, h};
Point(8)  = {w, a - w, 0, h};
Point(9)  = {w, 0, 0, 2 * h};
Point(10) = {s - c, 0, 0, 2 * h};
Point(11) = {s + c, 0, 0, 2 * h};
Point(12) = {R, 0, 0, body_factor * h};
Point(13) = {c, yp, 0, h};
Point(14) = {0, R, 0, h};
Point(15) = {-c, yp, 0, h};
Point(16) = {-b, a - w, 0, h};
Point(17) = {b, a - w, 0, h};
Point(18) = {b, yt, 0, h};
Point(19) = {-b, yt, 0, h};
Point(20) = {0, 0, 0, h};
Point(21) = {0, yt, 0, h};

// Outline: bottom edge with the supports and the notch, then the arc with the pin.
Line(1)    = {1, 2};
Line(2)    = {2, 3};
Line(3)    = {3, 4};
Line(4)    = {4, 5};
Circle(5)  = {5, 6, 7};
Circle(6)  = {7, 6, 8};
Line(7)    = {8, 9};
Line(8)    = {9, 10};
Line(9)    = {10, 11};
Line(10)   = {11, 12};
Circle(11) = {12, 20, 13};
Circle(12) = {13, 20, 14};
Circle(13) = {14, 20, 15};
Circle(14) = {15, 20, 1};
// The band's edges inside the specimen.
Line(15) = {16, 5};
Line(16) = {8, 17};
Line(17) = {17, 18};
Line(18) = {18, 21};
Line(21) = {21, 19};
Line(19) = {19, 16};

// The symmetry axis above the notch tip, embedded in the band (the straight crack path).
Line(20) = {7, 21};

Curve Loop(1) = {15, 5, 6, 16, 17, 18, 21, 19};
Plane Surface(1) = {1};
Line{20} In Surface{1};
Curve Loop(2) = {1, 2, 3, 4, -15, -19, -21, -18, -17, -16, 7, 8, 9, 10, 11, 12, 13, 14};
Plane Surface(2) = {2};

Physical Surface("band") = {1};
Physical Surface("body") = {2};
Physical Curve("load_pin") = {12, 13};
Physical Curve("support_left") = {2};
Physical Curve("support_right") = {9};
Physical Curve("notch") = {4, 5, 6, 7};
Physical Curve("ligament") = {20};
