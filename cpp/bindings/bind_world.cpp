// Tank, obstacles, collision world and path evaluation.
#include <pybind11/stl.h>

#include <mutex>

#include "common.hpp"
#include "snakeplan/evaluation.hpp"
#include "snakeplan/world.hpp"

namespace snakeplan::py_bind {
namespace {

Mat3 to_mat3(const Array& array, const char* what) {
  if (array.ndim() != 2 || array.shape(0) != 3 || array.shape(1) != 3)
    throw py::value_error(std::string(what) + " must have shape (3, 3)");
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = array.at(r, c);
  return m;
}

Array from_mat3(const Mat3& m) {
  Array out({py::ssize_t{3}, py::ssize_t{3}});
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.mutable_at(r, c) = m(r, c);
  return out;
}

Obstacle checked(Obstacle o) {
  raise_if_error(validate(o));
  return o;
}

py::dict to_dict(const PathEvaluation& e) {
  py::dict d;
  d["status"] = status_name(e.status);
  d["message"] = e.message;
  d["feasible"] = e.feasible;
  d["max_theta"] = e.max_theta;
  d["max_theta_deg"] = rad_to_deg(e.max_theta);
  d["max_theta_step"] = e.max_theta_step;
  d["max_theta_joint"] = e.max_theta_joint;
  d["min_clearance"] = e.min_clearance;
  d["clearance_step"] = e.clearance_step;
  d["clearance_link"] = e.clearance_link;
  d["clearance_obstacle_id"] = e.clearance_obstacle_id;
  d["workspace_violation"] = e.workspace_violation;
  d["workspace_step"] = e.workspace_step;
  d["workspace_link"] = e.workspace_link;
  d["entrance_violation"] = e.entrance_violation;
  d["entrance_step"] = e.entrance_step;
  d["entrance_link"] = e.entrance_link;
  d["max_base_s"] = e.max_base_s;
  d["feed_excess"] = e.feed_excess;
  d["approach_excess"] = e.approach_excess;
  d["approach_target"] = e.approach_target;
  d["approach_angle"] = e.approach_angle;
  d["violation"] = e.violation;
  d["num_poses"] = e.num_poses;
  d["clearance_checks"] = e.clearance_checks;
  return d;
}

PathEvaluation raise_if_invalid(PathEvaluation result) {
  if (result.status != Status::Ok) throw py::value_error(result.message);
  return result;
}

// Keeps the world alive as long as the evaluator (the evaluator holds a pointer to it); the
// mutex serialises Python threads sharing one evaluator (its scratch buffers are not shared).
struct PyEvaluator {
  py::object world_owner;
  PathEvaluator evaluator;
  std::mutex busy;
};

}  // namespace

void bind_world(py::module_& m) {
  py::class_<Tank>(m, "Tank", "Tank box with the entrance hole in its floor (z = min_corner.z).")
      .def(py::init([](const Array& min_corner, const Array& max_corner, const Array& entrance,
                       double entrance_diameter, double wall_clearance) {
             Tank tank{to_vec3(min_corner, "min_corner"), to_vec3(max_corner, "max_corner"),
                       to_vec3(entrance, "entrance"), entrance_diameter, wall_clearance};
             raise_if_error(validate(tank));
             return tank;
           }),
           py::arg("min_corner") = from_vec3(Vec3(-60, -40, 0)), py::arg("max_corner") = from_vec3(Vec3(60, 40, 30)),
           py::arg("entrance") = from_vec3(Vec3::Zero()), py::arg("entrance_diameter") = 10.0,
           py::arg("wall_clearance") = 0.0, "A tank box (raises SnakeplanError naming a bad field).")
      .def_property_readonly("min_corner", [](const Tank& t) { return from_vec3(t.min_corner); })
      .def_property_readonly("max_corner", [](const Tank& t) { return from_vec3(t.max_corner); })
      .def_property_readonly("entrance", [](const Tank& t) { return from_vec3(t.entrance); })
      .def_readonly("entrance_diameter", &Tank::entrance_diameter)
      .def_readonly("wall_clearance", &Tank::wall_clearance)
      .def("interior", [](const Tank& t) {
            const AxisBox box = t.interior();
            return py::make_tuple(from_vec3(box.min_corner), from_vec3(box.max_corner));
          }, "(min_corner, max_corner) of the region the link axes may occupy above the floor: the box shrunk "
             "by wall_clearance at the sides and ceiling, the floor exempt.");

  py::class_<Obstacle>(m, "Obstacle", "An obstacle shape with an id; build it with the static constructors.")
      .def_static("sphere", [](int id, const Array& center, double radius) {
            return checked(Obstacle::sphere(id, to_vec3(center, "center"), radius));
          }, py::arg("id"), py::arg("center"), py::arg("radius"), "A sphere of `radius` about `center`.")
      .def_static("box", [](int id, const Array& center, const Array& half_extents, const Array& rotation) {
            return checked(Obstacle::box(id, to_vec3(center, "center"), to_vec3(half_extents, "half_extents"),
                                         to_mat3(rotation, "rotation")));
          }, py::arg("id"), py::arg("center"), py::arg("half_extents"), py::arg("rotation") = from_mat3(Mat3::Identity()),
          "A box of `half_extents` (local frame) about `center`, turned by `rotation` (local -> world).")
      .def_static("cylinder", [](int id, const Array& center, double radius, double length, const Array& rotation) {
            return checked(Obstacle::cylinder(id, to_vec3(center, "center"), radius, length, to_mat3(rotation, "rotation")));
          }, py::arg("id"), py::arg("center"), py::arg("radius"), py::arg("length"),
          py::arg("rotation") = from_mat3(Mat3::Identity()), "Full height `length` along the local z axis.")
      .def_static("capsule", [](int id, const Array& center, double radius, double length, const Array& rotation) {
            return checked(Obstacle::capsule(id, to_vec3(center, "center"), radius, length, to_mat3(rotation, "rotation")));
          }, py::arg("id"), py::arg("center"), py::arg("radius"), py::arg("length"),
          py::arg("rotation") = from_mat3(Mat3::Identity()), "Straight length `length` along the local z axis.")
      .def_static("mesh", [](int id, const Array& vertices, const std::vector<std::array<int, 3>>& triangles,
                             const Array& center, const Array& rotation) {
            return checked(Obstacle::mesh(id, to_points(vertices, "vertices"), triangles, to_vec3(center, "center"),
                                          to_mat3(rotation, "rotation")));
          }, py::arg("id"), py::arg("vertices"), py::arg("triangles"), py::arg("center") = from_vec3(Vec3::Zero()),
          py::arg("rotation") = from_mat3(Mat3::Identity()), "Triangles over vertices given in the local frame.")
      .def_readonly("id", &Obstacle::id)
      .def_property_readonly("type", [](const Obstacle& o) { return std::string(obstacle_type_name(o.type)); })
      .def_property_readonly("center", [](const Obstacle& o) { return from_vec3(o.center); })
      .def_property_readonly("rotation", [](const Obstacle& o) { return from_mat3(o.rotation); })
      .def_readonly("radius", &Obstacle::radius)
      .def_property_readonly("half_extents", [](const Obstacle& o) { return from_vec3(o.half_extents); })
      .def_readonly("length", &Obstacle::length)
      .def_property_readonly("vertices", [](const Obstacle& o) { return from_points(o.vertices); })
      .def_readonly("triangles", &Obstacle::triangles)
      .def("__repr__", [](const Obstacle& o) {
        return "Obstacle(id=" + std::to_string(o.id) + ", type=" + obstacle_type_name(o.type) + ")";
      });

  m.def("paper_obstacles", &paper_obstacles, "The 42 spheres of Sec. 5 (6 rows x 7, r = 1), ids 0..41.");

  py::class_<CollisionWorld>(m, "CollisionWorld", "Tank + obstacles in an FCL broadphase; thread-safe queries.")
      .def(py::init([](const Tank& tank, std::vector<Obstacle> obstacles, double link_radius, double safety_margin) {
             CollisionWorld world;
             raise_if_error(CollisionWorld::build(tank, std::move(obstacles), link_radius, safety_margin, &world));
             return world;
           }),
           py::arg("tank"), py::arg("obstacles"), py::arg("link_radius"), py::arg("safety_margin") = 0.0,
           "The world of `obstacles` in `tank` for links of `link_radius` kept `safety_margin` away.")
      .def_property_readonly("tank", &CollisionWorld::tank)
      .def_property_readonly("obstacles", &CollisionWorld::obstacles)
      .def_property_readonly("num_obstacles", &CollisionWorld::num_obstacles)
      .def_property_readonly("link_radius", &CollisionWorld::link_radius)
      .def_property_readonly("safety_margin", &CollisionWorld::safety_margin)
      .def_property_readonly("inflation", &CollisionWorld::inflation)
      .def("index_of_id", &CollisionWorld::index_of_id, py::arg("id"), "Index of the obstacle with `id` (-1 if none).")
      .def("link_clearance", [](const CollisionWorld& w, const Array& a, const Array& b, int index) {
            if (index < 0 || index >= w.num_obstacles()) throw py::index_error("obstacle index out of range");
            return w.link_clearance(to_vec3(a, "a"), to_vec3(b, "b"), index);
          }, py::arg("a"), py::arg("b"), py::arg("index"),
          "Signed clearance of the link axis a-b from obstacle `index`'s envelope.")
      .def("link_clearance_fcl", [](const CollisionWorld& w, const Array& a, const Array& b, int index) {
            if (index < 0 || index >= w.num_obstacles()) throw py::index_error("obstacle index out of range");
            return w.link_clearance_fcl(to_vec3(a, "a"), to_vec3(b, "b"), index);
          }, py::arg("a"), py::arg("b"), py::arg("index"), "link_clearance computed by FCL (the cross-check).")
      .def("containment_excess", [](const CollisionWorld& w, const Array& a, const Array& b, const Array& rail) {
            const ContainmentExcess e = w.containment_excess(to_vec3(a, "a"), to_vec3(b, "b"),
                                                             to_vec3(rail, "rail_direction").normalized());
            return py::make_tuple(e.workspace, e.entrance);
          }, py::arg("a"), py::arg("b"), py::arg("rail_direction") = from_vec3(Vec3::UnitZ()),
          "(workspace excess, entrance excess) of the link axis a-b, both >= 0.")
      .def("query_box", [](const CollisionWorld& w, const Array& lo, const Array& hi) {
            std::vector<int> indices;
            w.query_box(to_vec3(lo, "lo"), to_vec3(hi, "hi"), &indices);
            return indices;
          }, py::arg("lo"), py::arg("hi"), "Indices of obstacles whose bounding box meets [lo, hi].");

  py::class_<PathEvaluation>(m, "PathEvaluation", "Objective and constraints of one path (Eq. 12).")
      .def_property_readonly("status", [](const PathEvaluation& e) { return std::string(status_name(e.status)); })
      .def_readonly("message", &PathEvaluation::message)
      .def_readonly("feasible", &PathEvaluation::feasible)
      .def_readonly("max_theta", &PathEvaluation::max_theta, "J (rad)")
      .def_property_readonly("max_theta_deg", [](const PathEvaluation& e) { return rad_to_deg(e.max_theta); })
      .def_readonly("max_theta_step", &PathEvaluation::max_theta_step)
      .def_readonly("max_theta_joint", &PathEvaluation::max_theta_joint)
      .def_readonly("min_clearance", &PathEvaluation::min_clearance)
      .def_readonly("clearance_step", &PathEvaluation::clearance_step)
      .def_readonly("clearance_link", &PathEvaluation::clearance_link)
      .def_readonly("clearance_obstacle_id", &PathEvaluation::clearance_obstacle_id)
      .def_readonly("workspace_violation", &PathEvaluation::workspace_violation)
      .def_readonly("workspace_step", &PathEvaluation::workspace_step)
      .def_readonly("workspace_link", &PathEvaluation::workspace_link)
      .def_readonly("entrance_violation", &PathEvaluation::entrance_violation)
      .def_readonly("entrance_step", &PathEvaluation::entrance_step)
      .def_readonly("entrance_link", &PathEvaluation::entrance_link)
      .def_readonly("max_base_s", &PathEvaluation::max_base_s)
      .def_readonly("feed_excess", &PathEvaluation::feed_excess)
      .def_readonly("approach_excess", &PathEvaluation::approach_excess, "rad beyond the approach tolerance")
      .def_readonly("approach_target", &PathEvaluation::approach_target)
      .def_readonly("approach_angle", &PathEvaluation::approach_angle, "rad")
      .def_readonly("violation", &PathEvaluation::violation)
      .def_readonly("num_poses", &PathEvaluation::num_poses)
      .def_readonly("clearance_checks", &PathEvaluation::clearance_checks)
      .def("to_dict", &to_dict, "The evaluation's fields as a dict (angles also in degrees).")
      .def("reason", &infeasibility_reason, py::arg("manipulator"), py::arg("substeps") = 1,
           "Why the path is not feasible ('' if it is); substeps: the evaluation's poses per portion.")
      .def("__repr__", [](const PathEvaluation& e) {
        return "PathEvaluation(feasible=" + std::string(e.feasible ? "True" : "False") +
               ", max_theta_deg=" + std::to_string(rad_to_deg(e.max_theta)) +
               ", min_clearance=" + std::to_string(e.min_clearance) + ", violation=" + std::to_string(e.violation) + ")";
      });

  py::class_<PyEvaluator>(m, "PathEvaluator", "Reusable evaluator (scratch buffers); one per thread.")
      .def(py::init([](const Manipulator& arm, py::object world, const GuideOptions& guide, int substeps) {
             const CollisionWorld& w = world.cast<const CollisionWorld&>();
             EvaluationOptions options;
             options.substeps = substeps;
             std::unique_ptr<PyEvaluator> out(
                 new PyEvaluator{world, PathEvaluator(arm, w, guide, options), {}});
             raise_if_error(out->evaluator.setup());
             return out;
           }),
           py::arg("manipulator"), py::arg("world"), py::arg("guide") = GuideOptions{}, py::arg("substeps") = 1,
           "An evaluator of paths for `manipulator` in `world`; `substeps` poses per portion.")
      .def("evaluate", [](PyEvaluator& self, const py::object& segments) {
            const BezierChain chain = to_chain(segments);
            PathEvaluation result;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(self.busy);
              result = self.evaluator.evaluate(chain);
            }
            return raise_if_invalid(std::move(result));
          }, py::arg("segments"), "Evaluates one segment (m+1, 3) or a chain; ValueError on invalid input.")
      .def("evaluate_brute_force", [](PyEvaluator& self, const py::object& segments) {
            const BezierChain chain = to_chain(segments);
            GuidePath path;
            raise_if_error(build_guide_path(chain, self.evaluator.manipulator(), self.evaluator.guide_options(), &path));
            PathEvaluation result;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(self.busy);
              result = self.evaluator.evaluate_brute_force(path);
            }
            return raise_if_invalid(std::move(result));
          }, py::arg("segments"), "The same evaluation without pruning (every link against every obstacle).")
      .def_property_readonly("last_joints", [](const PyEvaluator& self) {
            const Points& joints = self.evaluator.last_joints();
            const py::ssize_t stride = self.evaluator.manipulator().num_links + 1;
            Array out({static_cast<py::ssize_t>(joints.size()) / stride, stride, py::ssize_t{3}});
            double* dst = out.mutable_data();
            for (const Vec3& p : joints) { dst[0] = p.x(); dst[1] = p.y(); dst[2] = p.z(); dst += 3; }
            return out;
          }, "Joints of the last evaluated motion (poses, n+1, 3).");

  m.def("evaluate_path", [](const py::object& segments, const Manipulator& arm, const CollisionWorld& world,
                            const GuideOptions& options, int substeps) {
        const BezierChain chain = to_chain(segments);
        EvaluationOptions evaluation;
        evaluation.substeps = substeps;
        PathEvaluation result;
        {
          py::gil_scoped_release release;
          PathEvaluator evaluator(arm, world, options, evaluation);
          result = evaluator.evaluate(chain);
        }
        return raise_if_invalid(std::move(result));
      }, py::arg("segments"), py::arg("manipulator"), py::arg("world"), py::arg("guide") = GuideOptions{},
      py::arg("substeps") = 1,
      "Runs the follow-the-leader motion of the path and measures J and every constraint (GIL released).");
}

}  // namespace snakeplan::py_bind
