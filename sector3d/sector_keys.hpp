#pragma once
/// The case-file keys of `model: sector3d` (the 120-degree sector pump). It reads the pump keys of
/// the axisymmetric model (design, operating point, blood, membrane, scene, contact, numerics,
/// outputs: axisym/pump_case.hpp), and for the sector:
///   mesh.sector_refinement                 real    divides every element size of the revolved
///                                                  background mesh (RevolvedMeshSize, default 1)
///   mesh.membrane_cells_through_thickness  real    membrane size = local thickness / this (default 3)
///   numerics.linear_solver                 choice  gmres (block Gauss-Seidel, Eq. 3.61) or direct
/// The hemolysis index is not transported in 3D yet: `hemolysis.enabled: true` is refused.
#include "config/case.hpp"
#include "config/schema.hpp"
#include "fsi/monolithic_fsi_solver.hpp"
#include "sector3d/revolved_meshes.hpp"

namespace wmbp::sector3d {

/// What a sector case sets beyond the pump case (axisym::PumpCase).
struct SectorOptions {
  RevolvedMeshSize background;
  MembraneMeshSize3d membrane;
  fsi::MonolithicSolver solver = fsi::MonolithicSolver::gmres_block_gauss_seidel;
};

/// Declares the keys of `model: sector3d`, the pump keys it shares with axisym included.
void declare_sector_keys(config::Schema& schema);

/// The sector options of a validated case; InputError at `hemolysis.enabled` if it is on.
SectorOptions sector_options_of(const config::Case& input);

/// Everything `wmbp check` validates of a sector case beyond the schema (design, pump case,
/// options); throws InputError.
void check_sector_case(const config::Case& input);

}  // namespace wmbp::sector3d
