// The many-file runner of `ovoid check` (app/check_batch.h).
//
// Threads: a worker takes the next file index from an atomic counter, reads and checks the file
// (its own importer, scenes and results: nothing is shared between files but the options, read
// only) and leaves the file's whole output, as strings, in the file's slot. The main thread
// prints the slots in index order as they fill, so what is printed does not depend on which
// worker finished first nor on their number.
#include "app/check_batch.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "anim/report.h"
#include "anim/scene.h"
#include "core/error.h"
#include "io/options.h"

namespace ovoid::cli {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

bool known_extension(const fs::path& path) {
  const std::vector<std::string>& known = check_extensions();
  return std::find(known.begin(), known.end(), lower_extension(path)) != known.end();
}

/// One file's whole output, made on a worker and printed by the main thread.
struct FileOutput {
  std::string text;   ///< stdout (or stderr with --json-lines -): the reports' text
  std::string log;    ///< stderr: the stats lines, or the error
  std::string lines;  ///< the JSON lines
  bool collided = false;
  bool failed = false;
};

FileOutput check_file(const std::string& path, const CheckBatchOptions& options) {
  FileOutput out;
  const double clearance = options.check.clearance;
  auto fail = [&](const std::string& shown, const std::string& message) {
    out = FileOutput();
    out.failed = true;
    out.log = "ovoid check: " + shown + "\n";
    out.lines = anim::json_line({{"file", path}, {"error", message}}) + "\n";
  };
  try {
    const bool is_scene = lower_extension(path) == ".json";
    if (is_scene && options.has_animation) {
      throw option_error("--animation", path +
                                            " is a scene file: name each character's animation "
                                            "in it ('animation')");
    }
    const std::vector<anim::Scene> scenes = is_scene
                                                ? std::vector<anim::Scene>{anim::load_scene(path)}
                                                : anim::scenes_from_clip(path, options.animation);
    std::vector<anim::CheckResult> results;
    for (const anim::Scene& scene : scenes)
      results.push_back(anim::check_scene(scene, options.check));
    for (const anim::CheckResult& result : results) {
      out.text += anim::report_text(result, path, clearance);
      out.log += check_stats_text(result);
      out.lines += anim::json_line(anim::report_json(result, path, clearance)) + "\n";
      out.collided |= !result.collisions.empty();
    }
  } catch (const UsageError& e) {  // as main.cpp words each kind for one file
    fail(e.what(), e.what());
  } catch (const InputError& e) {
    fail(std::string("error: ") + e.what(), e.what());
  } catch (const std::exception& e) {
    fail(std::string("internal error: ") + e.what(), e.what());
  }
  return out;
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, s < 10 ? "%.2f s" : "%.0f s", s);
  return text;
}

/// The terminal's progress line: "ovoid check: 12 of 50 files, 8.3 files/s, ETA 4.6 s".
std::string progress_text(std::size_t done, std::size_t total, double elapsed) {
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
  char text[128];
  std::snprintf(text, sizeof text, "ovoid check: %zu of %zu files, %.1f files/s", done, total,
                rate);
  std::string line = text;
  if (rate > 0) line += ", ETA " + seconds_text(static_cast<double>(total - done) / rate);
  return line;
}

}  // namespace

const std::vector<std::string>& check_extensions() {
  static const std::vector<std::string> known = {".bvh", ".gltf", ".glb", ".fbx",
                                                 ".dae", ".x",    ".ase", ".json"};
  return known;
}

std::vector<std::string> expand_check_paths(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code error;
    if (!fs::is_directory(path, error)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::string> found;
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, error);
    if (error) throw InputError(path + ": cannot read the folder (" + error.message() + ")");
    for (; it != fs::recursive_directory_iterator(); it.increment(error)) {
      if (error) throw InputError(path + ": cannot read the folder (" + error.message() + ")");
      std::error_code type_error;
      if (!it->is_directory(type_error) && known_extension(it->path()))
        found.push_back(it->path().string());
    }
    if (found.empty()) {
      std::string list;
      for (const std::string& ext : check_extensions()) list += (list.empty() ? "" : " ") + ext;
      throw InputError(path + ": the folder holds no file that check reads (" + list + ")");
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

std::string check_stats_text(const anim::CheckResult& result) {
  std::ostringstream out;
  out << "ovoid check: " << result.frames << " frames in " << result.stats.seconds << " s ("
      << result.stats.classified << " pairs classified, " << result.stats.reused << " reused";
  // Nothing classified (no broad-phase candidate in any frame): no "decided by" list at all.
  const char* sep = "; decided by ";
  for (int i = 0; i < kDeciderCount; ++i) {
    if (result.stats.decided_by[i] > 0) {
      out << sep << to_string(static_cast<Decider>(i)) << ' ' << result.stats.decided_by[i];
      sep = " ";
    }
  }
  out << ")\n";
  return out.str();
}

int run_check_batch(const std::vector<std::string>& files, const CheckBatchOptions& options,
                    std::ostream& text_out, OutputFile& lines) {
  const std::size_t n = files.size();
  std::vector<FileOutput> slots(n);
  std::vector<char> ready(n, 0);
  std::size_t done = 0;
  std::mutex mutex;
  std::condition_variable filled;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  auto work = [&]() {
    for (std::size_t i = next++; i < n && !stop; i = next++) {
      FileOutput out = check_file(files[i], options);
      std::lock_guard<std::mutex> lock(mutex);
      slots[i] = std::move(out);
      ready[i] = 1;
      ++done;
      filled.notify_one();
    }
  };
  const std::size_t jobs = std::min<std::size_t>(
      static_cast<std::size_t>(std::max(1, options.jobs)), std::max<std::size_t>(n, 1));
  std::vector<std::thread> workers;
  for (std::size_t j = 0; j < jobs; ++j) workers.emplace_back(work);
  auto join = [&]() {
    for (std::thread& t : workers) t.join();
  };

  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::size_t failed = 0, collided = 0;
  try {
    for (std::size_t i = 0; i < n; ++i) {
      FileOutput out;
      {
        std::unique_lock<std::mutex> lock(mutex);
        std::size_t shown = done + 1;  // redraw whenever another file is done
        while (!ready[i]) {
          if (terminal && done != shown) {
            shown = done;
            std::cerr << '\r' << progress_text(done, n, elapsed()) << "\033[K" << std::flush;
          }
          filled.wait(lock);
        }
        out = std::move(slots[i]);
      }
      if (terminal) std::cerr << "\r\033[K";
      text_out << out.text << std::flush;
      std::cerr << out.log;
      lines.write(out.lines);
      failed += out.failed;
      collided += out.collided;
      if (terminal) std::cerr << progress_text(i + 1, n, elapsed()) << std::flush;
    }
  } catch (...) {  // an output that cannot be written: the workers stop after their file
    stop = true;
    join();
    throw;
  }
  join();
  if (terminal) std::cerr << "\r\033[K";
  const double seconds = elapsed();
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.1f ms a file",
                n ? 1000 * seconds / static_cast<double>(n) : 0.0);
  std::cerr << "ovoid check: " << n << (n == 1 ? " file" : " files") << ", " << collided
            << " with a collision, " << failed << " failed, in " << seconds_text(seconds) << " ("
            << rate << ", " << jobs << (jobs == 1 ? " job" : " jobs") << ")\n";
  return failed ? 2 : collided ? 1 : 0;
}

}  // namespace ovoid::cli
