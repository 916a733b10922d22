#include "sweepwatch/scenario/timing_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "sweepwatch/core/number_format.hpp"

namespace sweepwatch {

TimingStats timing_stats(std::vector<double> x) {
  TimingStats s;
  s.count = x.size();
  if (x.empty()) return s;
  s.mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - s.mean) * (v - s.mean);
  s.stddev = x.size() > 1 ? std::sqrt(var / static_cast<double>(x.size() - 1)) : 0.0;
  std::sort(x.begin(), x.end());
  s.median = x[x.size() / 2];
  s.p99 = x[std::min(x.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(x.size())))];
  s.max = x.back();
  return s;
}

namespace {

// "mean / std" of one cell, each figure `decimals` after the point in `width` characters.
std::string mean_and_std(double mean, double stddev, int decimals, int width) {
  return format_fixed(mean, decimals, width) + " / " + format_fixed(stddev, decimals, width);
}

std::string paper_cell(const PaperTiming& p, int width) { return mean_and_std(p.mean_ms, p.stddev_ms, 2, width); }

}  // namespace

std::string format_timing_summary(const TimingSummary& t) {
  char buf[256];
  std::string s;
  s += "                      mean ms   std ms  median ms   p99 ms   max ms   | paper mean / std ms\n";
  auto row = [&](const char* name, const TimingStats& x, const std::string& paper) {
    std::snprintf(buf, sizeof buf, "%-20s %8s %8s %10s %8s %8s   | %s\n", name, format_fixed(x.mean, 3).c_str(),
                  format_fixed(x.stddev, 3).c_str(), format_fixed(x.median, 3).c_str(), format_fixed(x.p99, 3).c_str(),
                  format_fixed(x.max, 3).c_str(), paper.c_str());
    s += buf;
  };
  const PaperTableII& paper = kPaperTableII;
  row("filter + repair", t.filter_repair, "-");
  row("boundary curves", t.curves, paper_cell(paper.curves, 0));
  row("surface sweep", t.sweep, paper_cell(paper.sweep, 0));
  row("collision check", t.check, paper_cell(paper.check, 0));
  row("total (raw)", t.total, paper_cell(paper.total, 0));
  row("total (no outliers)", t.total_without_outliers, paper_cell(paper.total_without_outliers, 0));
  std::snprintf(buf, sizeof buf, "frames rejected: %zu (over %zu accepted frames timed)\n", t.frames_rejected, t.total.count);
  s += buf;
  return s;
}

std::string format_timing_table(const std::vector<std::pair<std::string, TimingSummary>>& runs) {
  std::string s;
  char buf[320];
  const auto line = [&](const std::string& name, const std::string& curves, const std::string& sweep, const std::string& check,
                        const std::string& total, const std::string& kept, const std::string& rejected) {
    std::snprintf(buf, sizeof buf, "%-36s %15s %15s %15s %15s %15s %9s\n", name.c_str(), curves.c_str(), sweep.c_str(), check.c_str(),
                  total.c_str(), kept.c_str(), rejected.c_str());
    s += buf;
  };
  line("run", "curves", "sweep", "check", "total raw", "total no outl.", "rejected");
  const auto cell = [](const TimingStats& x) { return mean_and_std(x.mean, x.stddev, 3, 6); };
  for (const auto& [name, t] : runs)
    line(name, cell(t.curves), cell(t.sweep), cell(t.check), cell(t.total), cell(t.total_without_outliers),
         std::to_string(t.frames_rejected));
  const PaperTableII& p = kPaperTableII;
  line("paper (Table II mean)", paper_cell(p.curves, 5), paper_cell(p.sweep, 5), paper_cell(p.check, 5), paper_cell(p.total, 5),
       paper_cell(p.total_without_outliers, 5), "-");
  return s;
}

}  // namespace sweepwatch
