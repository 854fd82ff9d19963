// Rendering into numpy arrays: a Camera (position and look-at, or intrinsics and a pose in the OpenCV convention),
// a Renderer of a Model (and free bodies) at given joint values or link poses, and the Image it returns: rgb
// (H, W, 3) uint8, depth (H, W) float32 in metres, labels (H, W) uint16, shown in Jupyter as a PNG.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include "image/png.h"
#include "io/atomic_file.h"
#include "python/src/bindings.h"
#include "render/camera.h"
#include "render/camera_json.h"
#include "render/framing.h"
#include "render/renderer.h"
#include "robot/kinematics/kinematics.h"

namespace pyrobosandbox {
namespace {

struct PyImage {
  image::RgbImage colour;
  image::Image16 depth, labels;  // empty when not asked for
  robot::Pose X_CW;
  Eigen::Matrix3d K;
  std::string camera_json;  // the camera JSON the CLI writes beside its images (render/camera_json.h)
};

struct PyRenderer {
  std::shared_ptr<PyModel> model;
  std::atomic<bool> busy{false};  // drawing in some thread (the GIL is released meanwhile)
  std::unique_ptr<render::Renderer> renderer;
  std::vector<std::string> body_names;
  std::vector<world::BodyDef> props;
  std::unique_ptr<robot::KinematicsData> kinematics;
  render::Frame frame;
};

Eigen::Matrix3d intrinsics(const render::Camera& c) {
  Eigen::Matrix3d K;
  K << c.fx(), 0, c.cx(), 0, c.fy(), c.cy(), 0, 0, 1;
  return K;
}

// the link poses to draw: given as a dict name -> Pose, or FK at q with the root at base
std::vector<robot::Pose> linkPosesFor(PyRenderer& r, const py::object& q, const py::object& link_poses,
                                      const py::object& base) {
  const robot::Model& model = *r.model->model;
  if (!link_poses.is_none()) {
    if (!q.is_none()) throw py::value_error("render: give q or link_poses, not both");
    const auto poses = castArg<std::map<std::string, robot::Pose>>(link_poses, "link_poses",
                                                                    "a dict of link name to robosandbox.Pose");
    std::vector<robot::Pose> X(model.links().size());
    for (std::size_t i = 0; i < X.size(); ++i) {
      const auto it = poses.find(model.links()[i].name);
      if (it == poses.end()) throw py::value_error("link_poses: no pose for link '" + model.links()[i].name + "'");
      X[i] = it->second;
    }
    return X;
  }
  Eigen::VectorXd qv =
      q.is_none() ? model.neutralConfiguration() : castArg<Eigen::VectorXd>(q, "q", "a 1-D array of joint values");
  checkJointVector(model, qv, "q");
  if (!r.kinematics) r.kinematics = std::make_unique<robot::KinematicsData>(model);
  r.kinematics->X_WR = poseArg(base, "base");
  robot::forwardKinematics(model, qv, *r.kinematics);
  return r.kinematics->X_WL;
}

py::array_t<std::uint8_t> rgbArray(const image::RgbImage& im) {
  py::array_t<std::uint8_t> a({im.height, im.width, 3});
  std::copy(im.pixels.begin(), im.pixels.end(), a.mutable_data());
  return a;
}

// a renderer of `model` with the options of the Renderer constructor
std::unique_ptr<PyRenderer> makeRenderer(const std::shared_ptr<PyModel>& model, bool shadows, int samples,
                                         const py::object& ground, const py::list& bodies) {
  render::RenderOptions o;
  o.shadows = shadows;
  o.samples = samples;
  o.robot_folder = modelArg(model, "Renderer: model")->folder;
  if (py::isinstance<py::bool_>(ground))
    o.ground = ground.cast<bool>();
  else if (!ground.is_none())
    o.ground_height = castArg<double>(ground, "ground", "True, False, None or a height in m");
  else
    o.ground = false;
  std::vector<world::BodyDef> props;
  auto r = std::make_unique<PyRenderer>();
  for (const py::handle& b : bodies) {
    if (!py::isinstance<py::dict>(b))
      throw py::type_error("bodies: expected a list of dicts, got a " + typeName(b) + " in it");
    const py::dict d = b.cast<py::dict>();
    world::BodyDef p;
    if (!d.contains("name")) throw py::value_error("bodies: every body needs a 'name'");
    p.name = castArg<std::string>(d["name"], "bodies: name", "a string");
    const std::string shape = d.contains("shape") ? castArg<std::string>(d["shape"], "bodies: shape", "a string") : "box";
    const double radius = d.contains("radius") ? castArg<double>(d["radius"], "bodies: radius", "a number") : 0.1;
    const double length = d.contains("length") ? castArg<double>(d["length"], "bodies: length", "a number") : 0.2;
    const py::object size = d.contains("size") ? py::object(d["size"]) : py::object(py::make_tuple(0.2, 0.2, 0.2));
    try {
      p.geometry = bodyGeometry(shape, size, radius, length);
    } catch (const py::value_error& e) {
      throw py::value_error("body '" + p.name + "': " + e.what());
    }
    if (d.contains("color")) {
      const auto c = castArg<std::vector<double>>(d["color"], "bodies: color", "3 or 4 numbers");
      if (c.size() != 3 && c.size() != 4) throw py::value_error("body '" + p.name + "': color: expected 3 or 4 values");
      p.rgba = Eigen::Vector4d(c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0);
    }
    r->body_names.push_back(p.name);
    props.push_back(p);
  }
  r->model = model;
  r->renderer = std::make_unique<render::Renderer>(*model->model, props, o);
  r->props = std::move(props);
  return r;
}

// draws the robot at q or link_poses and the bodies at body_poses from `camera`, or from a camera of width x height
// pixels that frames what is drawn
PyImage renderImage(PyRenderer& r, const std::optional<render::Camera>& camera, const py::object& q,
                  const py::object& link_poses, const py::object& base, const py::object& body_poses, bool depth,
                  bool labels, int width, int height) {
  const std::vector<robot::Pose> X_WL = linkPosesFor(r, q, link_poses, base);
  std::vector<robot::Pose> X_WB;
  if (!body_poses.is_none()) {
    const auto poses = castArg<std::map<std::string, robot::Pose>>(body_poses, "body_poses",
                                                                  "a dict of body name to robosandbox.Pose");
    for (const std::string& name : r.body_names) {
      const auto it = poses.find(name);
      if (it == poses.end()) throw py::value_error("body_poses: no pose for body '" + name + "'");
      X_WB.push_back(it->second);
    }
  } else if (!r.body_names.empty()) {
    throw py::value_error("body_poses: expected the poses of " + std::to_string(r.body_names.size()) +
                          " bodies, got none");
  }
  render::Camera cam = camera ? *camera : [&] {
    render::Aabb box = r.renderer->bounds(X_WL, X_WB);
    if (box.empty()) box.extend(Eigen::Vector3d::Zero());
    render::FramingDef framing;
    framing.width = width, framing.height = height;
    return render::Camera::create(render::frameBox(box, framing));
  }();
  render::RenderOutputs outputs;
  outputs.depth = depth, outputs.labels = labels;
  if (r.busy.exchange(true)) throw std::runtime_error("Renderer: it is drawing in another thread");
  try {
    py::gil_scoped_release release;
    r.renderer->render(X_WL, X_WB, cam, outputs, r.frame);
  } catch (...) {
    r.busy.store(false);
    throw;
  }
  r.busy.store(false);
  PyImage out;
  out.colour = r.frame.colour;
  if (depth) out.depth = r.frame.depth;
  if (labels) out.labels = r.frame.labels;
  out.X_CW = cam.X_CW();
  out.K = intrinsics(cam);
  out.camera_json = render::cameraJson(cam, *r.model->model, r.props);
  return out;
}

}  // namespace

void bindRendering(py::module_& m) {
  const world::CameraDef kDefaultCamera;
  const auto listOf = [](const Eigen::Vector3d& v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
  py::class_<render::Camera>(m, "Camera",
                             "A pinhole camera in the world (metres, degrees): square pixels, principal point at the "
                             "image centre; intrinsics and extrinsics in the OpenCV convention (x right, y down, z "
                             "forward).")
      .def(py::init([](const py::object& position, const py::object& look_at, double fov, int width, int height,
                       const py::object& up, double near, double far) {
             render::CameraDef d;
             d.position = vector3(position, "position");
             d.look_at = vector3(look_at, "look_at");
             d.up = vector3(up, "up");
             d.fov_y_deg = fov, d.width = width, d.height = height, d.near_m = near, d.far_m = far;
             return render::Camera::create(d);
           }),
           // the defaults are world::CameraDef's, a scene camera's
           py::arg("position") = listOf(kDefaultCamera.position), py::arg("look_at") = listOf(kDefaultCamera.look_at),
           py::arg("fov") = kDefaultCamera.fov_y_deg, py::arg("width") = kDefaultCamera.width,
           py::arg("height") = kDefaultCamera.height, py::arg("up") = listOf(kDefaultCamera.up),
           py::arg("near") = kDefaultCamera.near_m, py::arg("far") = kDefaultCamera.far_m,
           "A camera at `position` looking at `look_at` with vertical field of view `fov` degrees and an image of "
           "width x height pixels. RuntimeError naming the field for a bad value.")
      .def_static(
          "from_intrinsics",
          [](const Eigen::Matrix3d& K, int width, int height, const robot::Pose& pose, double near, double far) {
            const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
            if (!K.allFinite() || std::abs(K(0, 0) - K(1, 1)) > 1e-9 * K(1, 1) || K(0, 1) != 0 || K(1, 0) != 0 ||
                K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) != 1 || !(K(1, 1) > 0))
              throw py::value_error("K: expected [[f, 0, cx], [0, f, cy], [0, 0, 1]] with square pixels (fx = fy > 0)");
            if (std::abs(K(0, 2) - cx) > 1e-6 || std::abs(K(1, 2) - cy) > 1e-6)
              throw py::value_error("K: the principal point must be the image centre: expected cx = " +
                                    std::to_string(cx) + " and cy = " + std::to_string(cy) + ", got " +
                                    std::to_string(K(0, 2)) + " and " + std::to_string(K(1, 2)));
            render::CameraDef d;
            d.width = width, d.height = height, d.near_m = near, d.far_m = far;
            d.fov_y_deg = 2.0 * std::atan(height / 2.0 / K(1, 1)) * 180.0 / M_PI;
            d.position = pose.p;
            d.look_at = pose.p + pose.R.col(2);  // OpenCV: z forward, y down
            d.up = -pose.R.col(1);
            return render::Camera::create(d);
          },
          py::arg("K"), py::arg("width"), py::arg("height"), py::arg("pose"), py::arg("near") = 0.05,
          py::arg("far") = 500.0,
          "A camera from a 3x3 intrinsic matrix (square pixels, principal point at the centre) and its pose X_WC "
          "in the world with OpenCV axes (x right, y down, z forward).")
      .def_property_readonly("width", &render::Camera::width, "Image width, pixels.")
      .def_property_readonly("height", &render::Camera::height, "Image height, pixels.")
      .def_property_readonly("intrinsic_matrix", &intrinsics, "K, 3x3: [[fx, 0, cx], [0, fy, cy], [0, 0, 1]], pixels.")
      .def_property_readonly("extrinsic_matrix", [](const render::Camera& c) { return c.X_CW().matrix(); },
                             "X_CW, 4x4: world to camera (OpenCV axes): p_C = X_CW p_W.")
      .def_property_readonly("pose", [](const render::Camera& c) { return c.X_CW().inverse(); },
                             "X_WC: the camera's pose in the world (OpenCV axes).")
      .def(
          "project", [](const render::Camera& c, const py::object& p) { return Eigen::Vector3d(c.project(vector3(p, "point"))); },
          py::arg("point"), "(u, v, depth): the pixel of a world point and its depth along the optical axis, m.");

  py::class_<PyImage>(m, "Image", "One render: rgb, and depth and labels when asked for; shows itself in Jupyter.")
      .def_property_readonly("rgb", [](const PyImage& i) { return rgbArray(i.colour); }, "(H, W, 3) uint8.")
      .def_property_readonly(
          "depth",
          [](const PyImage& i) -> py::object {
            if (i.depth.pixels.empty()) return py::none();
            py::array_t<float> a({i.depth.height, i.depth.width});
            float* out = a.mutable_data();
            for (std::size_t k = 0; k < i.depth.pixels.size(); ++k)
              out[k] = static_cast<float>(i.depth.pixels[k] * render::kDepthUnitM);
            return a;
          },
          "(H, W) float32: depth along the optical axis, metres, in steps of 1 mm up to 65.535 m; 0 where nothing "
          "is drawn. None unless asked for.")
      .def_property_readonly(
          "labels",
          [](const PyImage& i) -> py::object {
            if (i.labels.pixels.empty()) return py::none();
            py::array_t<std::uint16_t> a({i.labels.height, i.labels.width});
            std::copy(i.labels.pixels.begin(), i.labels.pixels.end(), a.mutable_data());
            return a;
          },
          "(H, W) uint16: link index + 1 (link_names order), then the free bodies; 0 for ground and background. "
          "None unless asked for.")
      .def_property_readonly("intrinsic_matrix", [](const PyImage& i) { return i.K; }, "The camera's K, 3x3.")
      .def_property_readonly("extrinsic_matrix", [](const PyImage& i) { return i.X_CW.matrix(); },
                             "The camera's X_CW, 4x4.")
      .def_property_readonly(
          "camera", [](const PyImage& i) { return py::module_::import("json").attr("loads")(i.camera_json); },
          "The camera as the JSON the CLI writes beside its images, as a dict: width, height, fx, fy, cx, cy "
          "(pixels), world_to_camera (X_CW, 4x4 rows, metres), depth_unit_m and labels (segmentation value -> name).")
      .def("to_png", [](const PyImage& i) { return py::bytes(image::encodePng(i.colour)); }, "The RGB image as PNG bytes.")
      .def("_repr_png_", [](const PyImage& i) { return py::bytes(image::encodePng(i.colour)); })
      .def(
          "save",
          [](const PyImage& i, const std::string& path) {
            // as Python's own open(path, "w"): the folder must be there (pathlib's mkdir makes one)
            const std::filesystem::path folder = std::filesystem::path(path).parent_path();
            std::error_code ec;
            if (path.empty() || (!folder.empty() && !std::filesystem::is_directory(folder, ec))) {
              py::object error = py::module_::import("builtins").attr("FileNotFoundError")(
                  2, "cannot write the image: no such folder", path);
              PyErr_SetObject(PyExc_FileNotFoundError, error.ptr());
              throw py::error_already_set();
            }
            io::writeFileAtomically(path, image::encodePng(i.colour));
          },
          py::arg("path"), "Writes the RGB image as a PNG file, atomically, into a folder that exists "
          "(FileNotFoundError where it does not).")
      .def("__repr__", [](const PyImage& i) {
        return "<robosandbox.Image " + std::to_string(i.colour.width) + "x" + std::to_string(i.colour.height) + ">";
      });

  py::class_<PyRenderer>(m, "Renderer",
                         "Draws one Model (and optionally free bodies) off-screen with OSMesa. Use from one thread at "
                         "a time.")
      .def(py::init(&makeRenderer),
           py::arg("model").none(false), py::arg("shadows") = true, py::arg("samples") = 4, py::arg("ground") = true,
           py::arg("bodies") = py::list(),
           "A renderer of `model`: shadows, multisampling (1 or 4), ground (True: at z = 0, a height in m, or "
           "False/None: none), and free bodies as dicts (name, shape, size or radius and length, color) drawn at "
           "the body_poses given to render (World.body_definitions() gives a world's).")
      .def(
          "render",
          [](PyRenderer& r, const std::optional<render::Camera>& camera, const py::object& q,
             const py::object& link_poses, const py::object& base, const py::object& body_poses, bool depth,
             bool labels, int width, int height) {
            return renderImage(r, camera, q, link_poses, base, body_poses, depth, labels, width, height);
          },
          py::arg("camera") = py::none(), py::arg("q") = py::none(), py::arg("link_poses") = py::none(),
          py::arg("base") = py::none(), py::arg("body_poses") = py::none(), py::arg("depth") = true,
          py::arg("labels") = true, py::arg("width") = 640, py::arg("height") = 480,
          "Renders the robot at q (FK with the root at `base`) or at link_poses (a dict name -> Pose, e.g. "
          "World.link_poses()), with the bodies at body_poses, from `camera` (None: a camera of width x height "
          "pixels that frames what is drawn). Returns an Image. Releases the GIL while drawing.")
      .def_property_readonly("gl", [](const PyRenderer& r) { return r.renderer->glDescription(); },
                             "The GL renderer and version in use.");

  m.def(
      "render",
      [](const std::shared_ptr<PyModel>& model, const py::object& q, int width, int height,
         const std::optional<render::Camera>& camera, const py::object& link_poses, const py::object& base,
         bool depth, bool labels, bool shadows, int samples, const py::object& ground) {
        const std::unique_ptr<PyRenderer> r = makeRenderer(model, shadows, samples, ground, py::list());
        return renderImage(*r, camera, q, link_poses, base, py::none(), depth, labels, width, height);
      },
      py::arg("model").none(false), py::arg("q") = py::none(), py::arg("width") = 640, py::arg("height") = 480,
      py::arg("camera") = py::none(), py::arg("link_poses") = py::none(), py::arg("base") = py::none(),
      py::arg("depth") = true, py::arg("labels") = true, py::arg("shadows") = true, py::arg("samples") = 4,
      py::arg("ground") = true,
      "Renders `model` once at q (None: the neutral configuration; FK with the root at `base`) or at link_poses, "
      "into an Image of width x height pixels from a camera that frames the robot, or from `camera` (which brings "
      "its own size). The Image has rgb, depth, labels and camera. For many frames, keep a Renderer.");
}

}  // namespace pyrobosandbox
