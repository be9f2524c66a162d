#include "plant.hpp"

namespace bikeofc::core {

CombinedCog bdp_combined_cog(const BdpGeometry& geometry) {
  const BdpLowerBody lower = bdp_lower_body(geometry);
  return {lower.mass, lower.cog_height, geometry.lower_length, geometry.upper_mass,
          geometry.upper_length / 2.0};
}

BdpPlant::BdpPlant(const ModelSpec& model) : model_(model), cog_(bdp_combined_cog(model.bdp)) {
  const LinearStateSpace plant = bdp_state_space(model, model.speed);
  A_ = plant.A;
  B_ = plant.B;
}

}  // namespace bikeofc::core
