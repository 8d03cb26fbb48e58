#include "sector3d/sector_keys.hpp"

#include "axisym/axisym_keys.hpp"
#include "axisym/pump_case.hpp"
#include "config/key_specs.hpp"
#include "core/errors.hpp"

namespace wmbp::sector3d {
namespace {

constexpr const char* model = "sector3d";

}  // namespace

void declare_sector_keys(config::Schema& schema) {
  axisym::declare_design_key(schema, model);
  // Ranges: a 3D mesh's cells grow with the cube of the refinement; beyond 4 (64x the default's
  // cells) a sector no longer fits a workstation.
  schema.add(model, config::real("mesh.sector_refinement", "", 1.0, RevolvedMeshSize{}.refinement,
                                 config::Range::closed(0.25, 4.0),
                                 "divides every element size of the revolved background mesh (1.26: about 2x the "
                                 "cells; sector3d/README.md)"));
  schema.add(model, config::real("mesh.membrane_cells_through_thickness", "", 1.0,
                                 MembraneMeshSize3d{}.cells_through_thickness, config::Range::closed(1.0, 20.0),
                                 "membrane element size = local thickness / this value (3 gives at least 2 "
                                 "tetrahedra through the thickness)"));
  schema.add(model, {.path = "numerics.linear_solver", .type = config::ValueType::choice,
                     .default_value = std::string("gmres"), .choices = {"gmres", "direct"},
                     .doc = "monolithic system: GMRES with the block Gauss-Seidel preconditioner (thesis Eq. 3.61), "
                            "or UMFPACK on the whole system (memory-bound in 3D)"});
  axisym::declare_pump_keys(schema, model);
}

SectorOptions sector_options_of(const config::Case& input) {
  if (input.flag("hemolysis.enabled"))
    throw InputError(input.where("hemolysis.enabled"), "hemolysis.enabled",
                     "the hemolysis index is not available in model sector3d yet", "false (or model axisym)");
  SectorOptions options;
  options.background.refinement = input.real("mesh.sector_refinement");
  options.membrane.cells_through_thickness = input.real("mesh.membrane_cells_through_thickness");
  options.solver = input.text("numerics.linear_solver") == "direct" ? fsi::MonolithicSolver::direct
                                                                    : fsi::MonolithicSolver::gmres_block_gauss_seidel;
  return options;
}

void check_sector_case(const config::Case& input) {
  axisym::design_of(input);
  axisym::pump_case_from(input);
  sector_options_of(input);
}

}  // namespace wmbp::sector3d
