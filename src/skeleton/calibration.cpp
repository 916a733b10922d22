#include "sweepwatch/skeleton/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch {

Calibration calibrate(const std::vector<SkeletonFrame>& frames, const BodyProfile& base, const CalibrationOptions& o) {
  if (!(o.k_sigma > 0.0)) throw std::invalid_argument("calibration: k_sigma must be > 0");
  if (!(o.tolerance_floor_m > 0.0) || o.tolerance_floor_m > o.tolerance_ceiling_m)
    throw std::invalid_argument("calibration: need 0 < tolerance floor <= tolerance ceiling");
  if (o.histogram_bins == 0) throw std::invalid_argument("calibration: histogram_bins must be > 0");
  Calibration c;
  c.profile = base;
  std::array<std::vector<double>, kSegmentCount> lengths;
  for (const SkeletonFrame& f : frames) {
    for (Segment s : kAllSegments) {
      const Bone e = segment_ends(s);
      if (f[e.from].observed() && f[e.to].observed())
        lengths[index(s)].push_back((f[e.from].position - f[e.to].position).norm());
    }
  }
  for (Segment s : kAllSegments) {
    const std::vector<double>& v = lengths[index(s)];
    if (v.empty()) continue;
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    double var = 0.0;
    for (double x : v) var += (x - mean) * (x - mean);
    const double sigma = v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) : 0.0;
    SegmentLimits& l = c.profile[s];
    l.nominal_m = mean;
    l.stddev_m = sigma;
    l.samples = v.size();
    l.tolerance_m = std::clamp(o.k_sigma * sigma, o.tolerance_floor_m, o.tolerance_ceiling_m);

    SegmentHistogram& h = c.histograms[index(s)];
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    const double span = std::max(*hi - *lo, 1e-6);
    h.min_m = *lo;
    h.bin_width_m = span / static_cast<double>(o.histogram_bins);
    h.counts.assign(o.histogram_bins, 0);
    for (double x : v) {
      auto b = static_cast<std::size_t>((x - *lo) / h.bin_width_m);
      ++h.counts[std::min(b, o.histogram_bins - 1)];
    }
  }
  return c;
}

void write_histograms_csv(const Calibration& c, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string(), 0, "", "cannot open for writing");
  out << "segment,bin_low_m,bin_high_m,count\n";
  for (Segment s : kAllSegments) {
    const SegmentHistogram& h = c.histograms[index(s)];
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
      const double lo = h.min_m + static_cast<double>(b) * h.bin_width_m;
      out << segment_name(s) << ',' << lo << ',' << lo + h.bin_width_m << ',' << h.counts[b] << '\n';
    }
  }
  if (!out) throw InputError(path.string(), 0, "", "write failed");
}

void write_histograms_svg(const Calibration& c, const std::filesystem::path& path) {
  constexpr int kPanelW = 300;
  constexpr int kPanelH = 180;
  constexpr int kCols = 3;
  constexpr int kPad = 30;
  std::vector<Segment> measured;
  for (Segment s : kAllSegments)
    if (!c.histograms[index(s)].counts.empty()) measured.push_back(s);
  const int rows = std::max(1, static_cast<int>((measured.size() + kCols - 1) / kCols));
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kCols * kPanelW << "\" height=\"" << rows * kPanelH + 40
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"10\" y=\"22\" font-size=\"15\">Segment lengths of " << c.profile.name
      << " (blue: histogram, red: nominal, dashed: ± tolerance)</text>\n";
  if (measured.empty()) svg << "<text x=\"10\" y=\"60\">no segment could be measured</text>\n";
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const Segment s = measured[i];
    const SegmentHistogram& h = c.histograms[index(s)];
    const SegmentLimits& l = c.profile[s];
    const int x0 = static_cast<int>(i % kCols) * kPanelW;
    const int y0 = 40 + static_cast<int>(i / kCols) * kPanelH;
    const double plot_w = kPanelW - 2 * kPad;
    const double plot_h = kPanelH - 2 * kPad;
    const double lo = std::min(h.min_m, l.nominal_m - l.tolerance_m);
    const double hi = std::max(h.min_m + h.bin_width_m * static_cast<double>(h.counts.size()), l.nominal_m + l.tolerance_m);
    const double sx = plot_w / (hi - lo);
    const std::size_t peak = std::max<std::size_t>(1, *std::max_element(h.counts.begin(), h.counts.end()));
    auto X = [&](double m) { return x0 + kPad + (m - lo) * sx; };
    svg << "<text x=\"" << x0 + kPad << "\" y=\"" << y0 + 18 << "\">" << segment_name(s) << ": " << l.samples << " samples, mean "
        << l.nominal_m << " m, sd " << l.stddev_m << " m</text>\n";
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
      const double bh = plot_h * static_cast<double>(h.counts[b]) / static_cast<double>(peak);
      svg << "<rect x=\"" << X(h.min_m + static_cast<double>(b) * h.bin_width_m) << "\" y=\"" << y0 + kPad + plot_h - bh
          << "\" width=\"" << std::max(0.5, h.bin_width_m * sx - 0.5) << "\" height=\"" << bh << "\" fill=\"steelblue\"/>\n";
    }
    const double base_y = y0 + kPad + plot_h;
    svg << "<line x1=\"" << X(lo) << "\" y1=\"" << base_y << "\" x2=\"" << X(hi) << "\" y2=\"" << base_y << "\" stroke=\"black\"/>\n";
    svg << "<line x1=\"" << X(l.nominal_m) << "\" y1=\"" << y0 + kPad << "\" x2=\"" << X(l.nominal_m) << "\" y2=\"" << base_y
        << "\" stroke=\"red\"/>\n";
    for (double edge : {l.nominal_m - l.tolerance_m, l.nominal_m + l.tolerance_m})
      svg << "<line x1=\"" << X(edge) << "\" y1=\"" << y0 + kPad << "\" x2=\"" << X(edge) << "\" y2=\"" << base_y
          << "\" stroke=\"red\" stroke-dasharray=\"4 3\"/>\n";
    svg << "<text x=\"" << X(lo) << "\" y=\"" << base_y + 14 << "\">" << lo << " m</text>\n";
    svg << "<text x=\"" << X(hi) - 50 << "\" y=\"" << base_y + 14 << "\">" << hi << " m</text>\n";
  }
  svg << "</svg>\n";
  std::ofstream out(path);
  if (!out) throw InputError(path.string(), 0, "", "cannot open for writing");
  out << svg.str();
  if (!out) throw InputError(path.string(), 0, "", "write failed");
}

}  // namespace sweepwatch
