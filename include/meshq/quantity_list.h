#pragma once
// The one list of meshq's quantities. Every cached quantity of the geometry classes is one row here,
// and everything that names quantities is generated from these rows: the declarations in the
// interface headers (members, require/unrequire, cache nodes), the `meshq` command's registry
// (`meshq list`, `compute`, `render`, the surface report) and the quantity reference in
// docs/QUANTITIES.md. Adding a quantity is one row plus its compute function and kernel.
//
// A row is  X(Kind, Type, name, Name, Group, Domain, "definition")  where
//   Kind        Cached: GC_DECLARE_QUANTITY — the member, requireName(), unrequireName(), a cache node
//                 and a virtual computeName();
//               Abstract: the same with computeName() pure virtual (each realization provides it);
//               DECOperators / PolygonDECOperators: a plain member filled by that group's require
//                 (requireDECOperators(), requirePolygonDECOperators()).
//   Type        the member's type, one token or an alias without commas;
//   name, Name  the member name and its capitalised form (requireName);
//   Group       the section of the quantity reference it belongs to (MESHQ_QUANTITY_GROUPS);
//   Domain      Any: every face degree on VertexPositionGeometry; Triangles: throws std::runtime_error
//                 naming the quantity and the first non-triangular face otherwise. On EdgeLengthGeometry
//                 everything computed from lengths needs triangles;
//   definition  one line: the formula and its convention (ASCII or UTF-8).
// Notation: p_v positions, ℓ_e edge lengths, A_f face areas, A*_v vertex dual areas, θ_c corner
// angles, w cotan weights, β_e dihedral angles, n_f / N_v unit face / vertex normals; curvatures are
// integrated unless the row says pointwise; Vector2 values are complex numbers x + iy.
//
// The lists are per interface, in declaration order (which is also the order in which
// refreshQuantities() recomputes); MESHQ_QUANTITIES lists them all, base first.

// ---- The sections of the quantity reference, in order: G(Group, "title").
#define MESHQ_QUANTITY_GROUPS(G)                                                                                       \
  G(Indices, "Indices")                                                                                                \
  G(Lengths, "Lengths, areas, angles")                                                                                 \
  G(Curvature, "Curvature")                                                                                            \
  G(Tangent, "Tangent spaces and transport")                                                                           \
  G(Operators, "Operators")                                                                                            \
  G(DEC, "DEC operators")                                                                                              \
  G(Extrinsic, "Extrinsic")                                                                                            \
  G(Embedded, "Embedded")                                                                                              \
  G(Polygon, "Polygon mesh operators")                                                                                 \
  G(PolygonDEC, "Polygon DEC operators")

// ---- BaseGeometryInterface: dense numberings, equal to the mesh's get*Indices(); sparse operators
// number their rows and columns by them.
#define MESHQ_BASE_QUANTITIES(X)                                                                                       \
  X(Cached, VertexData<size_t>, vertexIndices, VertexIndices, Indices, Any, "dense 0-based vertex numbering")          \
  X(Cached, VertexData<size_t>, interiorVertexIndices, InteriorVertexIndices, Indices, Any,                            \
    "dense numbering of the interior vertices; INVALID_IND (NaN in exports) on boundary vertices")                     \
  X(Cached, HalfedgeData<size_t>, halfedgeIndices, HalfedgeIndices, Indices, Any, "dense 0-based halfedge numbering")  \
  X(Cached, CornerData<size_t>, cornerIndices, CornerIndices, Indices, Any, "dense 0-based corner numbering")          \
  X(Cached, EdgeData<size_t>, edgeIndices, EdgeIndices, Indices, Any, "dense 0-based edge numbering")                  \
  X(Cached, FaceData<size_t>, faceIndices, FaceIndices, Indices, Any, "dense 0-based face numbering")                  \
  X(Cached, BoundaryLoopData<size_t>, boundaryLoopIndices, BoundaryLoopIndices, Indices, Any,                          \
    "dense 0-based boundary loop numbering (general meshes have no boundary loops)")

// ---- IntrinsicGeometryInterface: everything computable from edge lengths alone.
#define MESHQ_INTRINSIC_QUANTITIES(X)                                                                                  \
  X(Abstract, EdgeData<double>, edgeLengths, EdgeLengths, Lengths, Any,                                                \
    "ℓ_e = |p_tip − p_tail| of e.halfedge() (embedded), or the input lengths")                                         \
  X(Cached, FaceData<double>, faceAreas, FaceAreas, Lengths, Any,                                                      \
    "A_f: ½|Σ p_i × p_{i+1}| for any polygon (embedded); Heron's formula from lengths (triangles)")                    \
  X(Cached, VertexData<double>, vertexDualAreas, VertexDualAreas, Lengths, Any,                                        \
    "A*_v = Σ_{f ∋ v} A_f / 3, one third of each incident face")                                                       \
  X(Cached, CornerData<double>, cornerAngles, CornerAngles, Lengths, Any,                                              \
    "θ_c ∈ [0, π] between the corner's two sides (embedded: any polygon; from lengths: law of cosines)")               \
  X(Cached, VertexData<double>, vertexAngleSums, VertexAngleSums, Lengths, Any, "Θ_v = Σ θ_c over v's corners")        \
  X(Cached, CornerData<double>, cornerScaledAngles, CornerScaledAngles, Lengths, Any,                                  \
    "θ_c · 2π/Θ_v at interior vertices, θ_c · π/Θ_v at boundary vertices")                                             \
  X(Cached, HalfedgeData<double>, halfedgeCotanWeights, HalfedgeCotanWeights, Lengths, Triangles,                      \
    "w_h = ½ cot of the angle opposite h; 0 on exterior halfedges")                                                    \
  X(Cached, EdgeData<double>, edgeCotanWeights, EdgeCotanWeights, Lengths, Triangles,                                  \
    "w_e = Σ w_h over the edge's interior halfedges")                                                                  \
  X(Cached, double, shapeLengthScale, ShapeLengthScale, Lengths, Any, "√(Σ A_f); −1 until computed")                   \
  X(Cached, double, meshLengthScale, MeshLengthScale, Lengths, Any, "mean edge length; −1 until computed")             \
  X(Cached, VertexData<double>, vertexGaussianCurvatures, VertexGaussianCurvatures, Curvature, Any,                    \
    "integrated K_v = 2π − Θ_v (angle defect) at interior vertices, 0 at boundary vertices")                           \
  X(Cached, FaceData<double>, faceGaussianCurvatures, FaceGaussianCurvatures, Curvature, Triangles,                    \
    "integrated K_f = −π + Σ of the face's scaled angles")                                                             \
  X(Cached, HalfedgeData<Vector2>, halfedgeVectorsInFace, HalfedgeVectorsInFace, Tangent, Triangles,                   \
    "each halfedge in its face's frame: x along f.halfedge(), y 90° counter-clockwise; NaN on exterior halfedges")     \
  X(Cached, HalfedgeData<Vector2>, transportVectorsAcrossHalfedge, TransportVectorsAcrossHalfedge, Tangent, Triangles, \
    "unit rotation taking h.face()'s frame to h.twin().face()'s; NaN on boundary edges")                               \
  X(Cached, HalfedgeData<Vector2>, halfedgeVectorsInVertex, HalfedgeVectorsInVertex, Tangent, Any,                     \
    "each outgoing halfedge in its tail's polar frame: angle in scaled angles from v.halfedge(), length ℓ_e")          \
  X(Cached, HalfedgeData<Vector2>, transportVectorsAlongHalfedge, TransportVectorsAlongHalfedge, Tangent, Any,         \
    "unit rotation taking h.vertex()'s frame to h.twin().vertex()'s")                                                  \
  X(Cached, RealSparse, cotanLaplacian, CotanLaplacian, Operators, Triangles,                                          \
    "V×V, L_ii = Σ w_e, L_ij = −w_e: positive semidefinite, rows sum to 0")                                            \
  X(Cached, RealSparse, vertexLumpedMassMatrix, VertexLumpedMassMatrix, Operators, Any, "V×V diag(A*_v)")              \
  X(Cached, RealSparse, vertexGalerkinMassMatrix, VertexGalerkinMassMatrix, Operators, Triangles,                      \
    "V×V P1 mass: A/6 on the diagonal and A/12 off it, per triangle")                                                  \
  X(Cached, ComplexSparse, vertexConnectionLaplacian, VertexConnectionLaplacian, Operators, Triangles,                 \
    "V×V Hermitian, (Lx)_i = Σ_j w_ij (x_i − r_ji x_j) on vertex tangent vectors")                                     \
  X(Cached, RealSparse, faceGalerkinMassMatrix, FaceGalerkinMassMatrix, Operators, Any, "F×F diag(A_f)")               \
  X(Cached, ComplexSparse, faceConnectionLaplacian, FaceConnectionLaplacian, Operators, Triangles,                     \
    "F×F Hermitian on face tangent vectors, unit weights across interior sides")                                       \
  X(Cached, RealSparse, crouzeixRaviartLaplacian, CrouzeixRaviartLaplacian, Operators, Triangles,                      \
    "E×E stiffness of the Crouzeix–Raviart (edge-midpoint) elements")                                                  \
  X(Cached, RealSparse, crouzeixRaviartMassMatrix, CrouzeixRaviartMassMatrix, Operators, Any,                          \
    "E×E diagonal, one third of the area of each face at the edge")                                                    \
  X(Cached, ComplexSparse, crouzeixRaviartConnectionLaplacian, CrouzeixRaviartConnectionLaplacian, Operators,          \
    Triangles, "E×E Hermitian Crouzeix–Raviart Laplacian on edge tangent vectors (frames along e.halfedge())")         \
  X(DECOperators, RealSparse, hodge0, Hodge0, DEC, Triangles, "V×V diagonal Hodge star on 0-forms, diag(A*_v)")        \
  X(DECOperators, RealSparse, hodge0Inverse, Hodge0Inverse, DEC, Triangles, "V×V inverse of hodge0")                   \
  X(DECOperators, RealSparse, hodge1, Hodge1, DEC, Triangles, "E×E diagonal Hodge star on 1-forms, diag(w_e)")         \
  X(DECOperators, RealSparse, hodge1Inverse, Hodge1Inverse, DEC, Triangles,                                            \
    "E×E inverse of hodge1 (inf where a weight is 0)")                                                                 \
  X(DECOperators, RealSparse, hodge2, Hodge2, DEC, Triangles, "F×F diagonal Hodge star on 2-forms, diag(1/A_f)")       \
  X(DECOperators, RealSparse, hodge2Inverse, Hodge2Inverse, DEC, Triangles, "F×F inverse of hodge2, diag(A_f)")        \
  X(DECOperators, RealSparse, d0, D0, DEC, Triangles,                                                                  \
    "E×V exterior derivative: +1 at the tip, −1 at the tail of e.halfedge()")                                          \
  X(DECOperators, RealSparse, d1, D1, DEC, Triangles,                                                                  \
    "F×E exterior derivative: ±1 by whether the face's side runs along e.halfedge()")

// ---- ExtrinsicGeometryInterface: quantities that need the dihedral angles of an embedding.
#define MESHQ_EXTRINSIC_QUANTITIES(X)                                                                                  \
  X(Abstract, EdgeData<double>, edgeDihedralAngles, EdgeDihedralAngles, Extrinsic, Any,                                \
    "signed angle atan2(t·(n1×n2), n1·n2) between the faces of e, > 0 on convex edges; 0 on boundary and "             \
    "non-manifold edges")                                                                                              \
  X(Cached, VertexData<double>, vertexMeanCurvatures, VertexMeanCurvatures, Curvature, Any,                            \
    "integrated H_v = ¼ Σ_{edges at v} β_e ℓ_e; > 0 on convex shapes")                                                 \
  X(Cached, VertexData<double>, vertexMinPrincipalCurvatures, VertexMinPrincipalCurvatures, Curvature, Any,            \
    "pointwise κ_min = H − √max(0, H² − K) with H = H_v/A*_v, K = K_v/A*_v")                                           \
  X(Cached, VertexData<double>, vertexMaxPrincipalCurvatures, VertexMaxPrincipalCurvatures, Curvature, Any,            \
    "pointwise κ_max = H + √max(0, H² − K) with H = H_v/A*_v, K = K_v/A*_v")                                           \
  X(Cached, VertexData<Vector2>, vertexPrincipalCurvatureDirections, VertexPrincipalCurvatureDirections, Extrinsic,    \
    Any, "2-symmetric field −¼ Σ ℓ_e β_e e^{2iφ_h} in vertex frames; arg/2 follows κ_max on convex regions")           \
  X(Cached, FaceData<Vector2>, facePrincipalCurvatureDirections, FacePrincipalCurvatureDirections, Extrinsic,          \
    Triangles, "the same 2-symmetric principal direction field in each face's frame")

// ---- EmbeddedGeometryInterface: quantities of vertex positions in R³. The polygon operators take any
// face degree: Bunge, Herholz, Kazhdan, Botsch, "Polygon Laplacian Made Simple", CGF 2020 (simplePolygon*,
// a triangle fan around each face's virtual vertex, restricted to the corners); de Goes, Butts, Desbrun,
// "Discrete Differential Operators on Polygonal Meshes", TOG 2020 (polygon*, stabilisation λ = 1).
// On triangle meshes both give cotanLaplacian and the P1 masses.
#define MESHQ_EMBEDDED_QUANTITIES(X)                                                                                   \
  X(Abstract, VertexData<Vector3>, vertexPositions, VertexPositions, Embedded, Any, "the vertex positions p_v")        \
  X(Cached, FaceData<Vector3>, faceNormals, FaceNormals, Embedded, Any,                                                \
    "n_f = unit(Σ over corners of (p_{i+1} − p_i) × (p_{i+2} − p_i)); a triangle uses its first corner")               \
  X(Cached, VertexData<Vector3>, vertexNormals, VertexNormals, Embedded, Any,                                          \
    "N_v = unit(Σ over v's corners of θ_c n_f), angle-weighted")                                                       \
  X(Cached, FaceData<TangentBasis>, faceTangentBasis, FaceTangentBasis, Embedded, Any,                                 \
    "orthonormal (X, Y): X along f.halfedge() projected into the face, Y = n_f × X")                                   \
  X(Cached, VertexData<TangentBasis>, vertexTangentBasis, VertexTangentBasis, Embedded, Any,                           \
    "orthonormal (X, Y), Y = N_v × X: X ≈ v.halfedge() projected onto the tangent plane where the vertex has a "      \
    "frame, else N_v.buildTangentBasis()")                                                                             \
  X(Cached, VertexData<Vector3>, vertexDualMeanCurvatureNormals, VertexDualMeanCurvatureNormals, Embedded, Triangles,  \
    "½ L p ≈ H A* N, outward on convex shapes")                                                                        \
  X(Cached, RealSparse, simplePolygonLaplacian, SimplePolygonLaplacian, Polygon, Any,                                  \
    "V×V Laplacian of Bunge et al. 2020 (virtual-vertex refinement)")                                                  \
  X(Cached, RealSparse, simplePolygonVertexGalerkinMassMatrix, SimplePolygonVertexGalerkinMassMatrix, Polygon, Any,    \
    "V×V Galerkin mass of Bunge et al. 2020")                                                                          \
  X(Cached, RealSparse, simplePolygonVertexLumpedMassMatrix, SimplePolygonVertexLumpedMassMatrix, Polygon, Any,        \
    "V×V diagonal, the local row sums of the Galerkin mass of Bunge et al. 2020")                                      \
  X(Cached, RealSparse, polygonLaplacian, PolygonLaplacian, Polygon, Any,                                              \
    "V×V Laplacian of de Goes et al. 2020, = polygonD0ᵀ polygonHodge1 polygonD0, positive semidefinite")               \
  X(Cached, RealSparse, polygonGradientMatrix, PolygonGradientMatrix, Polygon, Any,                                    \
    "3F×V, rows 3f..3f+2 per face; the reference's sign: −∇u of a linear function u")                                  \
  X(Cached, RealSparse, polygonDivergenceMatrix, PolygonDivergenceMatrix, Polygon, Any,                                \
    "V×3F, polygonGradientMatrixᵀ weighted by the face areas")                                                         \
  X(Cached, RealSparse, polygonVertexLumpedMassMatrix, PolygonVertexLumpedMassMatrix, Polygon, Any,                    \
    "V×V diag(Σ_{f ∋ v} A_f / deg f)")                                                                                 \
  X(Cached, ComplexSparse, polygonVertexConnectionLaplacian, PolygonVertexConnectionLaplacian, Polygon, Any,           \
    "V×V Hermitian connection Laplacian of de Goes et al. 2020 in the vertexTangentBasis frames; PSD "        \
    "where the area- and angle-weighted vertex normals agree (planar meshes), indefinite in general")                      \
  X(PolygonDECOperators, RealSparse, polygonD0, PolygonD0, PolygonDEC, Any,                                            \
    "H×V: −1 at the tail, +1 at the tip of each interior halfedge (exterior rows empty)")                              \
  X(PolygonDECOperators, RealSparse, polygonD1, PolygonD1, PolygonDEC, Any, "F×H: +1 for every side of a face")        \
  X(PolygonDECOperators, RealSparse, polygonHodge0, PolygonHodge0, PolygonDEC, Any,                                    \
    "V×V, polygonVertexLumpedMassMatrix")                                                                              \
  X(PolygonDECOperators, RealSparse, polygonHodge0Inverse, PolygonHodge0Inverse, PolygonDEC, Any,                      \
    "V×V inverse of polygonHodge0")                                                                                    \
  X(PolygonDECOperators, RealSparse, polygonHodge1, PolygonHodge1, PolygonDEC, Any,                                    \
    "H×H, the assembled per-face inner products of de Goes et al. 2020")                                               \
  X(PolygonDECOperators, RealSparse, polygonHodge2, PolygonHodge2, PolygonDEC, Any, "F×F diag(1/A_f)")                 \
  X(PolygonDECOperators, RealSparse, polygonHodge2Inverse, PolygonHodge2Inverse, PolygonDEC, Any, "F×F diag(A_f)")

#define MESHQ_QUANTITIES(X)                                                                                            \
  MESHQ_BASE_QUANTITIES(X) MESHQ_INTRINSIC_QUANTITIES(X) MESHQ_EXTRINSIC_QUANTITIES(X) MESHQ_EMBEDDED_QUANTITIES(X)

// ---- Declares one row inside its geometry class (used by the interface headers).
#define MESHQ_DECLARE_LISTED_QUANTITY(Kind, Type, name, Name, Group, Domain, definition)                              \
  MESHQ_DECLARE_##Kind(Type, name, Name)
#define MESHQ_DECLARE_Cached(Type, name, Name) GC_DECLARE_QUANTITY(Type, name, Name)
#define MESHQ_DECLARE_Abstract(Type, name, Name) GC_DECLARE_ABSTRACT_QUANTITY(Type, name, Name)
#define MESHQ_DECLARE_DECOperators(Type, name, Name) Type name;
#define MESHQ_DECLARE_PolygonDECOperators(Type, name, Name) Type name;

// ---- `&name,` for the members of one group require, to release them together (used by the interface
// headers): MESHQ_INTRINSIC_QUANTITIES(MESHQ_ADDRESS_IF_DECOperators) lists &hodge0, …, &d1.
#define MESHQ_ADDRESS_IF_DECOperators(Kind, Type, name, Name, Group, Domain, definition)                              \
  MESHQ_ADDRESS_IF_DECOperators_##Kind(name)
#define MESHQ_ADDRESS_IF_DECOperators_Cached(name)
#define MESHQ_ADDRESS_IF_DECOperators_Abstract(name)
#define MESHQ_ADDRESS_IF_DECOperators_DECOperators(name) &name,
#define MESHQ_ADDRESS_IF_DECOperators_PolygonDECOperators(name)
#define MESHQ_ADDRESS_IF_PolygonDECOperators(Kind, Type, name, Name, Group, Domain, definition)                       \
  MESHQ_ADDRESS_IF_PolygonDECOperators_##Kind(name)
#define MESHQ_ADDRESS_IF_PolygonDECOperators_Cached(name)
#define MESHQ_ADDRESS_IF_PolygonDECOperators_Abstract(name)
#define MESHQ_ADDRESS_IF_PolygonDECOperators_DECOperators(name)
#define MESHQ_ADDRESS_IF_PolygonDECOperators_PolygonDECOperators(name) &name,

// ---- A row's Domain as a bool: MESHQ_TRIANGLES_ONLY_##Domain.
#define MESHQ_TRIANGLES_ONLY_Any false
#define MESHQ_TRIANGLES_ONLY_Triangles true
