#pragma once
/// Verification of the relaxed penalty contact (issue 5, contact-wall; thesis §3.2.2, §3.4.3):
/// an axisymmetric annular membrane plate (membrane material of thesis Table 4.3, r in [5, 15] mm,
/// 0.5 mm thick, P2) in vacuum, held at its outer edge, whose holder rises by 0.8 mm along the
/// up-stroke of a 60 Hz oscillation (thesis Eq. 3.4) and then stays there, under the superior
/// pump-head flange: a co-axial cone (Eq. 3.43) 0.3 mm above the plate at its inner edge and
/// rising by 1 mm over the plate towards the holder. The holder stroke exceeds the gap at the
/// inner edge by 0.5 mm, so the plate must bend against the flange; a flat inferior flange lies
/// 1 mm below. Stepped with the thesis's backward scheme and the contact of Gamma^c(d^n).
///   - with contact, gamma_c0 in {5e4, 5e5, 5e6} Pa and eps_c in {0.05, 0.1, 0.2} mm (h = 0.1 mm), the
///     plate never crosses the flange: min Delta > 0. Min gap, largest traction, contact force and
///     active area are tabulated for every combination, also for gamma_c0 = 5e3 Pa, which is
///     reported but not asserted: the layer then holds at most gamma_c0 eps_c / h = 2.5 or 5 kPa
///     with the two thinner layers, less than the plate needs, and it crosses. The quick version
///     runs one combination;
///   - without contact (gamma_c0 = 0) it crosses the flange and the run stops with a
///     NumericalFailure whose message names the time, the place and the depth; the crossing time
///     is that of the rigid plate reaching the flange, to 2 % (one step is 1.2 % of it).
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

verify::Report contact_wall(Effort effort = Effort::full);

}  // namespace wmbp::verification
