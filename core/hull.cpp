#include "core/hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace ovoid {

namespace {

// qhull writes its diagnostics to a FILE*; collect them in memory for the InputError message.
class MessageStream {
 public:
  MessageStream() : file_(open_memstream(&buffer_, &size_)) {}
  ~MessageStream() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  MessageStream(const MessageStream&) = delete;
  MessageStream& operator=(const MessageStream&) = delete;
  FILE* file() const { return file_ ? file_ : stderr; }
  std::string text() {
    if (!file_) return {};
    std::fflush(file_);
    return std::string(buffer_, size_);
  }

 private:
  char* buffer_ = nullptr;
  size_t size_ = 0;
  FILE* file_;
};

// The first line of qhull's message ("QH6154 Qhull precision error: ...").
std::string first_line(const std::string& text) {
  const size_t start = text.find_first_not_of(" \n");
  if (start == std::string::npos) return "no message";
  const size_t end = text.find('\n', start);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

}  // namespace

ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points) {
  const auto start = std::chrono::steady_clock::now();
  // qhull takes a mutable packed array; Eigen::Vector3d is three packed doubles, but a copy keeps
  // the input untouched whatever options qhull is given.
  std::vector<coordT> coords(3 * points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 3; ++k) coords[3 * i + k] = points[i](k);
  }

  MessageStream messages;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, messages.file());
  char options[] = "qhull Qt";
  const int exit_code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                     options, nullptr, messages.file());

  ConvexHull hull;
  if (exit_code == 0) {
    facetT* facet;
    vertexT* vertex;
    vertexT** vertexp;
    FORALLvertices {
      hull.vertices.push_back(qh_pointid(qh, vertex->point));
    }
    FORALLfacets {
      Triangle t{};
      int k = 0;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) t[k] = qh_pointid(qh, vertex->point);
        ++k;
      }
      if (k != 3) continue;  // "Qt" makes every facet a triangle; guard anyway.
      // Orient counter-clockwise seen from outside: compare with the facet's outward normal.
      const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
      const Eigen::Vector3d cross =
          (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
      if (cross.dot(n) < 0) std::swap(t[1], t[2]);
      hull.triangles.push_back(t);
    }
  }
  const std::string message = exit_code == 0 ? std::string() : first_line(messages.text());
  qh_freeqhull(qh, !qh_ALL);
  int current_long = 0, total_long = 0;
  qh_memfreeshort(qh, &current_long, &total_long);
  if (exit_code != 0) throw InputError("convex hull: qhull rejected the points: " + message);

  std::sort(hull.vertices.begin(), hull.vertices.end());
  hull.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return hull;
}

}  // namespace ovoid
