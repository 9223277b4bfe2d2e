#pragma once
// Cross-sections of lattice members, extruded along the member. Flat-faced profiles (box, hollow
// box, I-beam, L-angle, flat bar) mesh every face as one plane; tubes are polygons of `segments`
// sides. Section frame: y = width, z = depth, centred on the member's axis.
#include <string>
#include <vector>

#include "trellis/scene/Scene.hpp"

namespace trellis {

enum class ProfileKind { kBox, kHollowBox, kIBeam, kLAngle, kFlatBar, kRoundTube, kRoundBar };

struct Profile {
  ProfileKind kind = ProfileKind::kBox;
  double width = 0.2;       // along the section's y (flange width of an I-beam, leg of an L)
  double depth = 0.2;       // along the section's z (I-beam height; flat bar thickness)
  double thickness = 0.01;  // walls, flanges, webs, legs
  int segments = 16;        // sides of round profiles
};

const std::vector<std::string>& profileNames();  // YAML names, in ProfileKind order
bool parseProfileName(const std::string& name, ProfileKind& out);

// The member's mesh: the profile extruded from x = 0 to x = length in the member frame `frame`
// (x along the member), both ends capped.
TriangleMesh profileMesh(const Profile& profile, double length, const Pose& frame, const Surface& surface);

}  // namespace trellis
