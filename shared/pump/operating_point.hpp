#pragma once
/// The operating point of a wave membrane pump and the motion it prescribes (thesis §4.2 and
/// Eqs. 3.3-3.4): the magnet ring and the membrane holder move rigidly together along the axis by
///   φ(t) = Φ/2 sin(2π f t) e_z,
/// against the head H = P_out − P_in between the outlet and the inlet. SI units.
#include "levelset/motion_laws.hpp"

namespace wmbp::pump {

struct OperatingPoint {
  double head_Pa = 0.0;             ///< H = P_out − P_in [Pa]
  double frequency_Hz = 0.0;        ///< f [Hz]
  double stroke_m = 0.0;            ///< Φ, twice the amplitude of the holder motion [m]
  double outlet_pressure_Pa = 0.0;  ///< P_out [Pa] (systolic aortic pressure in the thesis)

  double inlet_pressure_Pa() const { return outlet_pressure_Pa - head_Pa; }
  double period_s() const { return 1.0 / frequency_Hz; }
};

/// φ(t) of the holder and the ring at an operating point, with an optional smooth start over
/// `ramp_periods` periods (levelset::AxialStroke).
class HolderMotion : public levelset::AxialStroke {
 public:
  explicit HolderMotion(const OperatingPoint& point, double ramp_periods = 0.0)
      : AxialStroke(point.stroke_m, point.frequency_Hz, ramp_periods) {}
};

}  // namespace wmbp::pump
