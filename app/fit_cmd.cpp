// ovoid fit MESH [--method M] [--parts] [--json PATH] — bounding ellipsoids of a mesh, each
// method's volume as a ratio to the minimum-volume enclosing ellipsoid.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "anim/mesh_import.h"
#include "app/commands.h"
#include "core/error.h"
#include "core/fit.h"
#include "io/options.h"
#include "io/output.h"

namespace ovoid::cli {

namespace {

std::vector<FitMethod> parse_methods(const std::string& name) {
  if (name == "all")
    return std::vector<FitMethod>(std::begin(kAllFitMethods), std::end(kAllFitMethods));
  const std::optional<FitMethod> m = parse_fit_method(name);
  if (!m) throw UsageError("--method: unknown method '" + name + "' (see 'ovoid fit --help')");
  return {*m};
}

std::string format(const char* pattern, double a) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, a);
  return buffer;
}

std::string table(const std::string& name, const anim::ImportedMesh& mesh,
                  const std::vector<FitResult>& results) {
  std::ostringstream out;
  out << "# " << name << ": " << mesh.vertices.size() << " vertices, " << mesh.triangles.size()
      << " triangles; lengths in mesh units, volumes in mesh units^3\n";
  out << "method               volume         mvee_ratio  radii (a b c)                           "
         "outside_before_grow  ms\n";
  for (const FitResult& r : results) {
    std::string method = to_string(r.method);
    method.resize(20, ' ');
    std::string radii = format("%.6g", r.ellipsoid.radii()(0)) + " " +
                        format("%.6g", r.ellipsoid.radii()(1)) + " " +
                        format("%.6g", r.ellipsoid.radii()(2));
    radii.resize(39, ' ');
    std::string volume = format("%.6g", r.volume);
    volume.resize(14, ' ');
    std::string ratio = format("%.4f", r.mvee_ratio.value_or(0));
    ratio.resize(11, ' ');
    std::string outside = std::to_string(r.outside_before_grow);
    outside.resize(20, ' ');
    out << method << ' ' << volume << ' ' << ratio << ' ' << radii << ' ' << outside << ' '
        << format("%.2f", r.milliseconds) << '\n';
  }
  return out.str();
}

nlohmann::json method_json(const FitResult& r) {
  const Ellipsoid& e = r.ellipsoid;
  const Eigen::Quaterniond& q = e.orientation();  // w >= 0 and unit, as enclose() makes it
  nlohmann::json j = {{"method", to_string(r.method)},
                      {"center", {e.center().x(), e.center().y(), e.center().z()}},
                      {"rotation", {q.w(), q.x(), q.y(), q.z()}},
                      {"radii", {e.radii()(0), e.radii()(1), e.radii()(2)}},
                      {"volume", r.volume},
                      {"mvee_ratio", r.mvee_ratio.value_or(0)},
                      {"outside_before_grow", r.outside_before_grow},
                      {"milliseconds", r.milliseconds}};
  if (r.method == FitMethod::Mvee) {
    j["iterations"] = r.iterations;
    j["converged"] = r.converged;
  }
  return j;
}

}  // namespace

int run_fit(const Args& args) {
  ArgParser parser(
      "fit", "MESH [--method M] [--parts] [--json PATH]",
      "Fits bounding ellipsoids to the vertices of MESH (any format assimp reads: .obj .ply\n"
      ".stl .3ds .gltf .glb .fbx .dae .x .ase ...), all meshes merged with their node\n"
      "transforms applied, and prints one row per method: volume, its ratio to the\n"
      "minimum-volume enclosing ellipsoid (mvee), semi-axes, vertices outside the method's\n"
      "first estimate (before it is grown) and time. Every ellipsoid holds every vertex.\n"
      "Lengths are in the mesh's units.");
  parser.option(
      "--method", "M",
      "covariance (thesis, triangle corners), covariance-vertices, hull, weighted (thesis:\n"
      "                         hull + area weights), hull-surface (continuous), mvee, or all "
      "(default)");
  parser.flag("--parts",
              "fit each mesh placement (node/mesh) on its own instead of the merged mesh");
  parser.option("--json", "PATH", "also write the results as JSON ('-' for stdout, then no table)");
  parser.positional("MESH", 1, 1);
  if (!parser.parse(args, std::cout)) return 0;

  const std::vector<FitMethod> methods = parse_methods(parser.value("--method", "all"));
  const std::string path = parser.positionals().front();
  std::vector<anim::ImportedMesh> meshes;
  if (parser.has("--parts")) {
    meshes = anim::import_mesh_parts(path);
  } else {
    meshes.push_back(anim::import_mesh(path));
  }

  // Everything is computed before anything is written, so an error leaves stdout empty.
  std::string text;
  nlohmann::json parts = nlohmann::json::array();
  nlohmann::json first_methods;
  for (const anim::ImportedMesh& mesh : meshes) {
    std::vector<FitResult> results;
    try {
      results = fit_methods(methods, mesh.vertices, mesh.triangles);
    } catch (const InputError& e) {
      throw InputError(path + ": mesh '" + mesh.name + "': " + e.what());
    }
    text += table(mesh.name, mesh, results);
    nlohmann::json list = nlohmann::json::array();
    for (const FitResult& r : results) list.push_back(method_json(r));
    if (first_methods.is_null()) first_methods = list;
    parts.push_back({{"name", mesh.name},
                     {"vertices", mesh.vertices.size()},
                     {"triangles", mesh.triangles.size()},
                     {"methods", list}});
    std::cerr << "ovoid fit: " << mesh.name << ": " << mesh.vertices.size() << " vertices ("
              << mesh.corners_welded << " welded), " << mesh.triangles.size() << " triangles\n";
  }

  // The JSON file first: when it cannot be written, stdout stays empty (no partial output).
  const bool json_to_stdout = parser.value("--json") == "-";
  if (parser.has("--json")) {
    nlohmann::json doc = {
        {"version", 1}, {"command", "fit"}, {"file", path}, {"units", "mesh units"}};
    if (parser.has("--parts")) {
      doc["parts"] = parts;
    } else {
      doc["vertices"] = parts[0]["vertices"];
      doc["triangles"] = parts[0]["triangles"];
      doc["methods"] = first_methods;
    }
    write_text(parser.value("--json"), doc.dump(2) + "\n");
  }
  if (!json_to_stdout) std::cout << text << std::flush;
  return 0;
}

}  // namespace ovoid::cli
