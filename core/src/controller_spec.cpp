// The controller's law as a variant (controller_spec.hpp).

#include "bikeofc/core/controller_spec.hpp"

#include "bikeofc/core/check.hpp"

namespace bikeofc::core {

void ControllerSpec::set_kind(ControllerKind new_kind) {
  if (new_kind == kind()) return;
  switch (new_kind) {
    case ControllerKind::ofc:
      law.emplace<OfcController>();
      return;
    case ControllerKind::pd_delay:
      law.emplace<PdRiderController>();
      return;
  }
}

OfcController& ControllerSpec::ofc() {
  BIKEOFC_CHECK(kind() == ControllerKind::ofc,
                "the OFC law of a point whose controller is not ofc");
  return std::get<OfcController>(law);
}
const OfcController& ControllerSpec::ofc() const {
  BIKEOFC_CHECK(kind() == ControllerKind::ofc,
                "the OFC law of a point whose controller is not ofc");
  return std::get<OfcController>(law);
}
PdRiderController& ControllerSpec::pd_rider() {
  BIKEOFC_CHECK(kind() == ControllerKind::pd_delay,
                "the PD rider of a point whose controller is not pd_delay");
  return std::get<PdRiderController>(law);
}
const PdRiderController& ControllerSpec::pd_rider() const {
  BIKEOFC_CHECK(kind() == ControllerKind::pd_delay,
                "the PD rider of a point whose controller is not pd_delay");
  return std::get<PdRiderController>(law);
}

}  // namespace bikeofc::core
