#include "anim/obj_mesh.h"

#include <cstdlib>
#include <sstream>

#include "core/text.h"

namespace ovoid::anim {

ObjMesh read_obj(const std::string& path) {
  const std::string text = read_whole_file(path);
  ObjMesh mesh;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || (key != "v" && key != "f")) continue;
    if (key == "v") {
      // A bare "v" is no vertex (prevalidate_obj does not count it either); any other "v" line
      // holds three numbers (prevalidate_obj).
      Eigen::Vector3d p;
      std::string value;
      for (int k = 0; k < 3 && words >> value; ++k) p(k) = std::strtod(value.c_str(), nullptr);
      if (!value.empty()) mesh.vertices.push_back(p);
      continue;
    }
    std::vector<int> face;
    std::string corner;
    const long long so_far = static_cast<long long>(mesh.vertices.size());
    while (words >> corner) {
      const long long index = std::strtoll(corner.c_str(), nullptr, 10);
      face.push_back(static_cast<int>(index > 0 ? index - 1 : so_far + index));
    }
    mesh.faces.push_back(std::move(face));
  }
  return mesh;
}

}  // namespace ovoid::anim
