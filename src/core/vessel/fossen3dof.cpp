#include "asvsim/vessel/fossen3dof.hpp"

// placeholder in the base commit: the fossen3dof implementation replaces this file
namespace asvsim {
Fossen3DofParams otterParams() { return {}; }
BodyVelocity fossen3dofAccelerations(const Fossen3DofParams&, const BodyVelocity&, const ActuatorState&) { return {}; }
}  // namespace asvsim
