#include "humanoid_skills/sim/sim_config.h"

#include <cmath>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::sim {
namespace {

void readRange(const YAML::Node& n, const std::string& key, double& lo, double& hi,
               const std::string& where) {
  if (!n || !n[key]) return;
  const YAML::Node v = n[key];
  if (!v.IsSequence() || v.size() != 2) {
    throw ConfigError(where + "." + key + ": expected [min, max]");
  }
  lo = v[0].as<double>();
  hi = v[1].as<double>();
}

template <class T>
void get(const YAML::Node& n, const std::string& key, T& out, const std::string& where) {
  out = yamlGetOr<T>(n, key, out, where);
}

}  // namespace

const std::vector<std::string>& SimConfig::keys() {
  static const std::vector<std::string> k = {
      "num_envs", "num_threads", "thread_spin_us", "fixed_chunks", "seed", "dt", "solver_iterations", "substeps",
      "solver_sor", "deep_contact_iterations", "deep_contact_depth", "deep_contact_on_impact", "refine_depth", "refine_substeps", "episode_length", "stagger_episodes", "erp", "cfm", "gravity",
      "ground", "robot", "object", "start", "joint", "bounds", "contact", "randomization", "assist", "strength", "calm", "training_aids"};
  return k;
}

const std::vector<std::string>& SimConfig::runnerKeys() {
  static const std::vector<std::string> k = {
      "mode", "lockstep_timeout", "real_time_factor", "max_steps", "tf_env", "tf_rate", "world_frame", "summary_csv",
      "report_period", "startup_wait", "min_state_subscribers", "scenario_file", "package_root"};
  return k;
}

SimConfig SimConfig::fromYaml(const YAML::Node& node, const std::string& where,
                              const std::vector<std::string>& other_keys) {
  SimConfig c;
  if (node && !node.IsMap()) throw ConfigError(where + ": expected a map of sim parameters");
  std::vector<std::string> known = keys();
  known.insert(known.end(), other_keys.begin(), other_keys.end());
  checkKnownKeys(node, known, where);
  auto section = [&](const char* name, std::vector<std::string> ks) {
    if (node && node[name]) checkKnownKeys(node[name], ks, where + "." + name);
  };
  section("robot", {"urdf", "yaml", "variant"});
  section("object", {"urdf", "distance", "bearing", "anchor"});
  section("start", {"supine", "fix_root", "joint_range_fraction", "moving_joints", "mix", "poses_file", "own_min_height", "own_upright_cos"});
  section("assist", {"link", "fraction", "upright_cos"});
  section("joint", {"stiffness", "hold_damping", "stop_erp", "stop_cfm"});
  section("bounds", {"position", "linear_velocity", "angular_velocity"});
  section("contact", {"surface_layer", "contact_offset", "max_correcting_vel", "bounce", "bounce_velocity", "friction",
                      "soft_erp", "soft_cfm", "stiffness", "damping", "max_contacts", "capsule_box_end_points"});
  section("randomization", {"enabled", "observation_noise_variance", "action_noise_variance", "gravity_variance",
                            "joint_limit_variance", "mass_scale", "friction_scale", "damping_stiffness_scale"});
  get(node, "num_envs", c.num_envs, where);
  get(node, "num_threads", c.num_threads, where);
  get(node, "thread_spin_us", c.thread_spin_us, where);
  get(node, "fixed_chunks", c.fixed_chunks, where);
  get(node, "seed", c.seed, where);
  get(node, "dt", c.dt, where);
  get(node, "solver_iterations", c.solver_iterations, where);
  get(node, "substeps", c.substeps, where);
  get(node, "solver_sor", c.solver_sor, where);
  get(node, "deep_contact_iterations", c.deep_contact_iterations, where);
  get(node, "deep_contact_depth", c.deep_contact_depth, where);
  get(node, "deep_contact_on_impact", c.deep_contact_on_impact, where);
  get(node, "refine_depth", c.refine_depth, where);
  get(node, "refine_substeps", c.refine_substeps, where);
  get(node, "episode_length", c.episode_length, where);
  get(node, "stagger_episodes", c.stagger_episodes, where);
  get(node, "erp", c.erp, where);
  get(node, "cfm", c.cfm, where);
  if (node && node["gravity"]) c.gravity = yamlVec3(node, "gravity", where);
  get(node, "ground", c.ground, where);
  get(node, "training_aids", c.training_aids, where);
  get(node, "strength", c.strength, where);
  get(node, "calm", c.calm, where);
  if (const YAML::Node r = node ? node["robot"] : YAML::Node()) {
    get(r, "urdf", c.robot_urdf, where + ".robot");
    get(r, "yaml", c.robot_yaml, where + ".robot");
    get(r, "variant", c.robot_variant, where + ".robot");
  }
  if (const YAML::Node o = node ? node["object"] : YAML::Node()) {
    get(o, "urdf", c.object_urdf, where + ".object");
    readRange(o, "distance", c.object_distance_min, c.object_distance_max, where + ".object");
    readRange(o, "bearing", c.object_bearing_min, c.object_bearing_max, where + ".object");
    get(o, "anchor", c.object_anchor, where + ".object");
  }
  if (const YAML::Node s = node ? node["start"] : YAML::Node()) {
    get(s, "supine", c.supine_start, where + ".start");
    get(s, "fix_root", c.fix_root, where + ".start");
    get(s, "joint_range_fraction", c.joint_range_fraction, where + ".start");
    get(s, "moving_joints", c.moving_joints, where + ".start");
    get(s, "poses_file", c.start_poses_file, where + ".start");
    get(s, "own_min_height", c.own_min_height, where + ".start");
    get(s, "own_upright_cos", c.own_upright_cos, where + ".start");
    if (const YAML::Node mix = s["mix"]) {
      if (!mix.IsMap()) throw ConfigError(where + ".start.mix: expected a map of posture: weight (e.g. {supine: 0.5, kneel: 0.5})");
      for (const auto& kv : mix) {
        StartPose p;
        p.name = kv.first.as<std::string>();
        p.weight = yamlGet<double>(mix, p.name, where + ".start.mix");
        c.start_mix.push_back(p);
      }
    }
  }
  if (const YAML::Node a = node ? node["assist"] : YAML::Node()) {
    get(a, "link", c.assist.link, where + ".assist");
    get(a, "fraction", c.assist.fraction, where + ".assist");
    get(a, "upright_cos", c.assist.upright_cos, where + ".assist");
  }
  if (const YAML::Node j = node ? node["joint"] : YAML::Node()) {
    get(j, "stiffness", c.joint_stiffness, where + ".joint");
    get(j, "hold_damping", c.hold_damping, where + ".joint");
    get(j, "stop_erp", c.stop_erp, where + ".joint");
    get(j, "stop_cfm", c.stop_cfm, where + ".joint");
  }
  if (const YAML::Node b = node ? node["bounds"] : YAML::Node()) {
    get(b, "position", c.max_position, where + ".bounds");
    get(b, "linear_velocity", c.max_linear_velocity, where + ".bounds");
    get(b, "angular_velocity", c.max_angular_velocity, where + ".bounds");
  }
  if (const YAML::Node k = node ? node["contact"] : YAML::Node()) {
    const std::string w = where + ".contact";
    get(k, "surface_layer", c.contact.surface_layer, w);
    get(k, "contact_offset", c.contact.contact_offset, w);
    get(k, "max_correcting_vel", c.contact.max_correcting_vel, w);
    get(k, "bounce", c.contact.bounce, w);
    get(k, "bounce_velocity", c.contact.bounce_velocity, w);
    get(k, "friction", c.contact.friction, w);
    for (const char* old : {"soft_erp", "soft_cfm"}) {
      if (k[old]) {
        throw ConfigError(w + "." + old + ": contact softness is now set as a spring-damper: use contact.stiffness "
                          "(N/m) and contact.damping (N s/m); ERP and CFM follow from them at dt (docs/simulation.md)");
      }
    }
    get(k, "stiffness", c.contact.stiffness, w);
    get(k, "damping", c.contact.damping, w);
    get(k, "max_contacts", c.contact.max_contacts, w);
    get(k, "capsule_box_end_points", c.contact.capsule_box_end_points, w);
  }
  if (const YAML::Node r = node ? node["randomization"] : YAML::Node()) {
    const std::string w = where + ".randomization";
    auto& d = c.randomization;
    get(r, "enabled", d.enabled, w);
    get(r, "observation_noise_variance", d.observation_noise_variance, w);
    get(r, "action_noise_variance", d.action_noise_variance, w);
    get(r, "gravity_variance", d.gravity_variance, w);
    get(r, "joint_limit_variance", d.joint_limit_variance, w);
    readRange(r, "mass_scale", d.mass_scale_min, d.mass_scale_max, w);
    readRange(r, "friction_scale", d.friction_scale_min, d.friction_scale_max, w);
    readRange(r, "damping_stiffness_scale", d.damping_scale_min, d.damping_scale_max, w);
  }
  c.validate(where);
  return c;
}

void SimConfig::validate(const std::string& w) const {
  auto require = [&](bool ok, const std::string& key, const std::string& fix) {
    if (!ok) throw ConfigError(w + "." + key + ": " + fix);
  };
  require(num_envs >= 1 && num_envs <= 65536, "num_envs", "must be in [1, 65536]");
  require(num_threads >= 1 && num_threads <= 256, "num_threads", "must be in [1, 256]");
  require(thread_spin_us >= 0 && thread_spin_us <= 100000, "thread_spin_us", "must be in [0, 100000] us");
  require(dt > 0 && dt <= 0.05 && std::isfinite(dt), "dt", "must be in (0, 0.05] s");
  require(solver_sor > 0 && solver_sor < 2, "solver_sor", "must be in (0, 2)");
  require(deep_contact_iterations >= 0 && deep_contact_iterations <= 1000, "deep_contact_iterations",
          "must be in [0, 1000] (0: off)");
  require(deep_contact_depth >= 0 && std::isfinite(deep_contact_depth), "deep_contact_depth", "must be >= 0 (m)");
  require(substeps >= 1 && substeps <= 64, "substeps", "must be in [1, 64]");
  require(refine_depth >= 0 && refine_depth <= 1 && std::isfinite(refine_depth), "refine_depth",
          "must be in [0, 1] m (0: off)");
  require(refine_substeps >= 2 && refine_substeps <= 64, "refine_substeps", "must be in [2, 64]");
  require(solver_iterations >= 1 && solver_iterations <= 1000, "solver_iterations", "must be in [1, 1000]");
  require(episode_length >= 0, "episode_length", "must be >= 0 (0: never reset)");
  require(erp > 0 && erp <= 1, "erp", "must be in (0, 1]");
  require(cfm >= 0, "cfm", "must be >= 0");
  require(stop_erp > 0 && stop_erp <= 1, "joint.stop_erp", "must be in (0, 1]");
  require(stop_cfm >= 0, "joint.stop_cfm", "must be >= 0");
  // Physical ranges: beyond them ODE blows up or asserts, or a float state overflows.
  require(gravity.allFinite() && gravity.cwiseAbs().maxCoeff() <= 100.0, "gravity",
          "each component must be within +-100 m/s^2 (Earth: [0, 0, -9.81])");
  require(assist.fraction >= 0 && assist.fraction <= 2, "assist.fraction", "must be in [0, 2] (x the robot's weight)");
  require(assist.upright_cos >= -1 && assist.upright_cos <= 1, "assist.upright_cos", "must be in [-1, 1]");
  require(strength >= 1 && strength <= 3, "strength", "must be in [1, 3] (x each joint's torque limit)");
  require(calm >= 0 && calm <= 1, "calm", "must be in [0, 1] (the share of the domain randomization withheld)");
  {
    double total = 0;
    for (const auto& p : start_mix) {
      require(p.weight >= 0 && std::isfinite(p.weight), "start.mix." + p.name, "a weight >= 0");
      total += p.weight;
    }
    require(start_mix.empty() || total > 0, "start.mix", "the weights sum to 0; give one posture a weight > 0");
  }
  require(!robot_urdf.empty(), "robot.urdf", "set the robot URDF path");
  require(object_distance_min >= 0 && object_distance_min <= object_distance_max, "object.distance",
          "expected [min, max] with 0 <= min <= max (m)");
  require(object_bearing_min <= object_bearing_max, "object.bearing", "expected [min, max] (rad) with min <= max");
  require(joint_range_fraction >= 0 && joint_range_fraction <= 1, "start.joint_range_fraction",
          "must be in [0, 1]");
  require(own_min_height >= 0 && own_min_height <= 3, "start.own_min_height", "must be in [0, 3] m (0: any height)");
  require(own_upright_cos >= -1 && own_upright_cos <= 1, "start.own_upright_cos", "must be in [-1, 1] (-1: any orientation)");
  require(joint_stiffness >= 0 && joint_stiffness <= 1e4, "joint.stiffness", "must be in [0, 1e4] N m/rad");
  require(hold_damping >= 0 && hold_damping <= 100, "joint.hold_damping", "must be in [0, 100] (x tau_max)");
  require(max_position > 0 && max_position <= 1e4, "bounds.position", "must be in (0, 1e4] m");
  require(max_linear_velocity > 0 && max_linear_velocity <= 1e3, "bounds.linear_velocity", "must be in (0, 1e3] m/s");
  require(max_angular_velocity > 0 && max_angular_velocity <= 1e4, "bounds.angular_velocity",
          "must be in (0, 1e4] rad/s");
  require(contact.surface_layer >= 0 && contact.surface_layer <= 0.05, "contact.surface_layer", "must be in [0, 0.05] m");
  require(contact.contact_offset >= 0 && contact.contact_offset <= 0.05, "contact.contact_offset", "must be in [0, 0.05] m");
  require(contact.max_correcting_vel > 0 && contact.max_correcting_vel <= 100, "contact.max_correcting_vel",
          "must be in (0, 100] m/s");
  require(contact.bounce >= 0 && contact.bounce <= 1, "contact.bounce", "must be in [0, 1]");
  require(contact.friction >= 0 && contact.friction <= 10, "contact.friction", "must be in [0, 10]");
  require(contact.stiffness >= 1e2 && contact.stiffness <= 1e8, "contact.stiffness", "must be in [1e2, 1e8] N/m");
  require(contact.damping >= 0 && contact.damping <= 1e6, "contact.damping", "must be in [0, 1e6] N s/m");
  require(contact.max_contacts >= 3 || !contact.capsule_box_end_points, "contact.max_contacts",
          "must be >= 3 with contact.capsule_box_end_points (a capsule on a box takes 3)");
  require(contact.max_contacts >= 1 && contact.max_contacts <= 64, "contact.max_contacts", "must be in [1, 64]");
  const auto& r = randomization;
  require(r.observation_noise_variance >= 0 && r.observation_noise_variance <= 1 && r.action_noise_variance >= 0 &&
              r.action_noise_variance <= 1 && r.gravity_variance >= 0 && r.gravity_variance <= 25 &&
              r.joint_limit_variance >= 0 && r.joint_limit_variance <= 1,
          "randomization", "variances must be in [0, 1] (gravity_variance [0, 25] m^2/s^4)");
  require(r.mass_scale_min > 0 && r.mass_scale_min <= r.mass_scale_max && r.mass_scale_max <= 10,
          "randomization.mass_scale", "expected [min, max] with 0 < min <= max <= 10");
  require(r.friction_scale_min >= 0 && r.friction_scale_min <= r.friction_scale_max,
          "randomization.friction_scale", "expected [min, max] with 0 <= min <= max");
  require(r.damping_scale_min >= 0 && r.damping_scale_min <= r.damping_scale_max,
          "randomization.damping_stiffness_scale", "expected [min, max] with 0 <= min <= max");
}

YAML::Node SimConfig::toYaml() const {
  auto range = [](double lo, double hi) {
    YAML::Node r(YAML::NodeType::Sequence);
    r.push_back(lo);
    r.push_back(hi);
    return r;
  };
  YAML::Node n;
  n["num_envs"] = num_envs;
  n["num_threads"] = num_threads;
  n["thread_spin_us"] = thread_spin_us;
  n["fixed_chunks"] = fixed_chunks;
  n["seed"] = seed;
  n["dt"] = dt;
  n["solver_iterations"] = solver_iterations;
  n["deep_contact_iterations"] = deep_contact_iterations;
  n["deep_contact_depth"] = deep_contact_depth;
  n["deep_contact_on_impact"] = deep_contact_on_impact;
  n["refine_depth"] = refine_depth;
  n["refine_substeps"] = refine_substeps;
  n["solver_sor"] = solver_sor;
  n["substeps"] = substeps;
  n["episode_length"] = episode_length;
  n["stagger_episodes"] = stagger_episodes;
  n["erp"] = erp;
  n["cfm"] = cfm;
  YAML::Node g(YAML::NodeType::Sequence);
  for (int a = 0; a < 3; ++a) g.push_back(gravity[a]);
  n["gravity"] = g;
  n["ground"] = ground;
  n["training_aids"] = training_aids;
  n["strength"] = strength;
  n["calm"] = calm;
  n["robot"]["urdf"] = robot_urdf;
  n["robot"]["yaml"] = robot_yaml;
  n["robot"]["variant"] = robot_variant;
  n["object"]["urdf"] = object_urdf;
  n["object"]["distance"] = range(object_distance_min, object_distance_max);
  n["object"]["bearing"] = range(object_bearing_min, object_bearing_max);
  n["object"]["anchor"] = object_anchor;
  n["start"]["supine"] = supine_start;
  n["start"]["fix_root"] = fix_root;
  n["start"]["moving_joints"] = moving_joints;
  n["start"]["joint_range_fraction"] = joint_range_fraction;
  n["start"]["poses_file"] = start_poses_file;
  n["start"]["own_min_height"] = own_min_height;
  n["start"]["own_upright_cos"] = own_upright_cos;
  if (!start_mix.empty()) {
    for (const auto& p : start_mix) n["start"]["mix"][p.name] = p.weight;
  }
  n["assist"]["link"] = assist.link;
  n["assist"]["fraction"] = assist.fraction;
  n["assist"]["upright_cos"] = assist.upright_cos;
  n["joint"]["stiffness"] = joint_stiffness;
  n["joint"]["hold_damping"] = hold_damping;
  n["joint"]["stop_erp"] = stop_erp;
  n["joint"]["stop_cfm"] = stop_cfm;
  const auto& k = contact;
  n["contact"]["surface_layer"] = k.surface_layer;
  n["contact"]["contact_offset"] = k.contact_offset;
  n["contact"]["max_correcting_vel"] = k.max_correcting_vel;
  n["contact"]["bounce"] = k.bounce;
  n["contact"]["bounce_velocity"] = k.bounce_velocity;
  n["contact"]["friction"] = k.friction;
  n["contact"]["stiffness"] = k.stiffness;
  n["contact"]["damping"] = k.damping;
  n["contact"]["max_contacts"] = k.max_contacts;
  n["contact"]["capsule_box_end_points"] = k.capsule_box_end_points;
  n["bounds"]["position"] = max_position;
  n["bounds"]["linear_velocity"] = max_linear_velocity;
  n["bounds"]["angular_velocity"] = max_angular_velocity;
  const auto& r = randomization;
  n["randomization"]["enabled"] = r.enabled;
  n["randomization"]["observation_noise_variance"] = r.observation_noise_variance;
  n["randomization"]["action_noise_variance"] = r.action_noise_variance;
  n["randomization"]["gravity_variance"] = r.gravity_variance;
  n["randomization"]["joint_limit_variance"] = r.joint_limit_variance;
  n["randomization"]["mass_scale"] = range(r.mass_scale_min, r.mass_scale_max);
  n["randomization"]["friction_scale"] = range(r.friction_scale_min, r.friction_scale_max);
  n["randomization"]["damping_stiffness_scale"] = range(r.damping_scale_min, r.damping_scale_max);
  return n;
}

void loadStartPoses(const std::string& file, std::vector<StartPose>& mix) {
  const YAML::Node y = loadYamlFile(file);
  if (!y.IsMap()) throw ConfigError(file + ": expected a map of postures (NAME: {root_pitch, joints})");
  for (auto& p : mix) {
    if (p.name == kOwnStartPose) continue;  // states of the env's own rollouts, not a scripted posture
    const YAML::Node n = y[p.name];
    if (!n) {
      std::string have;
      for (const auto& kv : y) have += " " + kv.first.as<std::string>();
      throw ConfigError("start.mix: no posture '" + p.name + "' in " + file + " (it has:" + have + ")");
    }
    const std::string w = file + "." + p.name;
    checkKnownKeys(n, {"root_pitch", "joints", "joint_range_fraction"}, w);
    p.root_pitch = yamlGetOr<double>(n, "root_pitch", 0.0, w);
    p.joint_range_fraction = yamlGetOr<double>(n, "joint_range_fraction", -1.0, w);
    if (n["joint_range_fraction"] && !(p.joint_range_fraction >= 0 && p.joint_range_fraction <= 1)) {
      throw ConfigError(w + ".joint_range_fraction: expected a share of each joint range in [0, 1], got " +
                        std::to_string(p.joint_range_fraction));
    }
    p.joints.clear();
    if (const YAML::Node j = n["joints"]) {
      if (!j.IsMap()) throw ConfigError(w + ".joints: expected a map of joint: angle (rad)");
      for (const auto& kv : j) p.joints.emplace_back(kv.first.as<std::string>(), yamlGet<double>(j, kv.first.as<std::string>(), w + ".joints"));
    }
  }
}

}  // namespace humanoid_skills::sim
