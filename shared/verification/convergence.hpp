#pragma once
/// Observed orders of convergence of refinement sequences.
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace wmbp::verification {

/// log(e_coarse / e_fine) / log(h_coarse / h_fine): the order p of e = C h^p between two meshes.
inline double observed_rate(double coarse_error, double fine_error, double coarse_h, double fine_h) {
  return std::log(coarse_error / fine_error) / std::log(coarse_h / fine_h);
}

/// The rate of a table row against the previous row, or "-" for the first row, 6 characters wide.
inline std::string rate_column(const double* coarse_error, double fine_error, double coarse_h, double fine_h) {
  return coarse_error == nullptr ? std::string("     -")
                                 : fmt::format("{:6.2f}", observed_rate(*coarse_error, fine_error, coarse_h, fine_h));
}

}  // namespace wmbp::verification
