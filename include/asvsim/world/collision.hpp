#pragma once
/// \file
/// Collision and grounding (docs/world.md): the vessel's hull, a
/// rectangle length x beam centred at its pose, against land, boat hulls and
/// the shallows whose top lies shallower than the vessel's draft. Exact
/// overlap tests: rectangle edges against coast edges through the coast index
/// (plus the rectangle lying wholly on land), separating axes against the
/// convex boat hulls, and the rectangle against each ellipse mapped to the
/// unit circle.

#include <vector>

#include "asvsim/world/world.hpp"

namespace asvsim {

struct HullFootprint {
  double length_m = 2.0;  ///< [m]
  double beam_m = 1.08;   ///< [m]
  double draft_m = 0.3;   ///< [m]; shallows with a top shallower than this ground the vessel
};

enum class ContactKind { kLand, kBoat, kShallow };

struct Contact {
  ContactKind kind = ContactKind::kLand;
  BoatId boat;         ///< the boat hit (kBoat)
  ShallowId shallow;   ///< the shallow hit (kShallow)
  Vec2 point;          ///< a point of the overlap, world frame [m]
};

/// The hull's corners in the world frame (bow starboard, bow port, stern port, stern starboard).
std::array<Vec2, 4> hullCorners(const HullFootprint& hull, double x_m, double y_m, double psi_rad);

/// Everything the hull at (x, y, psi) touches; empty when it floats free.
std::vector<Contact> hullContacts(const World& world, const HullFootprint& hull, double x_m, double y_m, double psi_rad);

}  // namespace asvsim
