## The panels beside the picture (src/ui/panels.js): the matrices, the matrix stack's operations and the
## normal-error view's legend; and the hidden headers of every matrix table (src/ui/dom.js).

# Read by screen readers at each cell of a matrix ("row 2, column 3")
panels-matrix-row = row { $row }
panels-matrix-column = column { $column }
panels-object = object
    .aria-label = object whose matrices are shown
panels-not-finite = MV is not finite: there is nothing to decompose.
# The tables' names, read by screen readers
panels-label-model-view = model-view matrix
panels-label-inverse = inverse of M
panels-label-normal-matrix = normal matrix
panels-label-factors = R1 times S inverse times R2
# $M: the symbol M
panels-upper-left = { $M } = upper-left 3×3
# $det: det M; $condition: the condition number (a number or ∞)
panels-det-condition = det M = { $det }, condition number κ = σ_max/σ_min = { $condition }
# $S: the scale factors, e.g. diag(1.000, 2.000, 0.500)
panels-factors-sliders = M = R1 · S · R2 as the page built it from the sliders: R1 = V·R, the camera's turn V times the rotate sliders R = Rx·Ry·Rz; S = { $S }, the scale sliders (signs as set); R2 = R₂, the preRotate sliders (Rx·Ry·Rz). The translation T does not enter M.
panels-factors-svd = M = R1 · S · R2 by the singular value decomposition: here M is a longer product (the stack's own scales and turns), not one R·S·R₂ of the sliders.
# $S: the scale factors, e.g. diag(1.000, 2.000, 0.500)
panels-factors-svd-order = Its factors are ordered and signed to follow the object's own axes (R2 as close to the identity as the decomposition allows): S = { $S }.
panels-derivation-head = N from the factors, with the inverse in the right order:
panels-derivation-inverse = M⁻¹ = R2⁻¹ · S⁻¹ · R1⁻¹ = R2ᵀ · S⁻¹ · R1ᵀ (the inverse of a product takes the factors in reverse order; a rotation's inverse is its transpose)
panels-derivation-transpose = N = (M⁻¹)ᵀ = (R1ᵀ)ᵀ · (S⁻¹)ᵀ · (R2ᵀ)ᵀ = R1 · S⁻¹ · R2 (the transpose reverses the order again; S⁻¹ is diagonal, its own transpose)
panels-derivation-slide = The lecture's slide writes M⁻¹ = R1⁻¹S⁻¹R2⁻¹: the order is R2⁻¹S⁻¹R1⁻¹. Its final N = R1S⁻¹R2 is right.
# $inverse: S⁻¹, e.g. diag(1.000, 0.500, 2.000)
panels-derivation-factors = N = R1 · S⁻¹ · R2 with S⁻¹ = { $inverse }: the same rotations, the scale inverted, and the same N as (M⁻¹)ᵀ above:
panels-singular = M is singular (det M = 0): M⁻¹ and S⁻¹ do not exist, so N = (M⁻¹)ᵀ cannot be formed.
# $cofactor: cof(S), e.g. diag(0.000, 0.000, 2.000); $column: 1, 2 or 3, the column of R1 every normal is sent to, or 0: no single column
panels-singular-cofactor = The page uses N = sign(det M)·cof(M), the cofactor matrix (columns b×c, c×a, a×b of M = [a b c]): wherever M is invertible it is (M⁻¹)ᵀ·det M, a multiple that normalize() removes. Here cof(M) = R1·cof(S)·R2 with cof(S) = diag(s_y·s_z, s_z·s_x, s_x·s_y) = { $cofactor }: it sends every normal of the surface to { $column ->
        [1] a multiple of R1's first column
        [2] a multiple of R1's second column
        [3] a multiple of R1's third column
       *[other] nearly one direction
    }, the flattened surface's one normal, which lights it.
panels-singular-degenerate = M squashes the object to a line or a point, which covers no pixels: cof(M) is zero as well, so the page uploads the identity as N.
panels-singular-uploaded = N = sign(det M)·cof(M), as uploaded (largest entry 1)
panels-singular-identity = N, as uploaded (the identity)
panels-note-similarity = A similarity (rotation, translation, uniform scale): N equals M up to a scale factor, so after normalizing, the naive M gives the same normals. The page takes this fast path.
panels-note-mirrored = M mirrors space (det M < 0): the page keeps the sign of det M in N so normals point outward, and swaps the front-face winding.
panels-note-naive = The lighting now uses M instead of N: wrong wherever the scale is not uniform.
panels-note-object = The lighting now uses the object-space normals untransformed: they ignore every rotation and scale.

panels-stack-hint = Each operation, indented by the stack depth, with the matrix it leaves on top of the stack (the MV a draw uses):
# $depth: how deep in the matrix stack the operation is (1, 2, …)
panels-stack-depth = depth { $depth }
# The table's name for screen readers; $operation: the operation as code, e.g. scale(1.5, 1, 1)
panels-stack-matrix = matrix after { $operation }

panels-legend = Each pixel shows the angle between the normal the lighting used and the correct one, N·n:
# $max: the ramp's end in degrees (90)
panels-legend-ramp = colour ramp from 0° to { $max }°
panels-degrees = { $degrees }°

# An object of the scene: $name is object, or base and arm in the arm scene
panels-object-name = { $name ->
    [base] base
    [arm] arm
   *[object] object
}
