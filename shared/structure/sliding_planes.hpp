#pragma once
/// Sliding (symmetry) planes of a structure, thesis Eq. (3.9): on the tagged boundary Gamma
///   d . n = 0,   (sigma(d) n) x n = 0   (no normal displacement, no tangential traction),
/// the condition of the membrane on the cut planes of the 120-degree sector.
///
/// Why Nitsche: DirichletMotion prescribes whole Cartesian components, which is d . n = 0 only on
/// axis-aligned planes; the sector's second cut plane, at azimuth 120 degrees, has the normal
/// (-sin 120°, cos 120°, 0). Nitsche's method imposes d . n = 0 weakly for any normal, computed
/// per facet from the geometry, keeps the discretisation consistent (a linear exact solution is
/// reproduced, not approximated as by a penalty alone) and K symmetric. On the weak form's
/// boundary term -(sigma(d) n, v)_Gamma the tangential traction vanishes by the condition, which
/// leaves -(n.sigma(d)n, v.n)_Gamma; adding its symmetric counterpart and a penalty gives
///   a_N(d, v) = - (n.sigma(d)n, v.n)_Gamma - (n.sigma(v)n, d.n)_Gamma
///               + gamma (lambda + 2 mu) / h_K (d.n, v.n)_Gamma,
/// with sigma(d) = lambda tr(eps) I + 2 mu eps the 3x3 stress of the coordinate policy (planar 2D
/// plane strain, the hoop strain in axisymmetry, whose measure is 2 pi r ds), n the outward unit
/// normal of each facet and h_K the diameter of its cell. a_N is linear, homogeneous and
/// time-independent, so it is added to K once. With C = tau K the Kelvin–Voigt damping includes it
/// too, which is consistent: the velocity also satisfies d' . n = 0.
///
/// The penalty: a_N is coercive if gamma exceeds a discrete trace constant, because
/// (n.sigma n)^2 = (lambda tr eps + 2 mu eps_nn)^2 <= (lambda + 2 mu) sigma : eps pointwise
/// (Cauchy–Schwarz), hence h_K ||n.sigma(v)n||^2_F <= C_tr (lambda + 2 mu) (sigma(v), eps(v))_K with
/// C_tr set by the cell's shape and the strain's polynomial degree (constant for P1, linear for P2:
/// about 8/3 times larger), summed over the cell's facets on Gamma. Scaling by lambda + 2 mu keeps
/// gamma bounded for the nearly incompressible membrane (nu = 0.49). The lowest gamma that keeps K
/// positive definite, measured by bisection on the success of a Cholesky factorisation
/// (tests/structure/sliding_planes_test.cpp prints the second row at nu = 0.3 and 0.49):
///                                            P1     P2
///   Kuhn-split box, one facet per cell      4.7   13.4   (nu -> 1/2; 3.7 and 12.2 at nu = 0.3)
///   Kuhn-split box, cells with two facets   8.6   21.5   (nu -> 1/2: edges where two planes meet)
///   default sector membrane mesh (flat)     3.8   14.3   (nu = 0.49, both cut planes, measured once)
/// sliding_plane_penalty() is 20 for P1 and 50 for P2, at least 2.3 times all of these, leaving
/// room for gmsh cells worse than the measured ones. Nitsche stays consistent for any gamma: a
/// larger one only moves the weak condition towards the strong one and the conditioning of K up,
/// which a direct solver does not feel.
///
/// Sample use (the sector's membrane, clamped at its holder, sliding on both cut planes):
///   structure::ElasticStructure<3> membrane(mesh, ElasticMaterial::membrane(), {structure::clamped<3>("holder")},
///                                           2, {"cut_plane_start", "cut_plane_end"});
#include "fem/coordinates.hpp"
#include "fem/dof_map.hpp"
#include "structure/elastic_material.hpp"
#include "structure/structure_matrices.hpp"

#include <span>
#include <string>

namespace wmbp::structure {

/// gamma of a_N for elements of `degree` 1 or 2 (see above) [1].
double sliding_plane_penalty(int degree);

/// Adds a_N with penalty `penalty` (gamma) on the facets tagged `boundaries` to
/// matrices.stiffness, assembled by assemble_structure_matrices on `dofs` with `material`.
/// std::out_of_range for an unknown boundary name, std::invalid_argument for a boundary that tags
/// no facet or an interior facet.
template <int dim, fem::CoordinateSystem Coords>
void add_sliding_planes(StructureMatrices& matrices, const fem::DofMap<dim>& dofs, const ElasticMaterial& material,
                        std::span<const std::string> boundaries, double penalty);

#define WMBP_DECLARE(dim, Coords)                                                                                     \
  extern template void add_sliding_planes<dim, Coords>(StructureMatrices&, const fem::DofMap<dim>&,                   \
                                                       const ElasticMaterial&, std::span<const std::string>, double);
WMBP_STRUCTURE_FOR_EACH_COORDINATES(WMBP_DECLARE)
#undef WMBP_DECLARE

}  // namespace wmbp::structure
