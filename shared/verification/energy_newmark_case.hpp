#pragma once
/// Verification of the structure time integration (issue 5, energy-newmark): a plane-strain
/// cantilever plate (L / t = 10, membrane material of thesis Table 4.3) in vacuum, clamped at x = 0,
/// released undeformed with a uniform transverse velocity, so that many modes are excited, over
/// 1000 steps of dt = T_1 / 40 (T_1 the period of its first mode):
///   - Newmark average acceleration conserves E = v^T M v / 2 + d^T K d / 2 to 1e-8 relative;
///   - the thesis's backward scheme (Eqs. 3.34, 3.38) never gains energy, and loses exactly
///     E^n - E^{n+1} = |v^{n+1} - v^n|_M^2 / 2 + |d^{n+1} - d^n|_K^2 / 2 per step (to 1e-9 of E^0);
///     how much it dissipates is reported.
/// Roundoff limits the conservation to about eps cond(M / (beta dt^2) + K), which grows like the
/// square of the slenderness: the drift of a beam of L / t = 50 is reported alongside.
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

verify::Report energy_newmark(Effort effort = Effort::full);

}  // namespace wmbp::verification
