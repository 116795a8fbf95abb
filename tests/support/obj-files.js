// Small OBJ files for the parser's unit tests and the page's browser tests.

/** A cube from 0 to 2 of six quads wound outward, without normals. */
export const CUBE_OBJ = `# a cube without normals
v 0 0 0
v 2 0 0
v 2 2 0
v 0 2 0
v 0 0 2
v 2 0 2
v 2 2 2
v 0 2 2
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 3 4 8 7
f 2 3 7 6
f 1 5 8 4
`;

/** The same cube with a normal per face (v//vn), its faces indexed from the end (negative indices). */
export const CUBE_OBJ_WITH_NORMALS = `${CUBE_OBJ.split('\nf ')[0]}
vn 0 0 -1
vn 0 0 1
vn 0 -1 0
vn 0 1 0
vn 1 0 0
vn -1 0 0
f -8//-6 -5//-6 -6//-6 -7//-6
f -4//-5 -3//-5 -2//-5 -1//-5
f -8//-4 -7//-4 -3//-4 -4//-4
f -6//-3 -5//-3 -1//-3 -2//-3
f -7//-2 -6//-2 -2//-2 -3//-2
f -8//-1 -4//-1 -1//-1 -5//-1
`;
