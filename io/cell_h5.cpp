#include "io/cell_h5.hpp"

#include <type_traits>

#include "io/input_error.hpp"

namespace robotour {

namespace {

constexpr const char* kGroup = "cell";

void append(std::vector<double>& out, const Vec3& v) { out.insert(out.end(), v.data(), v.data() + 3); }
// Row after row, as h5py shows a [3, 3] matrix.
void append(std::vector<double>& out, const Mat3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
}
std::vector<double> values(const JointVec& v) { return {v.data(), v.data() + v.size()}; }

// One row of a shape table: its kind, three parameters (box: the edge lengths; cylinder: radius,
// length; sphere: radius) and, for a mesh, its vertices and triangles.
struct ShapeRow {
  std::string kind;
  Vec3 parameters = Vec3::Zero();
  const TriangleMesh* mesh = nullptr;
};

ShapeRow shape_row(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> ShapeRow {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box>) return {"box", s.size, nullptr};
        else if constexpr (std::is_same_v<S, Cylinder>) return {"cylinder", Vec3(s.radius, s.length, 0.0), nullptr};
        else if constexpr (std::is_same_v<S, Sphere>) return {"sphere", Vec3(s.radius, 0.0, 0.0), nullptr};
        else return {"mesh", Vec3::Zero(), s.get()};
      },
      shape);
}

// A table of shapes: name, kind, parameters [n, 3], rotation [n, 3, 3], translation [n, 3], body
// [n] and mesh [n] (the index into meshes/, −1 for the primitives), meshes/<i>/vertices [v, 3]
// and meshes/<i>/triangles [t, 3].
struct ShapeTable {
  std::vector<std::string> name, kind;
  std::vector<double> parameters, rotation, translation;
  std::vector<std::int32_t> body, mesh;
  std::vector<const TriangleMesh*> meshes;

  void add(const std::string& n, const Shape& shape, const Pose& pose, int body_index) {
    const ShapeRow row = shape_row(shape);
    name.push_back(n);
    kind.push_back(row.kind);
    append(parameters, row.parameters);
    append(rotation, pose.rotation);
    append(translation, pose.translation);
    body.push_back(body_index);
    mesh.push_back(row.mesh ? static_cast<std::int32_t>(meshes.size()) : -1);
    if (row.mesh) meshes.push_back(row.mesh);
  }

  void write(h5::Group& g) const {
    const std::size_t n = name.size();
    g.write("name", name);
    g.write("kind", kind);
    g.write("parameters", parameters, {n, 3});
    g.write("rotation", rotation, {n, 3, 3});
    g.write("translation", translation, {n, 3});
    g.write("body", body);
    g.write("mesh", mesh);
    h5::Group all = g.create_group("meshes");
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      h5::Group m = all.create_group(std::to_string(i));
      std::vector<double> v;
      for (const Vec3& x : meshes[i]->vertices) append(v, x);
      std::vector<std::int32_t> t;
      for (const auto& tri : meshes[i]->triangles) t.insert(t.end(), tri.begin(), tri.end());
      m.write("vertices", v, {meshes[i]->vertices.size(), 3});
      m.write("triangles", t, {meshes[i]->triangles.size(), 3});
      m.set_attribute("closed", meshes[i]->closed ? 1 : 0);
      m.set_attribute("source", meshes[i]->source);
    }
  }
};

void write_chain(h5::Group& cell, const RobotModel& model) {
  const std::size_t dof = static_cast<std::size_t>(model.dof());
  h5::Group joints = cell.create_group("joints");
  std::vector<std::string> name;
  std::vector<double> origin, rotation, axis, mass, com, inertia;
  for (const JointModel& j : model.joints) {
    name.push_back(j.name);
    append(origin, j.origin);
    append(rotation, j.rotation);
    append(axis, j.axis);
    mass.push_back(j.link.mass);
    append(com, j.link.com);
    append(inertia, j.link.inertia);
  }
  joints.write("name", name);
  joints.write("origin", origin, {dof, 3});
  joints.write("rotation", rotation, {dof, 3, 3});
  joints.write("axis", axis, {dof, 3});
  joints.write("mass", mass);
  joints.write("com", com, {dof, 3});
  joints.write("inertia", inertia, {dof, 3, 3});
  joints.write("torque_limit", values(model.torque_limits));
  joints.write("velocity_limit", values(model.velocity_limits));
  joints.write("lower", values(model.lower));
  joints.write("upper", values(model.upper));
  joints.write("viscous", values(model.viscous));
  joints.write("coulomb", values(model.coulomb));
  std::vector<double> tip, guarded, gravity;
  append(tip, model.tip);
  for (const Vec3& g : model.guarded_points) append(guarded, g);
  append(gravity, model.gravity);
  cell.write("tip", tip);
  cell.write("guarded_points", guarded, {model.guarded_points.size(), 3});
  cell.set_attribute("gravity", gravity);
  cell.set_attribute("payload", model.payload);
}

void write_planes(h5::Group& cell, const std::vector<PlaneObstacle>& planes) {
  h5::Group g = cell.create_group("planes");
  std::vector<double> point, normal, clearance;
  for (const PlaneObstacle& p : planes) {
    append(point, p.point);
    append(normal, p.normal);
    clearance.push_back(p.clearance);
  }
  g.write("point", point, {planes.size(), 3});
  g.write("normal", normal, {planes.size(), 3});
  g.write("clearance", clearance);
}

Vec3 vec3(const std::vector<double>& v, std::size_t row) { return {v[3 * row], v[3 * row + 1], v[3 * row + 2]}; }
Mat3 mat3(const std::vector<double>& v, std::size_t row) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = v[9 * row + 3 * r + c];
  return m;
}

}  // namespace

void write_cell_group(h5::Group& file, const RobotModel& model, const Cell& cell) {
  h5::Group g = file.create_group(kGroup);
  g.set_attribute("robot", model.name);
  g.set_attribute("dof", model.dof());
  g.set_attribute("fingerprint", model.fingerprint());
  g.set_attribute("base_body", kBaseBody);
  write_chain(g, model);
  write_planes(g, cell.planes);
  ShapeTable obstacles, links;
  for (const CellObstacle& o : cell.obstacles) obstacles.add(o.name, o.shape, o.pose, kBaseBody);
  for (const LinkShape& l : cell.links) links.add(l.link, l.shape, l.pose, l.body);
  h5::Group og = g.create_group("obstacles");
  obstacles.write(og);
  h5::Group lg = g.create_group("links");
  links.write(lg);
}

RobotModel read_cell_model(const h5::Group& file, const std::string& path) {
  if (!file.has(kGroup))
    throw InputError(path, "/cell", "missing: the file was written by an earlier robotour; rerun the job to write it");
  try {
    const h5::Group cell = file.open_group(kGroup);
    const h5::Group joints = cell.open_group("joints");
    const int dof = cell.int_attribute("dof");
    RobotModel model = RobotModel::with_dof(dof);
    model.name = cell.string_attribute("robot");
    const auto name = joints.read_string("name").data;
    const auto origin = joints.read_double("origin").data, rotation = joints.read_double("rotation").data;
    const auto axis = joints.read_double("axis").data, mass = joints.read_double("mass").data;
    const auto com = joints.read_double("com").data, inertia = joints.read_double("inertia").data;
    const std::size_t n = static_cast<std::size_t>(dof);
    if (name.size() != n || origin.size() != 3 * n || rotation.size() != 9 * n || axis.size() != 3 * n ||
        mass.size() != n || com.size() != 3 * n || inertia.size() != 9 * n)
      throw InputError(path, "/cell/joints", "the joint datasets do not hold dof = " + std::to_string(dof) + " rows");
    for (std::size_t j = 0; j < n; ++j) {
      JointModel& jm = model.joints[j];
      jm.name = name[j];
      jm.origin = vec3(origin, j);
      jm.rotation = mat3(rotation, j);
      jm.axis = vec3(axis, j);
      jm.link.mass = mass[j];
      jm.link.com = vec3(com, j);
      jm.link.inertia = mat3(inertia, j);
    }
    auto joint_vec = [&](const char* dataset) {
      const auto v = joints.read_double(dataset).data;
      if (v.size() != n) throw InputError(path, std::string("/cell/joints/") + dataset, "expected dof values");
      return JointVec(Eigen::Map<const Eigen::VectorXd>(v.data(), dof));
    };
    model.torque_limits = joint_vec("torque_limit");
    model.velocity_limits = joint_vec("velocity_limit");
    model.lower = joint_vec("lower");
    model.upper = joint_vec("upper");
    model.viscous = joint_vec("viscous");
    model.coulomb = joint_vec("coulomb");
    const auto tip = cell.read_double("tip").data;
    const auto guarded = cell.read_double("guarded_points").data;
    const auto gravity = cell.double_array_attribute("gravity");
    if (tip.size() != 3 || gravity.size() != 3 || guarded.size() % 3 != 0)
      throw InputError(path, "/cell", "tip, gravity or guarded_points is not made of 3-vectors");
    model.tip = vec3(tip, 0);
    model.gravity = vec3(gravity, 0);
    for (std::size_t i = 0; i < guarded.size() / 3; ++i) model.guarded_points.push_back(vec3(guarded, i));
    model.payload = cell.double_attribute("payload");
    if (model.fingerprint() != cell.string_attribute("fingerprint"))
      throw InputError(path, "/cell", "the robot model read back differs from the one the run used (fingerprint)");
    return model;
  } catch (const h5::Error& e) {
    throw InputError(path, "/cell", e.what());
  } catch (const ModelError& e) {
    throw InputError(path, "/cell", e.what());
  }
}

}  // namespace robotour
