#pragma once
/// Verification of split cells under a moving structure (issue 5, thin-membrane-leak): an elastic
/// membrane thinner than the fluid cells spans a closed channel between two ports and is made to
/// oscillate by an oscillating pressure difference between them; the monolithic FSI step couples
/// it to the fluid (Navier-Stokes, BDF1, backward structure, explicit geometry).
///
/// The membrane is the only way between the two chambers, so all fluid that enters through the
/// upstream port must be displaced by the membrane's upstream face:
///   leak = Q_in + int_{Σ_up} d' . n_f    (n_f out of the fluid, Q_in the outward port flux),
/// which the continuity equation tested with the indicator of the upstream chamber makes zero to
/// solver precision, provided that the two sides own separate pressure and velocity dofs in the
/// cut cells (one copy per fluid component, cut::FluidDomain); a shared copy would let fluid cross.
/// Checked: max |leak| over the run below 1e-8 of the largest displaced flux, and the fluid volume
/// balance: the change of |Ω^f| equals minus the time integral of the port fluxes (the membrane's
/// volume change, which the cut sees) to the first-order accuracy of the time scheme.
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

/// Mean wall time of the parts of a step [s].
struct FsiStepShares {
  double geometry = 0.0, cutting = 0.0, transfer = 0.0, flow_assembly = 0.0, coupling = 0.0, solve = 0.0;
  double total() const { return geometry + cutting + transfer + flow_assembly + coupling + solve; }
};

struct ThinMembraneRun {
  int cells;               ///< along the channel
  double cell_size;        ///< [m]
  long unknowns;           ///< of the monolithic system at the last step
  int steps;
  double worst_leak;       ///< max |leak| / max displaced flux
  double displaced_flux;   ///< max |int_{Σ_up} d' . n_f| [m^2/s]
  double peak_deflection;  ///< max |d_x| of the membrane [m]
  double volume_balance;   ///< |Δ|Ω^f| + ∫ Q_ports dt| / displaced volume amplitude
  FsiStepShares per_step;
};

/// The membrane channel with `cells` cells along it (h = 10 mm / cells), over `periods` periods.
ThinMembraneRun run_thin_membrane(int cells, int steps_per_period, int periods);

verify::Report thin_membrane_leak(Effort effort = Effort::full);

}  // namespace wmbp::verification
