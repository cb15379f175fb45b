#pragma once
/// \file
/// The matrices and force vectors of Fossen's 3-DOF model (fossen3dof.hpp has
/// the equations and the parameters): M, C(nu_r), D, the cross-flow drag and
/// tau, as Eigen types. A header of their own, so that the many translation
/// units reaching fossen3dof.hpp through vessel.hpp do not parse Eigen; the
/// model's implementation and its physics tests include this one.

#include <Eigen/Core>

#include "asvsim/vessel/fossen3dof.hpp"

namespace asvsim {

/// M = M_RB + M_A (3x3 surge/sway/yaw about CO, symmetric positive definite).
Eigen::Matrix3d fossen3dofMassMatrix(const Fossen3DofParams& p);

/// C(nu_r) = C_RB(nu_r) + C_A(nu_r), skew-symmetric.
Eigen::Matrix3d fossen3dofCoriolis(const Fossen3DofParams& p, const BodyVelocity& nu_r);

/// Linear damping diag(Xu, Yv, Nr) (the damping force is -D nu_r).
Eigen::Matrix3d fossen3dofLinearDamping(const Fossen3DofParams& p);

/// Cross-flow drag [X = 0, Y, N] on the hull [N, N, N m] by strip theory.
Eigen::Vector3d fossen3dofCrossFlowDrag(const Fossen3DofParams& p, const BodyVelocity& nu_r);

/// Control forces tau = [X, Y, N] [N, N, N m] of the propellers and rudder.
Eigen::Vector3d fossen3dofControlForces(const Fossen3DofParams& p, const BodyVelocity& nu_r, const ActuatorState& act);

}  // namespace asvsim
