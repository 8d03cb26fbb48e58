#pragma once
/// Runs a structure verification case inside a GoogleTest: prints its notes and quantities and
/// expects every quantity to pass.
#include "verify/verification.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace wmbp::structure::testing {

inline void expect_passed(const verify::Report& report) {
  std::printf("%s: %s\n", report.name.c_str(), report.description.c_str());
  for (const std::string& line : report.notes) std::printf("  %s\n", line.c_str());
  for (const verify::Quantity& quantity : report.quantities) {
    std::printf("  %-70s %12.4e  (reference %.4e, tolerance %.2e)  %s\n", quantity.name.c_str(), quantity.value,
                quantity.reference, quantity.tolerance, quantity.passed() ? "pass" : "FAIL");
    EXPECT_TRUE(quantity.passed()) << report.name << ": " << quantity.name << " = " << quantity.value;
  }
  EXPECT_TRUE(report.passed());
}

}  // namespace wmbp::structure::testing
