#pragma once
// The full72 URDF through MuJoCo's own URDF parser, saved as MJCF and completed: a free joint at the
// root (MuJoCo welds a URDF root to the world), capsules for the "capsule_*" cylinders (same size
// semantics), floor, a cube, solver options (PGS, 4 iterations, dt 0.005, pyramidal friction) and
// robot-robot collisions off as in ODE. MuJoCo keeps its default soft contacts (solref/solimp).
// Shared by bench/sim_throughput and bench/contact_fidelity (side-by-side baselines only).
#include <mujoco/mujoco.h>

#include <fstream>
#include <sstream>
#include <string>

namespace humanoid_skills::bench {

inline std::string slurp(const std::string& p) {
  std::ifstream f(p);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void replaceAll(std::string& s, const std::string& a, const std::string& b) {
  for (std::size_t pos = 0; (pos = s.find(a, pos)) != std::string::npos; pos += b.size()) s.replace(pos, a.size(), b);
}

/// `cube_edge` m and `cube_mass` kg: the cube body "cube" (free joint), resting at x 0.8.
/// Null with `note` saying why when MuJoCo cannot load it.
inline mjModel* loadMujocoHumanoid(const std::string& root, std::string& note, double cube_edge = 0.12,
                                   double cube_mass = 0.5184) {
  char err[1000] = "";
  const std::string urdf = root + "/urdf/humanoid_full72.urdf";
  mjModel* m0 = mj_loadXML(urdf.c_str(), nullptr, err, sizeof(err));
  if (!m0) {
    note = std::string("MuJoCo could not load the URDF: ") + err;
    return nullptr;
  }
  const std::string tmp = "/tmp/hs_bench_mujoco_from_urdf.xml";
  mj_saveLastXML(tmp.c_str(), m0, err, sizeof(err));
  mj_deleteModel(m0);
  std::string xml = slurp(tmp);
  replaceAll(xml, "type=\"cylinder\"", "type=\"capsule\"");
  const std::string h = std::to_string(cube_edge / 2);
  // Pelvis mass properties as in the URDF (the importer merged the pelvis into the world body).
  const std::string open_root =
      "<worldbody>\n    <geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\" contype=\"2\" conaffinity=\"1\"/>\n"
      "    <body name=\"cube\" pos=\"0.8 0 " + h + "\"><freejoint name=\"cube_free\"/><geom type=\"box\" size=\"" + h + " " + h +
      " " + h + "\" mass=\"" + std::to_string(cube_mass) + "\" contype=\"3\" conaffinity=\"3\"/></body>\n"
      "    <body name=\"pelvis\" pos=\"0 0 0.15\" quat=\"0.7071068 0 -0.7071068 0\"><freejoint name=\"pelvis_free\"/>"
      "<inertial pos=\"0 0 0\" mass=\"6.5\" diaginertia=\"0.0605 0.0222 0.0605\"/>\n";
  replaceAll(xml, "<worldbody>", open_root);
  replaceAll(xml, "</worldbody>", "</body>\n  </worldbody>");
  replaceAll(xml, "<default/>",
             "<default><geom contype=\"1\" conaffinity=\"2\" friction=\"1 0.005 0.0001\"/></default>\n"
             "  <option timestep=\"0.005\" iterations=\"4\" solver=\"PGS\" cone=\"pyramidal\"/>");
  replaceAll(xml, "<size njmax=\"500\" nconmax=\"100\"/>", "<size njmax=\"3000\" nconmax=\"600\"/>");
  std::ofstream(tmp) << xml;
  mjModel* m = mj_loadXML(tmp.c_str(), nullptr, err, sizeof(err));
  if (!m) note = std::string("MuJoCo could not load the completed model: ") + err;
  return m;
}

}  // namespace humanoid_skills::bench
