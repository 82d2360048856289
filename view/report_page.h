// ovoid::view report page — the review page of `ovoid check --html DIR` (and of `ovoid demo`):
// one self-contained HTML file, DIR/index.html, with its pictures beside it (PNG) and each
// report's JSON, for animators and leads who would rather look than read.
//
// Per report (a section per checked clip or animation): the summary (collisions, contacts,
// skipped pairs counted by reason and listed, the tolerance and where it came from, the level
// each pair was answered on: the skin or the ellipsoids of the body model), and a table with one
// row per reported pair (collisions, then contacts, as in the JSON), each with a timeline: an SVG
// strip over the clip's duration with the sampled frame intervals ("intervals") as bars and, when
// the report has them, the continuous intervals ("times", seconds, also between frames) as a thin
// band below; then per pair the picture of its deepest frame (only that pair red, its names beside
// the contact point) with the pair's JSON beside it, and the whole report's JSON at the end. No
// script, no network: plain HTML and inline CSS and SVG, opened from the file system.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "anim/check.h"
#include "anim/scene.h"

namespace ovoid::view {

/// One report of the page.
struct ReportSection {
  nlohmann::json report;       ///< anim::report_json (with "times" per pair when present)
  const anim::Scene* scene;    ///< the checked scene, to draw the deepest frames; null: none
  anim::CheckOptions options;  ///< as checked (fps, tolerance, proxies)
};

struct ReportPageOptions {
  std::string title = "ovoid check";
  int width = 640, height = 480;  ///< pictures, pixels
  int max_pictures = 24;          ///< per section, deepest pairs first; the rest listed
  bool pictures = true;           ///< false: no rendering (no GL context needed)
};

/// What write_report_page wrote.
struct ReportPage {
  std::string index;                ///< DIR/index.html
  std::vector<std::string> images;  ///< the PNGs, DIR/...
  int pairs = 0;                    ///< table rows over all sections
};

/// Writes DIR/index.html, DIR/report-K.json and the pictures DIR/report-K-pair-N.png (K the
/// 1-based section, N the 1-based row of its table); creates DIR. Throws InputError naming a path
/// that cannot be written, render::RenderError when pictures cannot be drawn.
ReportPage write_report_page(const std::string& dir, const std::vector<ReportSection>& sections,
                             const ReportPageOptions& options = {});

/// The SVG timeline of one pair (exposed for tests): a strip `width` pixels wide over
/// [start, start + duration] seconds, one <rect class="sampled"> per sampled interval [first, last]
/// (from frame first's time to frame last's time + 1/fps) and one <rect class="continuous"> per
/// "times" entry, in `color` (CSS).
std::string timeline_svg(const nlohmann::json& pair, double start, double duration, double fps,
                         const std::string& color, int width = 480);

}  // namespace ovoid::view
