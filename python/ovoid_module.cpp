// The `ovoid` Python module (pybind11): ovoid.Ellipsoid, classify, contact, fit and check
// (../shared/DESIGN.md, "Python"). Arrays come in as numpy float64 arrays; the C++ work runs with
// the GIL released; ovoid::InputError (and the option errors of check) become ovoid.Error, a
// ValueError carrying ovoid's message.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "anim/check.h"
#include "anim/report.h"
#include "anim/scene.h"
#include "core/classify.h"
#include "core/classify_batch.h"
#include "core/contact.h"
#include "core/ellipsoid.h"
#include "core/error.h"
#include "core/fit.h"

namespace py = pybind11;

namespace {

using ovoid::Ellipsoid;

// One row of the pair CSV's ellipsoid columns: cx, cy, cz, qw, qx, qy, qz, ra, rb, rc.
constexpr int kColumns = 10;

Ellipsoid ellipsoid_of_row(const double* r) {
  return Ellipsoid(Eigen::Vector3d(r[0], r[1], r[2]), Eigen::Quaterniond(r[3], r[4], r[5], r[6]),
                   Eigen::Vector3d(r[7], r[8], r[9]));
}

/// The ellipsoids of an (n, 10) array; an invalid row is an InputError naming it.
std::vector<Ellipsoid> ellipsoids_of(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& rows, const char* name) {
  if (rows.ndim() != 2 || rows.shape(1) != kColumns) {
    throw ovoid::InputError(std::string("ovoid.classify: ") + name +
                            " must be an (n, 10) array of cx, cy, cz, qw, qx, qy, qz, ra, rb, "
                            "rc (got shape " +
                            (rows.ndim() == 2 ? "(" + std::to_string(rows.shape(0)) + ", " +
                                                    std::to_string(rows.shape(1)) + ")"
                                              : std::to_string(rows.ndim()) + "-dimensional") +
                            ")");
  }
  std::vector<Ellipsoid> out;
  const py::ssize_t n = rows.shape(0);
  out.reserve(static_cast<size_t>(n));
  const double* data = rows.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    try {
      out.push_back(ellipsoid_of_row(data + i * kColumns));
    } catch (const ovoid::InputError& e) {
      throw ovoid::InputError(std::string("ovoid.classify: ") + name + " row " + std::to_string(i) +
                              ": " + e.what());
    }
  }
  return out;
}

std::vector<std::string> classify_arrays(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& b) {
  const std::vector<Ellipsoid> ea = ellipsoids_of(a, "a"), eb = ellipsoids_of(b, "b");
  if (ea.size() != eb.size()) {
    throw ovoid::InputError("ovoid.classify: a has " + std::to_string(ea.size()) + " rows and b " +
                            std::to_string(eb.size()));
  }
  std::vector<ovoid::ClassifyResult> results(ea.size());
  {
    py::gil_scoped_release release;
    ovoid::classify_batch(ea.data(), eb.data(), ea.size(), results.data());
  }
  std::vector<std::string> words;
  words.reserve(results.size());
  for (const ovoid::ClassifyResult& r : results) words.emplace_back(ovoid::to_string(r.relation));
  return words;
}

py::dict contact_dict(const Ellipsoid& a, const Ellipsoid& b) {
  ovoid::Contact c;
  {
    py::gil_scoped_release release;
    c = ovoid::contact(a, b);
  }
  py::dict d;
  d["scale"] = c.scale;
  d["lambda"] = c.lambda;
  d["point"] = std::vector<double>{c.point.x(), c.point.y(), c.point.z()};
  d["normal"] = std::vector<double>{c.normal.x(), c.normal.y(), c.normal.z()};
  d["depth"] = c.depth;
  d["iterations"] = c.iterations;
  d["converged"] = c.converged;
  return d;
}

py::dict fit_points(const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                    const std::string& method_name) {
  if (points.ndim() != 2 || points.shape(1) != 3) {
    throw ovoid::InputError("ovoid.fit: points must be an (n, 3) array");
  }
  const std::optional<ovoid::FitMethod> method = ovoid::parse_fit_method(method_name);
  if (!method) {
    throw ovoid::InputError("ovoid.fit: unknown method '" + method_name +
                            "' (covariance-vertices, hull, weighted, hull-surface, mvee)");
  }
  std::vector<Eigen::Vector3d> p(static_cast<size_t>(points.shape(0)));
  for (size_t i = 0; i < p.size(); ++i) {
    p[i] = Eigen::Vector3d(points.at(i, 0), points.at(i, 1), points.at(i, 2));
  }
  std::optional<ovoid::FitResult> r;
  {
    py::gil_scoped_release release;
    r = ovoid::fit(*method, p, {});
  }
  const Ellipsoid& e = r->ellipsoid;
  py::dict d;
  d["method"] = ovoid::to_string(r->method);
  d["ellipsoid"] = e;
  d["center"] = std::vector<double>{e.center().x(), e.center().y(), e.center().z()};
  d["rotation"] = std::vector<double>{e.orientation().w(), e.orientation().x(), e.orientation().y(),
                                      e.orientation().z()};
  d["radii"] = std::vector<double>{e.radii().x(), e.radii().y(), e.radii().z()};
  d["volume"] = r->volume;
  d["iterations"] = r->iterations;
  d["converged"] = r->converged;
  return d;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

/// A frames option: "A:B" or a pair (A, B), 0-based and inclusive.
void set_frames(ovoid::anim::CheckOptions& options, const py::handle& value) {
  int first = 0, last = 0;
  if (py::isinstance<py::str>(value)) {
    const std::string text = value.cast<std::string>();
    const size_t colon = text.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument(text);
      size_t used = 0;
      first = std::stoi(text.substr(0, colon), &used);
      last = std::stoi(text.substr(colon + 1));
    } catch (const std::exception&) {
      throw ovoid::InputError("ovoid.check: frames: expected 'A:B' with frame numbers >= 0 (got '" +
                              text + "')");
    }
  } else {
    const std::vector<int> pair = value.cast<std::vector<int>>();
    if (pair.size() != 2) throw ovoid::InputError("ovoid.check: frames: expected (A, B)");
    first = pair[0];
    last = pair[1];
  }
  if (first < 0 || last < first) {
    throw ovoid::InputError("ovoid.check: frames: expected 0 <= A <= B (got " +
                            std::to_string(first) + ":" + std::to_string(last) + ")");
  }
  options.first_frame = first;
  options.last_frame = last;
}

/// The results of checking `path` under ovoid.check's options: animation (name, index or "all"),
/// frames ("A:B" or (A, B)), fps, tolerance, clearance, proxies — the CLI's options of the same
/// names. `make` turns them into text with the GIL released.
template <class Make>
std::string check_text(const std::string& path, const py::kwargs& kwargs, Make make) {
  ovoid::anim::CheckOptions options;
  std::string animation;
  for (const auto& item : kwargs) {
    const std::string key = item.first.cast<std::string>();
    const py::handle value = item.second;
    auto number = [&](const char* what) {
      const double x = value.cast<double>();
      if (!std::isfinite(x)) throw ovoid::InputError("ovoid.check: " + key + ": " + what);
      return x;
    };
    if (key == "animation") {
      animation = py::str(value).cast<std::string>();
    } else if (key == "frames") {
      set_frames(options, value);
    } else if (key == "fps") {
      options.fps = number("must be > 0");
      if (!(options.fps > 0)) throw ovoid::InputError("ovoid.check: fps: must be > 0");
    } else if (key == "tolerance") {
      options.tolerance = number("must be >= 0");
      if (!(options.tolerance >= 0))
        throw ovoid::InputError("ovoid.check: tolerance: must be >= 0");
    } else if (key == "clearance") {
      options.clearance = number("must be > 0");
      if (!(options.clearance > 0)) throw ovoid::InputError("ovoid.check: clearance: must be > 0");
    } else if (key == "proxies") {
      options.proxies = value.cast<bool>();
    } else {
      throw ovoid::InputError("ovoid.check: unknown option '" + key +
                              "' (animation, frames, fps, tolerance, clearance, proxies)");
    }
  }
  std::string text;
  {
    py::gil_scoped_release release;
    const bool is_scene = lower_extension(path) == ".json";
    if (is_scene && !animation.empty()) {
      throw ovoid::InputError("ovoid.check: " + path +
                              " is a scene file: name each character's animation in it "
                              "('animation')");
    }
    const std::vector<ovoid::anim::Scene> scenes =
        is_scene ? std::vector<ovoid::anim::Scene>{ovoid::anim::load_scene(path)}
                 : ovoid::anim::scenes_from_clip(path, animation);
    std::vector<ovoid::anim::CheckResult> results;
    for (const ovoid::anim::Scene& scene : scenes) {
      results.push_back(ovoid::anim::check_scene(scene, options));
    }
    text = make(results, path, options.clearance);
  }
  return text;
}

/// ovoid.check(path, **options): the document `ovoid check PATH --json` writes, as a dict.
py::object check_file(const std::string& path, const py::kwargs& kwargs) {
  const std::string text = check_text(
      path, kwargs,
      [](const std::vector<ovoid::anim::CheckResult>& results, const std::string& p,
         double clearance) { return ovoid::anim::file_report_json(results, p, clearance).dump(); });
  return py::module_::import("json").attr("loads")(text);
}

/// ovoid.check_lines(path, **options): the lines `ovoid check PATH --json-lines` writes for the
/// file (one report per animation), without their newlines, the same bytes.
py::list check_lines(const std::string& path, const py::kwargs& kwargs) {
  const std::string text = check_text(
      path, kwargs,
      [](const std::vector<ovoid::anim::CheckResult>& results, const std::string& p,
         double clearance) {
        std::string lines;
        for (const ovoid::anim::CheckResult& r : results)
          lines += ovoid::anim::json_line(ovoid::anim::report_json(r, p, clearance)) + "\n";
        return lines;
      });
  py::list out;
  std::size_t begin = 0;
  for (std::size_t end = text.find('\n'); end != std::string::npos;
       begin = end + 1, end = text.find('\n', begin)) {
    out.append(py::str(text.substr(begin, end - begin)));
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_ovoid, m) {
  m.doc() = "ovoid: certified ellipsoid collision tests and the clip checker (DESIGN.md, 'Python')";
  static py::exception<ovoid::InputError> error(m, "Error", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ovoid::InputError& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });

  py::class_<Ellipsoid>(m, "Ellipsoid",
                        "A placed ellipsoid: centre, quaternion (w, x, y, z; "
                        "need not be unit), semi-axes > 0")
      .def(py::init([](const Eigen::Vector3d& center, const Eigen::Vector4d& rotation,
                       const Eigen::Vector3d& radii) {
             return Ellipsoid(
                 center, Eigen::Quaterniond(rotation(0), rotation(1), rotation(2), rotation(3)),
                 radii);
           }),
           py::arg("center"), py::arg("rotation") = Eigen::Vector4d(1, 0, 0, 0), py::arg("radii"))
      .def_property_readonly("center",
                             [](const Ellipsoid& e) { return Eigen::Vector3d(e.center()); })
      .def_property_readonly("rotation",
                             [](const Ellipsoid& e) {
                               const Eigen::Quaterniond& q = e.orientation();
                               return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
                             })
      .def_property_readonly("radii", [](const Ellipsoid& e) { return Eigen::Vector3d(e.radii()); })
      .def_property_readonly("volume", &Ellipsoid::volume)
      .def("__repr__", [](const Ellipsoid& e) {
        return "ovoid.Ellipsoid(center=" +
               py::repr(py::cast(Eigen::Vector3d(e.center()))).cast<std::string>() +
               ", radii=" + py::repr(py::cast(Eigen::Vector3d(e.radii()))).cast<std::string>() +
               ")";
      });

  m.def("classify", &classify_arrays, py::arg("a"), py::arg("b"),
        "The certified relation of each pair of rows of two (n, 10) float arrays (cx, cy, cz, qw, "
        "qx, qy, qz, ra, rb, rc): a list of 'separated', 'touching' or 'overlapping'.");
  m.def(
      "classify_pair",
      [](const Ellipsoid& a, const Ellipsoid& b) {
        py::gil_scoped_release release;
        return std::string(ovoid::to_string(ovoid::classify(a, b).relation));
      },
      py::arg("a"), py::arg("b"), "The certified relation of two ovoid.Ellipsoid.");
  m.def("contact", &contact_dict, py::arg("a"), py::arg("b"),
        "The Perram-Wertheim contact of two ellipsoids: scale s (< 1 overlap), lambda, point, "
        "normal (from a towards b), depth (file units), iterations, converged.");
  m.def("fit", &fit_points, py::arg("points"), py::arg("method") = "mvee",
        "A bounding ellipsoid of an (n, 3) array of points (methods as `ovoid fit`, those that "
        "need no triangles): dict with method, ellipsoid, center, rotation, radii, volume.");
  m.def("check", &check_file, py::arg("path"),
        "The JSON report of `ovoid check PATH --json` as a dict. Options: animation, frames "
        "('A:B' or (A, B)), fps, tolerance, clearance, proxies.");
  m.def("check_lines", &check_lines, py::arg("path"),
        "The lines `ovoid check PATH --json-lines` writes for the file (one compact JSON report "
        "per animation), as a list of str, byte for byte. Options as ovoid.check.");
}
