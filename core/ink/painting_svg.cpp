#include "core/ink/painting_svg.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "core/io/atomic_file.hpp"

namespace suiboku {
namespace {

std::string colour(const PaintingOptions& o, float tone) {
  char buf[8];
  const auto mix = [&](int c) {
    return static_cast<int>(std::lround(o.paper_bgr[c] + tone * (o.ink_bgr[c] - o.paper_bgr[c])));
  };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", mix(2), mix(1), mix(0));  // BGR → RGB
  return buf;
}

}  // namespace

std::vector<Eigen::Vector2f> stroke_outline(const BrushStroke& s, float droplet_tail) {
  const std::size_t n = s.centre_mm.size();
  std::vector<Eigen::Vector2f> left, right;
  if (n < 2) return left;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f t =
        (s.centre_mm[std::min(i + 1, n - 1)] - s.centre_mm[i == 0 ? 0 : i - 1]).normalized();
    const Eigen::Vector2f normal(-t.y(), t.x());
    left.push_back(s.centre_mm[i] + 0.5f * s.width_mm[i] * normal);
    right.push_back(s.centre_mm[i] - 0.5f * s.width_mm[i] * normal);
  }
  std::vector<Eigen::Vector2f> out;
  const Eigen::Vector2f t0 = (s.centre_mm[1] - s.centre_mm[0]).normalized();
  out.push_back(s.centre_mm[0] - t0 * droplet_tail * s.width_mm[0]);
  out.insert(out.end(), left.begin(), left.end());
  out.insert(out.end(), right.rbegin(), right.rend());
  return out;
}

namespace {

// The document, the millimetre viewBox and the paper-coloured background, up to <defs>.
void write_svg_header(std::ostringstream& s, const PaintingOptions& o) {
  const PaperLayout& p = o.paper;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" "
       "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\""
    << p.width_mm << "mm\" height=\"" << p.height_mm << "mm\" viewBox=\"0 0 " << p.width_mm << ' '
    << p.height_mm << "\">\n"
    << "<rect id=\"paper\" width=\"" << p.width_mm << "\" height=\"" << p.height_mm << "\" fill=\""
    << colour(o, 0.0f) << "\"/>\n<defs>\n";
}

// One linear gradient per noutan stroke, from its first to its last centre point, sampled at
// five evenly spaced tones; the stroke's path fills with it by id.
void write_gradients(std::ostringstream& s, const std::vector<BrushStroke>& strokes,
                     const PaintingOptions& o) {
  for (const BrushStroke& b : strokes) {
    if (b.style.ink != InkStyle::NoutanGradient || b.centre_mm.size() < 2) continue;
    s << "<linearGradient id=\"g" << b.id << "\" gradientUnits=\"userSpaceOnUse\" x1=\""
      << b.centre_mm.front().x() << "\" y1=\"" << b.centre_mm.front().y() << "\" x2=\""
      << b.centre_mm.back().x() << "\" y2=\"" << b.centre_mm.back().y() << "\">";
    for (int k = 0; k <= 4; ++k) {
      const std::size_t i = (b.tone.size() - 1) * static_cast<std::size_t>(k) / 4;
      s << "<stop offset=\"" << k * 0.25 << "\" stop-color=\"" << colour(o, b.tone[i]) << "\"/>";
    }
    s << "</linearGradient>\n";
  }
  s << "</defs>\n";
}

// A kasure stroke's opacity: the mean share of bristles still wet along it (thresholds uniform
// on [dry_onset, dry_onset + 1)); every other stroke is opaque.
float stroke_opacity(const BrushStroke& b) {
  if (b.style.ink != InkStyle::Kasure || b.dryness.empty()) return 1.0f;
  const InkOptions defaults;
  float wet = 0.0f;
  for (float d : b.dryness) wet += std::clamp(1.0f - (d - defaults.dry_onset), 0.0f, 1.0f);
  return wet / static_cast<float>(b.dryness.size());
}

// A stroke as a filled outline: the colour of its mean tone, or its gradient for noutan.
void write_stroke_path(std::ostringstream& s, const BrushStroke& b, const PaintingOptions& o) {
  float mean_tone = 0.0f;
  for (float t : b.tone) mean_tone += t;
  mean_tone /= static_cast<float>(b.tone.size());
  std::string fill = colour(o, mean_tone);
  if (b.style.ink == InkStyle::NoutanGradient) fill = "url(#g" + std::to_string(b.id) + ")";
  const float opacity = stroke_opacity(b);
  s << "<path id=\"stroke-" << b.id << "\" fill=\"" << fill << "\" fill-opacity=\"" << opacity
    << "\" d=\"";
  const auto outline = stroke_outline(b, o.droplet_tail);
  for (std::size_t i = 0; i < outline.size(); ++i)
    s << (i ? " L" : "M") << outline[i].x() << ' ' << outline[i].y();
  s << " Z\"/>\n";
}

// A hidden layer of every stroke's centre line, for checking the outlines against in Inkscape.
void write_centre_lines(std::ostringstream& s, const std::vector<BrushStroke>& strokes) {
  s << "<g id=\"centre-lines\" inkscape:groupmode=\"layer\" inkscape:label=\"centre lines\" "
       "style=\"display:none\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.2\">\n";
  for (const BrushStroke& b : strokes) {
    s << "<polyline id=\"centre-" << b.id << "\" points=\"";
    for (std::size_t i = 0; i < b.centre_mm.size(); ++i)
      s << (i ? " " : "") << b.centre_mm[i].x() << ',' << b.centre_mm[i].y();
    s << "\"/>\n";
  }
  s << "</g>\n";
}

}  // namespace

std::string painting_to_svg(const std::vector<BrushStroke>& strokes, const PaintingOptions& o) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3);
  write_svg_header(s, o);
  write_gradients(s, strokes, o);
  for (int style = 0; style < 4; ++style) {
    const auto ink = static_cast<InkStyle>(style);
    s << "<g id=\"" << ink_style_name(ink) << "\" inkscape:groupmode=\"layer\" inkscape:label=\""
      << ink_style_name(ink) << "\">\n";
    for (const BrushStroke& b : strokes)
      if (b.style.ink == ink && b.centre_mm.size() >= 2) write_stroke_path(s, b, o);
    s << "</g>\n";
  }
  write_centre_lines(s, strokes);
  s << "</svg>\n";
  return s.str();
}

void save_painting_svg(const std::filesystem::path& path, const std::vector<BrushStroke>& strokes,
                       const PaintingOptions& options) {
  write_file_atomically(path, painting_to_svg(strokes, options));
}

}  // namespace suiboku
