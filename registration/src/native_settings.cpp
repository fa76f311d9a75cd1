#include "granary/registration/native_settings.hpp"

#include <cmath>
#include <stdexcept>

namespace granary::registration {

std::string to_string(RobustKernel kernel) {
  switch (kernel) {
    case RobustKernel::kNone:
      return "none";
    case RobustKernel::kHuber:
      return "huber";
    case RobustKernel::kCauchy:
      return "cauchy";
  }
  return "unknown";
}

std::string to_string(CovarianceNeighbourhood neighbourhood) {
  switch (neighbourhood) {
    case CovarianceNeighbourhood::kNearestK:
      return "k";
    case CovarianceNeighbourhood::kRadius:
      return "radius";
    case CovarianceNeighbourhood::kSpanning:
      return "spanning";
  }
  return "unknown";
}

void NativeSettings::validate() const {
  const auto require = [](bool ok, const std::string& field, const std::string& expected) {
    if (!ok) throw std::invalid_argument("native." + field + ": expected " + expected);
  };
  require(kernel_width > 0 && std::isfinite(kernel_width), "kernel_width", "a positive width");
  require(covariance_radius_m > 0 && std::isfinite(covariance_radius_m), "covariance_radius_m", "a positive radius");
  require(covariance_min_span_m > 0 && std::isfinite(covariance_min_span_m), "covariance_min_span_m",
          "a positive width");
  require(covariance_max_k >= 3, "covariance_max_k", "at least 3 neighbours");
  require(plane_epsilon > 0 && plane_epsilon <= 1, "plane_epsilon", "a number in (0, 1]");
  require(covariance_k == 0 || covariance_k >= 3, "covariance_k", "0 (gicp_covariance_k) or at least 3");
  require(max_normal_ambiguity > 0 && max_normal_ambiguity <= 1, "max_normal_ambiguity", "a ratio in (0, 1]");
  require(rotation_epsilon_rad > 0, "rotation_epsilon_rad", "a positive angle");
  require(translation_epsilon_m > 0, "translation_epsilon_m", "a positive distance");
}

}  // namespace granary::registration
