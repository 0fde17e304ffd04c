#include "io/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <iconv.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/input_error.hpp"
#include "io/stl_reader.hpp"

namespace robotour {

namespace {

// TinyXML (under urdfdom, and in the joint-graph check below) trusts UTF-8 lead bytes: a file
// ending in the first byte of a multi-byte sequence made it read past the end of the text
// (fuzz_urdf: heap-buffer-overflow in TiXmlBase::ReadName). So a URDF must be valid UTF-8, XML's
// default encoding, before TinyXML sees it; glibc's iconv decides what valid is.
// The offset of the first byte that does not start a complete, valid sequence, or npos.
std::size_t first_invalid_utf8(const std::string& text) {
  const iconv_t cd = iconv_open("UTF-8", "UTF-8");
  if (cd == reinterpret_cast<iconv_t>(static_cast<std::intptr_t>(-1)))  // iconv_open's error value
    throw std::runtime_error(std::string("iconv_open UTF-8: ") + std::strerror(errno));
  char* in = const_cast<char*>(text.data());  // iconv's signature; it only reads the input
  std::size_t in_left = text.size();
  std::size_t invalid = std::string::npos;
  std::array<char, 4096> discarded;  // the converted bytes are not needed, only iconv's verdict
  while (in_left > 0) {
    char* out = discarded.data();
    std::size_t out_left = discarded.size();
    if (iconv(cd, &in, &in_left, &out, &out_left) == static_cast<std::size_t>(-1) && errno != E2BIG) {
      invalid = static_cast<std::size_t>(in - text.data());
      break;
    }
  }
  iconv_close(cd);
  return invalid;
}

// x_parent = rotation * x_child + origin.
struct Rigid {
  Mat3 rotation = Mat3::Identity();
  Vec3 origin = Vec3::Zero();
  Rigid then(const Rigid& child) const { return {rotation * child.rotation, rotation * child.origin + origin}; }
};

Vec3 to_vec(const urdf::Vector3& v) { return Vec3(v.x, v.y, v.z); }
Rigid to_rigid(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  return {Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(), to_vec(pose.position)};
}

std::string joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}
std::string num(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

bool rotates(const urdf::Joint& j) { return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS; }

// Collects urdfdom's error messages while it parses (it prints them through console_bridge).
class ErrorCapture : public console_bridge::OutputHandler {
 public:
  ErrorCapture() { console_bridge::useOutputHandler(this); }
  ~ErrorCapture() override { console_bridge::restorePreviousOutputHandler(); }
  ErrorCapture(const ErrorCapture&) = delete;
  ErrorCapture& operator=(const ErrorCapture&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

class Loader {
 public:
  explicit Loader(const UrdfChainSpec& spec) : spec_(spec) {}
  Loader(const Loader&) = delete;
  Loader& operator=(const Loader&) = delete;
  // urdfdom links hold their children (and parent joints) by shared_ptr, so a joint loop in a
  // malformed file (e.g. a joint whose parent is its own child) is a reference cycle that urdfdom
  // never frees (found by fuzz_urdf). Dropping the links' pointers first frees every model.
  ~Loader() {
    if (!urdf_) return;
    for (auto& [name, link] : urdf_->links_) {
      link->child_links.clear();
      link->child_joints.clear();
      link->parent_joint.reset();
    }
  }

  // With `shapes`, load() also collects every <collision> element of the arm into it.
  Loader(const UrdfChainSpec& spec, std::vector<LinkShape>& shapes) : spec_(spec), shapes_(&shapes) {}

  RobotModel load() {
    parse();
    find_chain();
    choose_positioning_joints();
    model_ = RobotModel::with_dof(static_cast<int>(positioning_.size()));
    check_locked_values();
    walk_chain();
    try {
      model_.validate();
    } catch (const ModelError& e) {
      fail("robot", e.what());
    }
    return model_;
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(spec_.file, where, what);
  }

  void parse() {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(spec_.file, ec)) fail("", "URDF file not found");
    std::ifstream in(spec_.file);
    if (!in) fail("", "URDF file cannot be read");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    if (const std::size_t bad = first_invalid_utf8(text); bad != std::string::npos)
      fail("byte " + std::to_string(bad + 1), "not UTF-8 text (a URDF file is XML in UTF-8)");
    check_joint_graph(text);
    ErrorCapture capture;
    urdf_ = urdf::parseURDF(text);
    if (!urdf_) fail("", "not a valid URDF document" + (capture.messages.empty() ? "" : " (" + capture.messages + ")"));
    for (const auto& [name, joint] : urdf_->joints_)
      if (joint->parent_link_name == joint->child_link_name)
        fail("joint '" + name + "'", "connects link '" + joint->child_link_name + "' to itself");
    std::size_t reachable = 0;
    count_links(urdf_->getRoot(), urdf_->links_.size(), reachable);
    if (reachable != urdf_->links_.size())
      fail("", "the joints form a loop: " + std::to_string(urdf_->links_.size() - reachable) +
                   " link(s) cannot be reached from the root link '" + urdf_->getRoot()->name + "'");
  }

  // The joint graph as the file states it, checked before urdfdom builds its tree: urdfdom links
  // a joint loop into a shared_ptr cycle, and when it then rejects the file (two roots, or none)
  // that cycle is lost inside parseURDF where no caller can break it (LeakSanitizer, fuzz_urdf).
  // Malformed XML and joints without parent/child links are left to urdfdom's own messages.
  void check_joint_graph(const std::string& text) const {
    TiXmlDocument doc;
    doc.Parse(text.c_str());
    const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
    if (!robot) return;
    std::map<std::string, std::pair<std::string, std::string>> parent_of;  // child -> (parent, joint)
    for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const TiXmlElement* parent = j->FirstChildElement("parent");
      const TiXmlElement* child = j->FirstChildElement("child");
      const char* name = j->Attribute("name");
      const char* p = parent ? parent->Attribute("link") : nullptr;
      const char* c = child ? child->Attribute("link") : nullptr;
      if (!name || !p || !c) continue;
      if (std::string(p) == c) fail("joint '" + std::string(name) + "'", "connects link '" + std::string(c) + "' to itself");
      const auto [known, added] = parent_of.emplace(c, std::make_pair(p, name));
      if (!added)
        fail("joint '" + std::string(name) + "'", "link '" + std::string(c) + "' already has the parent joint '" +
                                                      known->second.second + "' (a link has one parent)");
    }
    // Walking up from any link must end at a link without a parent within as many steps as there
    // are joints; a walk that comes back to where it started has gone round a loop.
    for (const auto& [start, first] : parent_of) {
      std::string link = first.first;
      for (std::size_t step = 0; step <= parent_of.size(); ++step) {
        if (link == start)
          fail("joint '" + first.second + "'", "the joints form a loop through link '" + start + "'");
        const auto up = parent_of.find(link);
        if (up == parent_of.end()) break;
        link = up->second.first;
      }
    }
  }

  // Counts the links of the tree below `link`, itself included; stops past `limit` (a walk that
  // visits more links than the file has has gone round a loop).
  static void count_links(const urdf::LinkConstSharedPtr& link, std::size_t limit, std::size_t& count) {
    if (!link || count > limit) return;
    ++count;
    for (const auto& child : link->child_links) count_links(child, limit, count);
  }

  urdf::LinkConstSharedPtr link_named(const std::string& name, const std::string& field) const {
    auto link = urdf_->getLink(name);
    if (!link) {
      std::string known;
      for (const auto& [n, l] : urdf_->links_) known += (known.empty() ? "" : ", ") + n;
      fail(field, "link '" + name + "' not found (links: " + known + ")");
    }
    return link;
  }

  // The joints from base_link down to tip_link, base first.
  void find_chain() {
    base_ = spec_.base_link.empty() ? urdf_->getRoot() : link_named(spec_.base_link, "base_link");
    if (spec_.tip_link.empty()) {
      urdf::LinkConstSharedPtr link = base_;
      while (!link->child_links.empty()) {
        if (link->child_links.size() > 1)
          fail("tip_link", "not given, and the tree below '" + base_->name + "' branches at link '" + link->name +
                               "': name the tip link");
        link = link->child_links.front();
      }
      tip_ = link;
    } else {
      tip_ = link_named(spec_.tip_link, "tip_link");
    }
    for (urdf::LinkConstSharedPtr link = tip_; link != base_; link = link->getParent()) {
      if (!link->parent_joint)
        fail("tip_link", "link '" + tip_->name + "' is not below base_link '" + base_->name +
                             "': there is no serial chain from base to tip");
      chain_.push_back(link->parent_joint);
    }
    std::reverse(chain_.begin(), chain_.end());
    if (chain_.empty()) fail("tip_link", "tip link and base link are both '" + base_->name + "'");
  }

  int chain_index(const std::string& joint) const {
    for (std::size_t k = 0; k < chain_.size(); ++k)
      if (chain_[k]->name == joint) return static_cast<int>(k);
    return -1;
  }

  void choose_positioning_joints() {
    const std::string chain_text = "the chain from '" + base_->name + "' to '" + tip_->name + "'";
    // Without robot.joints the arm is the first kDefaultJoints revolute joints (a positioning arm,
    // the rest locked); robot.joints names kMinDof..kMaxDof moving joints.
    constexpr std::size_t kDefaultJoints = kMinDof;
    if (spec_.joints.empty()) {
      for (std::size_t k = 0; k < chain_.size() && positioning_.size() < kDefaultJoints; ++k)
        if (rotates(*chain_[k])) positioning_.push_back(static_cast<int>(k));
      if (positioning_.size() != kDefaultJoints)
        fail("joints", chain_text + " has " + std::to_string(positioning_.size()) +
                           " revolute joints; exactly 3 positioning joints are needed (or name 3 to " +
                           std::to_string(kMaxDof) + " moving joints in robot.joints)");
      return;
    }
    if (spec_.joints.size() < static_cast<std::size_t>(kMinDof) || spec_.joints.size() > static_cast<std::size_t>(kMaxDof))
      fail("joints", std::to_string(kMinDof) + " to " + std::to_string(kMaxDof) + " moving joints expected, got " +
                         std::to_string(spec_.joints.size()));
    for (const std::string& name : spec_.joints) {
      if (!urdf_->getJoint(name)) fail("joints", "joint '" + name + "' not found");
      const int k = chain_index(name);
      if (k < 0) fail("joints", "joint '" + name + "' is not on " + chain_text);
      if (!rotates(*chain_[k]))
        fail("joints", "joint '" + name + "' is " + joint_type_name(chain_[k]->type) +
                           "; a positioning joint must be revolute or continuous");
      if (!positioning_.empty() && k <= positioning_.back())
        fail("joints", "list the positioning joints from base to tip: '" + name + "' comes before '" +
                           chain_[positioning_.back()]->name + "' on the chain");
      positioning_.push_back(k);
    }
  }

  bool is_positioning(const std::string& joint) const {
    return std::any_of(positioning_.begin(), positioning_.end(), [&](int k) { return chain_[k]->name == joint; });
  }

  void check_locked_values() const {
    for (const auto& [name, value] : spec_.locked) {
      const auto joint = urdf_->getJoint(name);
      if (!joint) fail("locked", "joint '" + name + "' not found");
      if (is_positioning(name)) fail("locked", "joint '" + name + "' is a positioning joint; it cannot be locked");
      if (joint->type == urdf::Joint::FIXED) fail("locked", "joint '" + name + "' is fixed; it has no value to lock");
      if (!std::isfinite(value)) fail("locked", "joint '" + name + "' needs a finite value");
    }
  }

  // The pose a locked (or fixed) joint adds, after checking its value against its limits.
  Rigid locked_motion(const urdf::Joint& joint) const {
    const auto it = spec_.locked.find(joint.name);
    const double value = it == spec_.locked.end() ? 0.0 : it->second;
    const std::string where = "joint '" + joint.name + "'";
    switch (joint.type) {
      case urdf::Joint::FIXED: return {};
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::PRISMATIC:
        if (joint.limits && (value < joint.limits->lower || value > joint.limits->upper))
          fail(where, "locked at " + num(value) + (it == spec_.locked.end() ? " (the default)" : "") +
                          ", outside its limits [" + num(joint.limits->lower) + ", " +
                          num(joint.limits->upper) + "]; give robot.locked." + joint.name);
        break;
      case urdf::Joint::CONTINUOUS: break;
      default: fail(where, joint_type_name(joint.type) + " joints cannot be part of the arm");
    }
    const Vec3 axis = unit_axis(joint);
    if (joint.type == urdf::Joint::PRISMATIC) return {Mat3::Identity(), axis * value};
    return {Eigen::AngleAxisd(value, axis).toRotationMatrix(), Vec3::Zero()};
  }

  Vec3 unit_axis(const urdf::Joint& joint) const {
    const Vec3 axis = to_vec(joint.axis);
    if (!(axis.norm() > 1e-12) || !axis.allFinite()) fail("joint '" + joint.name + "' axis", "must be a non-zero vector");
    return axis.normalized();
  }

  // The link's mass properties in its own frame, after checking they describe a rigid body.
  LinkInertia body_of(const urdf::Link& link) const {
    LinkInertia body;
    if (!link.inertial) return body;
    const urdf::Inertial& in = *link.inertial;
    const std::string where = "link '" + link.name + "' inertial";
    Mat3 inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!std::isfinite(in.mass) || in.mass < 0.0) fail(where, "mass must be >= 0 kg, got " + num(in.mass));
    if (!inertia.allFinite()) fail(where, "inertia must be finite");
    if (in.mass == 0.0) {
      if (inertia.cwiseAbs().maxCoeff() > 0.0)
        fail(where, "zero mass with a non-zero inertia is no rigid body: give the mass or drop the inertia");
      return body;
    }
    const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(inertia, Eigen::EigenvaluesOnly).eigenvalues();
    if (!(ev.minCoeff() > 0.0)) {
      std::ostringstream msg;
      msg << "inertia is not positive definite (principal moments " << ev[0] << ", " << ev[1] << ", " << ev[2] << ")";
      fail(where, msg.str());
    }
    const Rigid frame = to_rigid(in.origin);
    body.mass = in.mass;
    body.com = frame.origin;
    body.inertia = frame.rotation * inertia * frame.rotation.transpose();
    return body;
  }

  // Lumps a link and, except for the chain's next link, everything hanging below it. Collecting
  // shapes, the links on the base (and what hangs below them) are visited too, for their geometry.
  void lump(const urdf::Link& link, const Rigid& pose, int target, const std::string& next_on_chain) {
    if (shapes_) add_shapes(link, pose, target);
    if (target >= 0)
      model_.joints[target].link.add(body_of(link).transformed(pose.rotation, pose.origin));
    else if (!shapes_)
      return;  // still on the base: it carries no moving body
    for (const auto& joint : link.child_joints) {
      if (joint->child_link_name == next_on_chain) continue;
      const Rigid child_pose = pose.then(to_rigid(joint->parent_to_joint_origin_transform)).then(locked_motion(*joint));
      lump(*urdf_->getLink(joint->child_link_name), child_pose, target, "");
    }
  }

  void set_positioning_joint(int dof, const urdf::Joint& joint, const Rigid& frame) {
    JointModel& j = model_.joints[dof];
    j.name = joint.name;
    j.rotation = frame.rotation;
    j.origin = frame.origin;
    j.axis = unit_axis(joint);
    const std::string where = "joint '" + joint.name + "' limit";
    if (!joint.limits) fail(where, "needs <limit effort=\"...\" velocity=\"...\">: robotour bounds torque and speed");
    const urdf::JointLimits& lim = *joint.limits;
    if (joint.type == urdf::Joint::REVOLUTE) {
      if (!(lim.lower < lim.upper))
        fail(where, "lower (" + num(lim.lower) + ") must be below upper (" + num(lim.upper) + ")");
      model_.lower[dof] = lim.lower;
      model_.upper[dof] = lim.upper;
    }  // continuous: keep RobotModel's "no position limit"
    if (!(lim.effort > 0.0)) fail(where, "effort (the torque limit) must be > 0 N·m, got " + num(lim.effort));
    if (!(lim.velocity > 0.0)) fail(where, "velocity must be > 0 rad/s, got " + num(lim.velocity));
    model_.torque_limits[dof] = lim.effort;
    model_.velocity_limits[dof] = lim.velocity;
  }

  void walk_chain() {
    model_.name = urdf_->getName();
    int dof = -1;  // the positioning joint whose link the current link belongs to (−1: the base)
    Rigid pose;    // the current link's frame in that joint's frame
    if (shapes_) lump(*base_, pose, dof, chain_.front()->child_link_name);  // the base link's own geometry
    for (std::size_t k = 0; k < chain_.size(); ++k) {
      const urdf::Joint& joint = *chain_[k];
      const Rigid at_joint = pose.then(to_rigid(joint.parent_to_joint_origin_transform));
      if (dof + 1 < model_.dof() && static_cast<int>(k) == positioning_[dof + 1]) {
        set_positioning_joint(++dof, joint, at_joint);
        pose = Rigid{};
      } else {
        pose = at_joint.then(locked_motion(joint));
      }
      const std::string next = k + 1 < chain_.size() ? chain_[k + 1]->child_link_name : std::string();
      lump(*urdf_->getLink(joint.child_link_name), pose, dof, next);
    }
    model_.tip = pose.origin;
  }

  // The link's <collision> elements as shapes on body `target` (kBaseBody: the world), placed by
  // the link frame's pose in that body's joint frame.
  void add_shapes(const urdf::Link& link, const Rigid& pose, int target) {
    for (std::size_t k = 0; k < link.collision_array.size(); ++k) {
      const urdf::Collision& c = *link.collision_array[k];
      std::string where = "link '" + link.name + "' collision";
      if (link.collision_array.size() > 1) where += ' ' + std::to_string(k + 1);
      if (!c.geometry) fail(where, "has no <geometry>");
      const Rigid placed = pose.then(to_rigid(c.origin));
      shapes_->push_back({link.name, target < 0 ? kBaseBody : target, shape_of(*c.geometry, where),
                          Pose{placed.rotation, placed.origin}});
    }
  }

  double positive_size(double v, const std::string& where, const std::string& what) const {
    if (!std::isfinite(v) || !(v > 0)) fail(where, what + " must be a finite number > 0 m, got " + num(v));
    return v;
  }

  Shape shape_of(const urdf::Geometry& g, const std::string& where) {
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(g);
        const Vec3 size = to_vec(box.dim);
        for (int a = 0; a < 3; ++a) positive_size(size[a], where + " box", "each size");
        return Box{size};
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cyl = static_cast<const urdf::Cylinder&>(g);
        return Cylinder{positive_size(cyl.radius, where + " cylinder", "radius"),
                        positive_size(cyl.length, where + " cylinder", "length")};
      }
      case urdf::Geometry::SPHERE:
        return Sphere{positive_size(static_cast<const urdf::Sphere&>(g).radius, where + " sphere", "radius")};
      case urdf::Geometry::MESH: return mesh_of(static_cast<const urdf::Mesh&>(g), where + " mesh");
    }
    fail(where, "unknown geometry type");
  }

  // A mesh file: a path relative to the URDF, an absolute path or a file:// URI; ROS package
  // URIs name a package this program has no way to find.
  std::shared_ptr<const TriangleMesh> mesh_of(const urdf::Mesh& mesh, const std::string& where) {
    const std::string& name = mesh.filename;
    namespace fs = std::filesystem;
    const std::string file_scheme = "file://";
    std::string path = name;
    if (name.rfind(file_scheme, 0) == 0) {
      path = name.substr(file_scheme.size());
    } else if (const std::size_t colon = name.find("://"); colon != std::string::npos) {
      fail(where, "the mesh URI '" + name + "' cannot be resolved: robotour has no ROS package path to look '" +
                      name.substr(0, colon + 3) + "' up in; give the mesh as a path relative to the URDF file "
                      "(e.g. meshes/link1.stl) or as a file:// URI with an absolute path");
    }
    if (path.empty()) fail(where, "has an empty filename");
    const fs::path resolved = fs::path(path).is_absolute() ? fs::path(path)
                                                            : (fs::path(spec_.file).parent_path() / path).lexically_normal();
    std::string ext = resolved.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (ext != ".stl")
      fail(where, "'" + name + "': only STL meshes are read; convert it to STL (ASCII or binary)");
    const Vec3 scale = to_vec(mesh.scale);
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(scale[a]) || !(scale[a] > 0)) fail(where, "scale must be finite and > 0 on every axis, got " + num(scale[a]));
    const bool uniform = scale.x() == scale.y() && scale.y() == scale.z();
    const auto key = std::make_pair(resolved.string(), std::array<double, 3>{scale.x(), scale.y(), scale.z()});
    if (const auto known = meshes_.find(key); known != meshes_.end()) return known->second;
    std::shared_ptr<const TriangleMesh> read = read_stl(resolved.string(), uniform ? scale.x() : 1.0);
    if (!uniform) {
      auto stretched = std::make_shared<TriangleMesh>(*read);
      for (Vec3& v : stretched->vertices) v = v.cwiseProduct(scale);
      for (const Vec3& v : stretched->vertices)
        if (!v.allFinite()) fail(where, "a vertex of '" + name + "' times the scale is not finite");
      read = std::move(stretched);
    }
    meshes_.emplace(key, read);
    return read;
  }

  const UrdfChainSpec& spec_;
  std::vector<LinkShape>* shapes_ = nullptr;
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const TriangleMesh>> meshes_;  // read once each
  urdf::ModelInterfaceSharedPtr urdf_;
  urdf::LinkConstSharedPtr base_, tip_;
  std::vector<urdf::JointConstSharedPtr> chain_;
  std::vector<int> positioning_;  // indices into chain_
  RobotModel model_;
};

}  // namespace

RobotModel load_urdf_model(const UrdfChainSpec& spec) { return Loader(spec).load(); }

std::vector<LinkShape> load_urdf_link_shapes(const UrdfChainSpec& spec) {
  std::vector<LinkShape> shapes;
  Loader(spec, shapes).load();
  return shapes;
}

}  // namespace robotour
