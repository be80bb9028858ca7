// Energy budgets that refill linearly (MODEL.md section 3). The same feasibility test serves the
// simulation's accounts and the planner's tree, so a plan the planner finds affordable is one the
// account accepts.
#pragma once

#include <stdexcept>
#include <string>

#include "sim/step.hpp"

namespace jamsim {

// Absolute tolerance of every energy comparison.
inline constexpr double kEnergyTolerance = 1e-9;

struct EnergyParams {
  double kappa = 0.0;  // initial energy
  double rho = 0.0;    // supply per step

  double supply(Step k) const { return kappa + rho * static_cast<double>(k); }
  // An action of `cost` at step k, after `spent` at steps 0..k-1.
  bool affordable(double spent, Step k, double cost) const {
    return spent + cost <= supply(k) + kEnergyTolerance;
  }
};

class EnergyAccount {
 public:
  explicit EnergyAccount(EnergyParams params) : params_(params) {}

  const EnergyParams& params() const { return params_; }
  double spent() const { return spent_; }
  double wasted() const { return wasted_; }
  double supply(Step k) const { return params_.supply(k); }
  bool can_afford(Step k, double cost) const { return params_.affordable(spent_, k, cost); }

  // Refuses (std::logic_error) an action the budget cannot pay for: energy never exceeds supply.
  void charge(Step k, double cost) {
    if (!can_afford(k, cost))
      throw std::logic_error("unaffordable action at step " + std::to_string(k) + ": cost " +
                             std::to_string(cost) + ", spent " + std::to_string(spent_) +
                             ", supply " + std::to_string(supply(k)));
    spent_ += cost;
  }
  void add_waste(double energy) { wasted_ += energy; }

 private:
  EnergyParams params_;
  double spent_ = 0.0;
  double wasted_ = 0.0;
};

}  // namespace jamsim
