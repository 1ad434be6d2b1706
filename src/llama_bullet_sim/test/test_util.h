#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace llama_bullet_sim {
namespace test {

inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// URDF of one free rigid body: a solid sphere of @p radius and @p mass.
inline std::string sphereUrdf(double mass, double radius) {
  const double i = 0.4 * mass * radius * radius;
  std::ostringstream os;
  os << "<robot name='ball'><link name='ball'><inertial><mass value='" << mass << "'/>"
     << "<inertia ixx='" << i << "' iyy='" << i << "' izz='" << i << "' ixy='0' ixz='0' iyz='0'/></inertial>"
     << "<collision><geometry><sphere radius='" << radius << "'/></geometry></collision></link></robot>";
  return os.str();
}

/// URDF of a 10 kg slab (1 x 1 x 0.02 m) on four sphere feet (r = 0.02 m) at
/// its corners, centred at the slab's height: a body that slides but cannot
/// roll, with little load transfer between its feet on a slope.
inline std::string sledUrdf() {
  std::ostringstream os;
  os << "<robot name='sled'><link name='sled'><inertial><mass value='10'/>"
     << "<inertia ixx='0.834' iyy='0.834' izz='1.667' ixy='0' ixz='0' iyz='0'/></inertial>";
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      os << "<collision><origin xyz='" << 0.5 * sx << " " << 0.5 * sy << " 0'/>"
         << "<geometry><sphere radius='0.02'/></geometry></collision>";
    }
  }
  os << "</link></robot>";
  return os.str();
}

}  // namespace test
}  // namespace llama_bullet_sim
